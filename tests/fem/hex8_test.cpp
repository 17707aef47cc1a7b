// hex8: patch test (constant strain reproduced exactly on a distorted mesh, with stress
// recovery at the nodes) and the six rigid-body modes of the element stiffness.
#include <gtest/gtest.h>

#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

TEST(Hex8, PatchTestReproducesConstantStrainExactly) {
  test::run_patch_test(SolidType::Hex8);
}

TEST(Hex8, ElementHasSixRigidBodyModes) {
  test::run_rigid_body_test<Hex8>(SolidType::Hex8);
}

}  // namespace
}  // namespace pkm::fem
