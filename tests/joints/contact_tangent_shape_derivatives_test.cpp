// The contact tangent's derivatives with respect to the joints' dimensions
// (joints/contact_tangent_derivatives.hpp) against central differences of the tangent computed
// again on the joint's mesh morphed by +-h V, V the dimension's design velocity (the bonded
// joint's, sensitivity::joint_design_velocity): the whole contact pipeline on the moved mesh,
// its interface copies, pairing search, preload solve and unit increments anew. The
// difference holds what the derivative holds: the penalty eps (the base tangent's, passed as
// JointContactOptions::penalty_n_per_m3; the factor would make it follow the moved shortest
// edge) and the active set (each moved tangent must keep the preload's number of active and
// paired nodes, else no difference is a derivative). Coarse S and R joints, slow: two contact
// tangents per dimension.
//
// Step and bar: h = 1e-4 p. The tangents carry the rounding of their frozen-set solves, which
// each measures as the asymmetry of its compliance before it is symmetrised
// (FrozenSetTangent::asymmetry); the difference divides it by 2 h/p. The bar is 1e-6 plus that
// rounding, (a+ + a-) / (2 h/p), of sqrt(K_ii K_jj)/p; the truncation, (h/p)^2/6 times a smooth
// function of the mesh's positions, is far below it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "joints/contact_tangent_derivatives.hpp"
#include "mesh/joint_models.hpp"
#include "sensitivity/joint_solid_derivatives.hpp"
#include "tangent_differences.hpp"

namespace pkm::joints {
namespace {

mesh::JointMesh morphed(mesh::JointMesh m, const std::vector<fem::Vec3>& v, double s) {
  for (std::size_t n = 0; n < m.mesh.nodes.size(); ++n) m.mesh.nodes[n] += s * v[n];
  return m;
}

void expect_shape_derivatives_are_central_differences(mesh::JointType type) {
  const mesh::JointBody body = test::coarse_contact_body(type);
  const mesh::JointMesh j = type == mesh::JointType::spherical ? mesh::mesh_spherical_joint(body.spherical)
                                                               : mesh::mesh_revolute_joint(body.revolute);
  ContactTangentOptions o;
  o.preload_n = 500.0;
  const ContactTangentInputDerivatives d =
      contact_tangent_input_derivatives(body, j, joint_contact_tangent(j, type, with_input_derivatives(body, j, o)));
  const FrozenSetTangent& base = d.tangent.parts.front();
  const core::Matrix6& k = d.tangent.stiffness;
  ContactTangentOptions held = o;
  held.contact.penalty_n_per_m3 = base.penalty_n_per_m3;
  const char* joint = type == mesh::JointType::spherical ? "S" : "R";
  int dimensions = 0;
  for (std::size_t n = 0; n < d.inputs.size(); ++n) {
    const sensitivity::JointSolidInput& in = d.inputs[n];
    if (in.material_parts != 0U) continue;
    ASSERT_TRUE(in.differentiated) << in.key;
    ++dimensions;
    const std::vector<fem::Vec3> v = sensitivity::joint_mesh_design_velocity(body, in.key, j);
    const double p = in.value_si, h = 1e-4 * std::abs(p);
    const JointContactTangent up = joint_contact_tangent(morphed(j, v, h), type, held);
    const JointContactTangent down = joint_contact_tangent(morphed(j, v, -h), type, held);
    for (const JointContactTangent* t : {&up, &down}) {
      EXPECT_EQ(t->parts.front().active_nodes, base.active_nodes) << in.key << ": the active set moved";
      EXPECT_EQ(t->parts.front().paired_nodes, base.paired_nodes) << in.key << ": the pairing moved";
    }
    const core::Matrix6 fd = (up.stiffness - down.stiffness) / (2.0 * h);
    const double bar = 1e-6 + (up.parts.front().asymmetry + down.parts.front().asymmetry) / (2.0 * h / std::abs(p));
    const auto [worst, size] = test::compare_with_difference(k, d.dk[n], fd, p, in.key);
    std::printf(
        "%s tangent, d/d %-10s: adjoint vs central difference %.2e of sqrt(K_ii K_jj)/p (bar %.2e; largest "
        "elasticity %.3f)\n",
        joint, in.symbol.c_str(), worst, bar, size);
    EXPECT_LT(worst, bar) << in.key;
    EXPECT_GT(size, 1e-4) << in.key << ": the difference does not move";
  }
  EXPECT_EQ(dimensions, type == mesh::JointType::spherical ? 6 : 8);
}

TEST(ContactTangentShapeDerivatives, TheSphericalTangentsDimensionDerivativesAreCentralDifferencesOnTheMorphedMesh) {
  expect_shape_derivatives_are_central_differences(mesh::JointType::spherical);
}

TEST(ContactTangentShapeDerivatives, TheRevoluteTangentsDimensionDerivativesAreCentralDifferencesOnTheMorphedMesh) {
  expect_shape_derivatives_are_central_differences(mesh::JointType::revolute);
}

}  // namespace
}  // namespace pkm::joints
