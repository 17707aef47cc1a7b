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
#include <Eigen/Core>

#include "fem/model.hpp"

namespace pkm::fem {

struct SolidMaterialDerivatives {
  Eigen::MatrixXd youngs;   ///< d(U^T K_s U)/dE, columns of U squared
  Eigen::MatrixXd poisson;  ///< d(U^T K_s U)/d nu
};

/// Over every solid element of `m`, U the fields on the DOFs of `dofs` (full DOFs x n).
/// Throws InputError for a degenerate element (non-positive Jacobian).
[[nodiscard]] SolidMaterialDerivatives solid_material_derivatives(const Model& m, const DofMap& dofs,
                                                                  const Eigen::MatrixXd& u);

}  // namespace pkm::fem
