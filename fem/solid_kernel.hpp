#pragma once
// Isotropic linear-elastic stiffness and stress recovery of isoparametric solids.
// Templates over the element families of solid_shapes.hpp; fixed-size, no allocation.
#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/LU>

#include "fem/error.hpp"
#include "fem/solid_shapes.hpp"

namespace pkm::fem {

template <int N>
using SolidCoords = Eigen::Matrix<double, 3, N>;  ///< column a = position of node a
template <int N>
using SolidMatrix = Eigen::Matrix<double, 3 * N, 3 * N>;

/// Cartesian shape gradients dN/dx (N x 3) at natural point xi; returns det J.
/// Throws InputError when det J <= 0 (inverted or degenerate element).
template <class E>
double cartesian_gradients(const SolidCoords<E::num_nodes>& x, const Eigen::Vector3d& xi,
                           ShapeGradients<E::num_nodes>& dndx) {
  const ShapeGradients<E::num_nodes> dn = E::gradients(xi);
  const Eigen::Matrix3d jac = x * dn;  // J_ij = dx_i / dxi_j
  const double det = jac.determinant();
  if (!(det > 0.0)) {
    throw InputError(fmt::format("solid element: non-positive Jacobian determinant {} at ({}, {}, {})", det, xi.x(),
                                 xi.y(), xi.z()));
  }
  dndx = dn * jac.inverse();
  return det;
}

/// Element stiffness K = sum_q w_q det J_q B^T D B, written per node pair for isotropy:
///   K_ab,ij = sum_q w det J (lambda dN_a/dx_i dN_b/dx_j + mu dN_a/dx_j dN_b/dx_i
///                            + mu delta_ij grad N_a . grad N_b).
/// DOF order: (ux, uy, uz) of node 0, node 1, ...
template <class E>
void solid_stiffness(const SolidCoords<E::num_nodes>& x, double lambda, double mu, SolidMatrix<E::num_nodes>& k) {
  constexpr int n = E::num_nodes;
  k.setZero();
  ShapeGradients<n> g;
  for (const QuadraturePoint& q : E::quadrature) {
    const double w = q.weight * cartesian_gradients<E>(x, Eigen::Vector3d(q.xi, q.eta, q.zeta), g);
    const double wl = w * lambda;
    const double wm = w * mu;
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a <= b; ++a) {
        const double dot = wm * g.row(a).dot(g.row(b));
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) {
            k(3 * a + i, 3 * b + j) += wl * g(a, i) * g(b, j) + wm * g(a, j) * g(b, i);
          }
          k(3 * a + i, 3 * b + i) += dot;
        }
      }
    }
  }
  // Fill the lower block triangle from the upper.
  for (int b = 0; b < n; ++b)
    for (int a = b + 1; a < n; ++a)
      k.template block<3, 3>(3 * a, 3 * b) = k.template block<3, 3>(3 * b, 3 * a).transpose();
}

/// Strain (Voigt xx yy zz yz xz xy, engineering shear) at natural point xi from the nodal
/// displacements u (3 x N).
template <class E>
Eigen::Matrix<double, 6, 1> solid_strain(const SolidCoords<E::num_nodes>& x,
                                         const Eigen::Matrix<double, 3, E::num_nodes>& u, const Eigen::Vector3d& xi) {
  ShapeGradients<E::num_nodes> g;
  cartesian_gradients<E>(x, xi, g);
  const Eigen::Matrix3d h = u * g;  // displacement gradient du_i/dx_j
  Eigen::Matrix<double, 6, 1> e;
  e << h(0, 0), h(1, 1), h(2, 2), h(1, 2) + h(2, 1), h(0, 2) + h(2, 0), h(0, 1) + h(1, 0);
  return e;
}

}  // namespace pkm::fem
