// hex20: patch test (constant strain reproduced exactly on a distorted mesh, with stress
// recovery at the nodes) and the six rigid-body modes of the element stiffness.
#include <gtest/gtest.h>

#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

TEST(Hex20, PatchTestReproducesConstantStrainExactly) {
  test::run_patch_test(SolidType::Hex20);
}

TEST(Hex20, ElementHasSixRigidBodyModes) {
  test::run_rigid_body_test<Hex20>(SolidType::Hex20);
}

}  // namespace
}  // namespace pkm::fem

namespace pkm::fem {
namespace {
TEST(Hex20, ShapeFunctionsAreInterpolatoryAndGradientsMatchFiniteDifferences) {
  const auto xi = Hex20::node_coordinates();
  for (int a = 0; a < 20; ++a) {
    const auto n = Hex20::values(xi[static_cast<std::size_t>(a)]);
    for (int b = 0; b < 20; ++b) EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 1e-15);
  }
  const Eigen::Vector3d p(0.31, -0.42, 0.17);
  const auto g = Hex20::gradients(p);
  for (int c = 0; c < 3; ++c) {
    const double h = 1e-6;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[c] = h;
    const ShapeValues<20> fd = (Hex20::values(p + d) - Hex20::values(p - d)) / (2 * h);
    EXPECT_LT((fd - g.col(c)).norm(), 1e-8);
  }
}
}  // namespace
}  // namespace pkm::fem
