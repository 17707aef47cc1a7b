// tet10: patch test (constant strain reproduced exactly on a distorted mesh, with stress
// recovery at the nodes) and the six rigid-body modes of the element stiffness.
#include <gtest/gtest.h>

#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

TEST(Tet10, PatchTestReproducesConstantStrainExactly) {
  test::run_patch_test(SolidType::Tet10);
}

TEST(Tet10, ElementHasSixRigidBodyModes) {
  test::run_rigid_body_test<Tet10>(SolidType::Tet10);
}

}  // namespace
}  // namespace pkm::fem

namespace pkm::fem {
namespace {
// Shape functions: partition of unity and Kronecker property at the nodes.
TEST(Tet10, ShapeFunctionsAreInterpolatory) {
  const auto xi = Tet10::node_coordinates();
  for (int a = 0; a < 10; ++a) {
    const auto n = Tet10::values(xi[static_cast<std::size_t>(a)]);
    for (int b = 0; b < 10; ++b) EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 1e-15);
  }
  const Eigen::Vector3d p(0.2, 0.3, 0.1);
  EXPECT_NEAR(Tet10::values(p).sum(), 1.0, 1e-15);
  EXPECT_LT(Tet10::gradients(p).colwise().sum().norm(), 1e-14);
}
}  // namespace
}  // namespace pkm::fem
