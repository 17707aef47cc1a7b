// The contact tangent's derivatives with respect to the joint parts' E and nu
// (joints/contact_tangent_derivatives.hpp) against central differences of the tangent computed
// again with the part's material changed on the same mesh (slow: two contact tangents per
// input, coarse S and R joints). The difference holds the penalty as the derivative does:
// eps = factor E_min / h follows min(E), so the perturbed tangent takes the penalty factor
// scaled by E_min / E_min' (the stabilising springs are removed exactly whatever their value).
// Each perturbed tangent must keep the preload's number of active nodes, where a change of the
// active set shows: across such a change the tangent jumps and no difference is a derivative
// (at 500 N a node of the coarse R joint leaves contact when the eye or the clevis changes its
// E by 0.1 %; h = 0.01 % keeps the set).
//
// Step and bar: h = 1e-4 p. The tangents carry the rounding of their frozen-set solves, which
// each tangent measures as the asymmetry of its compliance before it is symmetrised
// (FrozenSetTangent::asymmetry, relative to the compliance's diagonal: about 1e-14 here); the
// difference divides it by h. The bar is 1e-6 plus that rounding, (a+ + a-) / (2 h/p); the truncation, h^2/6 of a
// smooth rational function of p, is below 2e-9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "joints/contact_tangent_derivatives.hpp"
#include "mesh/joint_models.hpp"
#include "tangent_differences.hpp"

namespace pkm::joints {
namespace {

double min_modulus(const mesh::JointMesh& j) {
  double e = j.part_materials.front().youngs_modulus_pa;
  for (const auto& m : j.part_materials) e = std::min(e, m.youngs_modulus_pa);
  return e;
}

struct Tangent {
  core::Matrix6 stiffness;
  double asymmetry = 0.0;
};

// The tangent with the input's parts' constant set to `value`, the penalty held.
Tangent tangent_at(mesh::JointMesh j, mesh::JointType type, const sensitivity::JointSolidInput& in, double value,
                   ContactTangentOptions o, std::size_t expected_active) {
  const double e_min = min_modulus(j);
  for (std::size_t i = 0; i < j.part_materials.size(); ++i) {
    if (((in.material_parts >> i) & 1U) == 0U) continue;
    (in.poisson_ratio ? j.part_materials[i].poisson_ratio : j.part_materials[i].youngs_modulus_pa) = value;
  }
  o.contact.penalty_factor *= e_min / min_modulus(j);
  const JointContactTangent t = joint_contact_tangent(j, type, o);
  EXPECT_EQ(t.parts.front().active_nodes, expected_active) << in.key << " = " << value << ": the active set moved";
  return {t.stiffness, t.parts.front().asymmetry};
}

void expect_material_derivatives_are_central_differences(mesh::JointType type) {
  const mesh::JointBody body = test::coarse_contact_body(type);
  const mesh::JointMesh j = type == mesh::JointType::spherical ? mesh::mesh_spherical_joint(body.spherical)
                                                               : mesh::mesh_revolute_joint(body.revolute);
  ContactTangentOptions o;
  o.preload_n = 500.0;
  const ContactTangentInputDerivatives d =
      contact_tangent_input_derivatives(body, j, joint_contact_tangent(j, type, with_input_derivatives(body, j, o)));
  const core::Matrix6& k = d.tangent.stiffness;
  // Euler: the frozen-set tangent is homogeneous of degree 1 in the parts' E and the penalty
  // together, so K - sum_parts E dK/dE is the penalty's share eps dK/deps: positive
  // semi-definite (a stiffer penalty stiffens), and small next to K (the penalty, 100 E / h, is
  // far stiffer than the parts beside it): each diagonal entry below 1e-2 of K's.
  core::Matrix6 moduli = core::Matrix6::Zero();
  for (std::size_t n = 0; n < d.inputs.size(); ++n)
    if (d.inputs[n].material_parts != 0U && !d.inputs[n].poisson_ratio) moduli += d.inputs[n].value_si * d.dk[n];
  const core::Matrix6 penalty = k - moduli;
  const Eigen::SelfAdjointEigenSolver<core::Matrix6> share(0.5 * (penalty + penalty.transpose()));
  const double k_norm = Eigen::SelfAdjointEigenSolver<core::Matrix6>(k).eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_GE(share.eigenvalues().minCoeff(), -1e-9 * k_norm);
  double largest_share = 0.0;
  for (int a = 0; a < 6; ++a) {
    if (k(a, a) == 0.0) continue;
    largest_share = std::max(largest_share, penalty(a, a) / k(a, a));
  }
  std::printf("%s tangent: the penalty's share of K_ii, K_ii - sum_parts E dK_ii/dE, at most %.2e of K_ii\n",
              type == mesh::JointType::spherical ? "S" : "R", largest_share);
  EXPECT_LT(largest_share, 1e-2);
  const std::size_t active = d.tangent.parts.front().active_nodes;
  ASSERT_EQ(d.inputs.size(), d.dk.size());
  int materials = 0;
  for (std::size_t n = 0; n < d.inputs.size(); ++n) {
    const auto& in = d.inputs[n];
    if (in.material_parts == 0U) continue;  // a dimension: the shape derivatives' test
    ++materials;
    ASSERT_TRUE(in.differentiated) << in.key;
    const double p = in.value_si, h = 1e-4 * p;
    const Tangent up = tangent_at(j, type, in, p + h, o, active), down = tangent_at(j, type, in, p - h, o, active);
    const core::Matrix6 fd = (up.stiffness - down.stiffness) / (2.0 * h);
    const double bar = 1e-6 + (up.asymmetry + down.asymmetry) / (2.0 * h / p);
    const auto [worst, size] = test::compare_with_difference(k, d.dk[n], fd, p, in.key);
    std::printf(
        "%s tangent, d/d %-8s: adjoint vs central difference %.2e of sqrt(K_ii K_jj)/p (bar %.2e; largest entry "
        "%.3f)\n",
        type == mesh::JointType::spherical ? "S" : "R", in.symbol.c_str(), worst, bar, size);
    EXPECT_LT(worst, bar) << in.key;
    EXPECT_GT(size, 1e-6) << in.key << ": the difference does not move";
  }
  EXPECT_EQ(materials, type == mesh::JointType::spherical ? 4 : 6);
}

TEST(ContactTangentDerivatives, TheSphericalTangentsMaterialDerivativesAreCentralDifferences) {
  expect_material_derivatives_are_central_differences(mesh::JointType::spherical);
}

TEST(ContactTangentDerivatives, TheRevoluteTangentsMaterialDerivativesAreCentralDifferences) {
  expect_material_derivatives_are_central_differences(mesh::JointType::revolute);
}

}  // namespace
}  // namespace pkm::joints
