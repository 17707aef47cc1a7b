// Contact inside the spherical joint on a coarse mesh (slow: about 7 s in Release, several
// contact solves): the ball pressed into the socket along -z is carried by contact over part
// of the cap, is softer than the bonded joint with the same boundary conditions, responds
// linearly at zero clearance, and with a clearance first travels through it (secant below
// tangent). The "cannot be carried" case is in joint_coarse_test.cpp (fast).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/joint_contact.hpp"

namespace pkm::mesh {
namespace {

SphericalJointOptions coarse() {
  SphericalJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.5e-3;
  return o;
}

TEST(SphericalContact, PressedBallIsCarriedByContactAndIsSofterThanBonded) {
  const JointMesh j = mesh_spherical_joint(coarse());
  const fem::Vec3 down(0, 0, -1);
  const auto steps = spherical_contact_load_deflection(j, down, {500.0, 1000.0, 2000.0}, JointContactOptions{});
  const double bonded = bonded_stiffness_rotations_held(j, down);
  ASSERT_EQ(steps.size(), 3u);
  std::printf("bonded (rotations held) k = %.6e N/m\n", bonded);
  for (const auto& s : steps) {
    std::printf(
        "F = %g N: deflection %.6e m, secant %.6e, tangent %.6e N/m, %zu of %zu active, %d iterations, "
        "normal force %.3f N, penetration %.3e m\n",
        s.load_n, s.deflection_m, s.secant_n_per_m, s.tangent_n_per_m, s.active_nodes, s.paired_nodes, s.iterations,
        s.normal_force_n, s.max_penetration_m);
    EXPECT_GT(s.deflection_m, 0.0);
    EXPECT_GT(s.active_nodes, 0u);
    EXPECT_LT(s.active_nodes, s.paired_nodes);  // the upper rim opens
    // The normal contact forces' resultant is at least the load; their sum of magnitudes
    // (over a cap) exceeds the axial resultant, never falls short of it.
    EXPECT_GE(s.normal_force_n, s.load_n * (1 - 1e-9));
    EXPECT_LT(s.secant_n_per_m, bonded);  // contact relaxes the bonded interface
    EXPECT_LT(s.max_penetration_m, 1e-7);
  }
  // Zero clearance, conforming surfaces: the active set barely changes with the load, so
  // the response is close to linear.
  EXPECT_NEAR(steps[2].secant_n_per_m, steps[0].secant_n_per_m, 0.05 * steps[0].secant_n_per_m);
  EXPECT_GT(steps[2].tangent_n_per_m, 0.0);
}

TEST(SphericalContact, ClearanceIsTakenUpBeforeTheSocketCarries) {
  const JointMesh j = mesh_spherical_joint(coarse());
  const fem::Vec3 down(0, 0, -1);
  JointContactOptions tight, loose;
  loose.clearance_m = 2e-6;
  const auto a = spherical_contact_load_deflection(j, down, {1000.0, 2000.0}, tight);
  const auto b = spherical_contact_load_deflection(j, down, {1000.0, 2000.0}, loose);
  for (const auto* v : {&a, &b}) {
    for (const auto& s : *v) {
      std::printf("F = %g N: deflection %.6e m, secant %.6e, tangent %.6e N/m, %zu of %zu active, %d iterations\n",
                  s.load_n, s.deflection_m, s.secant_n_per_m, s.tangent_n_per_m, s.active_nodes, s.paired_nodes,
                  s.iterations);
    }
  }
  // The free stud moves through the clearance first: the deflection grows by at least c
  // along the axis (the lowest point of the ball meets the socket after exactly c) ...
  EXPECT_GT(b[0].deflection_m - a[0].deflection_m, 0.9 * loose.clearance_m);
  // ... and the secant stiffness drops, the tangent one much less.
  EXPECT_LT(b[0].secant_n_per_m, a[0].secant_n_per_m);
  EXPECT_GT(b[1].tangent_n_per_m, b[1].secant_n_per_m);
}

}  // namespace
}  // namespace pkm::mesh
