#pragma once
// The derivative of the solids' strain energy with respect to their isotropic material, for
// the adjoint sensitivity of a condensed stiffness (docs/sensitivity.md, "Solid legs").
//
// For displacement fields u_i, u_j (columns of U) the solids' energy product is
//   U^T K_s U = sum_e integral over e of  lambda div u_i div u_j + 2 mu eps(u_i) : eps(u_j),
// linear in the Lame constants (lambda, mu) of each element. With
//   lambda = E nu / ((1 + nu)(1 - 2 nu)),  mu = E / (2 (1 + nu)),
//   d lambda/dE = lambda/E, d mu/dE = mu/E,
//   d lambda/d nu = E (1 + 2 nu^2) / ((1 + nu)^2 (1 - 2 nu)^2),  d mu/d nu = -E / (2 (1 + nu)^2),
// the derivatives for a change of E (or of nu) common to every solid material are the same
// integrals with (d lambda, d mu) in place of (lambda, mu). Integrated with the element's own
// quadrature, as its stiffness is (fem/solid_kernel.hpp).
//
// The shape derivative: when every node moves by s V (V a nodal field, the "design velocity"),
// with G = grad V = sum_a V_a (x) grad N_a on an element, the mapping's derivatives are exact:
//   d(grad N_a)/ds = -G^T grad N_a,   so d(grad u)/ds = -grad u G,
//   d(det J)/ds = det J tr G,
// and the energy product's integrand w det J f(grad u_i, grad u_j) has the derivative
//   w det J (tr G f + lambda (d div u_i div u_j + div u_i d div u_j)
//                   + 2 mu (d eps_i : eps_j + eps_i : d eps_j)),
// with d div u = tr(d grad u) and d eps = sym(d grad u): a derivative of the discrete energy
// along the mesh's motion, not a finite difference.
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "fem/model.hpp"

namespace pkm::fem {

struct SolidMaterialDerivatives {
  Eigen::MatrixXd youngs;   ///< d(U^T K_s U)/dE, columns of U squared
  Eigen::MatrixXd poisson;  ///< d(U^T K_s U)/d nu
};

/// Every solid material of a model: the default of solid_material_derivatives' mask.
inline constexpr std::uint32_t kEverySolidMaterial = ~0U;

/// Over the solid elements of `m` whose material index i has bit i set in `materials` (every
/// element by default; with a narrower mask, elements of materials 32 and above are left out):
/// the derivative for a change of those materials' E (or nu), the others held. U the fields on
/// the DOFs of `dofs` (full DOFs x n). Throws InputError for a degenerate element (non-positive
/// Jacobian).
[[nodiscard]] SolidMaterialDerivatives solid_material_derivatives(const Model& m, const DofMap& dofs,
                                                                  const Eigen::MatrixXd& u,
                                                                  std::uint32_t materials = kEverySolidMaterial);

/// d(U^T K_s U)/ds over every solid element of `m` when node n moves by s velocity[n] (one
/// entry per model node; nodes without solids are ignored). Throws InputError for a degenerate
/// element or a velocity of the wrong size.
[[nodiscard]] Eigen::MatrixXd solid_shape_derivative(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u,
                                                     std::span<const Vec3> velocity);

/// K_s U: the nodal forces the solids of `m` exert against the fields U (full DOFs x n).
[[nodiscard]] Eigen::MatrixXd solid_nodal_forces(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u);

}  // namespace pkm::fem
