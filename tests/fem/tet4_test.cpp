// tet4: patch test (constant strain reproduced exactly on a distorted mesh, with stress
// recovery at the nodes) and the six rigid-body modes of the element stiffness.
#include <gtest/gtest.h>

#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

TEST(Tet4, PatchTestReproducesConstantStrainExactly) {
  test::run_patch_test(SolidType::Tet4);
}

TEST(Tet4, ElementHasSixRigidBodyModes) {
  test::run_rigid_body_test<Tet4>(SolidType::Tet4);
}

}  // namespace
}  // namespace pkm::fem
