#pragma once
// What the derivatives of a superelement's condensed stiffness share (docs/sensitivity.md,
// "Solid legs"): its body's interior model rebuilt from what the superelement keeps, and the
// shape derivative of the condensed energy along a nodal design velocity.
//
// A superelement's stiffness is the minimum of the body's energy over its interior, so along
// the static modes Phi (interior fields of given boundary motions) dS = Phi^T dK Phi. When the
// nodes move by s V and a face is rigidly coupled to a reference node (u_n = u_ref +
// theta x (x_n - x_ref)), the constraint moves too, and the derivative is the Lagrangian's at
// the solution:
//   dS_ij = Phi_i^T K' Phi_j + sum_faces sum_n f_n(Phi_i) . (theta_j x (V_n - V_ref)) + (i <-> j),
// K' the solids' shape derivative (fem::solid_shape_derivative, exact), f_n = (K_s Phi)_n the
// face node's coupling force, theta_j the rotation of column j at the face's reference.
//
// A face tied by the distributing (RBE3-like, uniform weights) coupling instead makes its
// reference the dependent one: u_ref = A(x) u_face, with (n face nodes, r_n = x_n - xbar about
// their centroid xbar, J = sum_n (|r_n|^2 I - r_n r_n^T) the polar tensor)
//   theta_ref = J^-1 sum_n r_n x u_n,   u_ref = ubar + theta_ref x (x_ref - xbar).
// S is then min 1/2 u^T K u over u with A u_face = u_b, whose multiplier is the reference's
// wrench lambda = S u_b; the derivative of the Lagrangian 1/2 u^T K u - lambda^T (A u_face - u_b)
// gives
//   dS = Phi^T K' Phi - (T + T^T),   T_ij = sum_faces (S e_i)_face^T (dA/ds) u_face(Phi_j),
// where, along v (dr_n = v_n - vbar, dJ = sum_n (2 r_n.dr_n I - dr_n r_n^T - r_n dr_n^T)),
//   d theta = J^-1 (sum_n dr_n x u_n - dJ theta),
//   d u_ref = d theta x (x_ref - xbar) + theta x (v_ref - vbar).
#include <Eigen/Core>
#include <span>
#include <vector>

#include "fem/model.hpp"
#include "fem/superelement.hpp"

namespace pkm::sensitivity {

/// The superelement's body as a model: its nodes (body frame), materials and solids, no
/// couplings or supports; node and DOF numbering as the superelement's recovery. Throws
/// core::Error (internal) when the superelement keeps no interior model.
[[nodiscard]] fem::Model condensed_body_model(const fem::Superelement& body);

/// A face rigidly coupled to a 6-DOF reference node of the body model.
struct RigidFace {
  fem::NodeId reference = -1;
  std::vector<fem::NodeId> nodes;
};

/// A face tied to a 6-DOF reference node by the distributing coupling (uniform weights); the
/// reference's six DOFs are rows boundary_row .. boundary_row + 5 of the superelement.
struct DistributingFace {
  fem::NodeId reference = -1;
  std::vector<fem::NodeId> nodes;
  Eigen::Index boundary_row = 0;
};

/// dS along the nodal velocity v (one per node of `m`) on the static modes `phi` (full DOFs
/// of `dofs` x n), with `forces` = fem::solid_nodal_forces(m, dofs, phi): the formula above.
[[nodiscard]] Eigen::MatrixXd condensed_shape_derivative(const fem::Model& m, const fem::DofMap& dofs,
                                                         const Eigen::MatrixXd& phi, const Eigen::MatrixXd& forces,
                                                         std::span<const RigidFace> faces,
                                                         std::span<const fem::Vec3> v);

/// The distributing faces' term -(T + T^T) of dS along v (above), for the static modes `phi`
/// and the condensed stiffness `s` (boundary DOFs squared) they belong to; add it to
/// condensed_shape_derivative's with no rigid faces.
[[nodiscard]] Eigen::MatrixXd distributing_faces_shape_derivative(const fem::Model& m, const fem::DofMap& dofs,
                                                                  const Eigen::MatrixXd& phi, const Eigen::MatrixXd& s,
                                                                  std::span<const DistributingFace> faces,
                                                                  std::span<const fem::Vec3> v);

}  // namespace pkm::sensitivity
