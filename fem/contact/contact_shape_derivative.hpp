#pragma once
// The penalty's part of the shape derivative of a contact problem on a frozen active set, for
// the adjoint sensitivity of a contact tangent to the bodies' dimensions (docs/sensitivity.md,
// "Contact tangents").
//
// On the active set S the penalty adds the energy product
//   Phi_i^T K_c Phi_j = sum_{s in S} eps A_s (a_s . Phi_i)(a_s . Phi_j),
//   a_s . u = n . (u_s - sum_k w_k u_k),
// with A_s the slave node's tributary area, n the master sub-triangle's outward normal (made
// normal to the interface's axis when it has one) and w_k the closest point's weights on that
// sub-triangle's corners (contact.hpp). When every node moves by s V, the pairing held (the
// same master sub-triangle, the closest point on the branch it is on: inside, on an edge or at
// a corner) and eps held (a numerical parameter of the contact model, not a property of the
// bodies), each factor is a smooth function of the node positions and its rate is exact:
//   dA_s = sum over the slave sub-triangles T at s of (1/3) d|T|,  d|T| = 1/2 t . dc,
//          c = (x1 - x0) x (x2 - x0), t = c/|c|, dc = (V1 - V0) x (x2 - x0) + (x1 - x0) x (V2 - V0);
//   dn   = (I - n n^T) dc / |c| for the facet normal; with the axis e, m = n_f - (n_f . e) e:
//          n = m/|m|, dn = (I - n n^T)(dn_f - (dn_f . e) e)/|m|;
//   dw   = contact_geometry::closest_on_triangle_rate;
// so d(Phi_i^T K_c Phi_j) = sum_s eps [dA_s r_i r_j + A_s (dr_i r_j + r_i dr_j)], r = a_s . Phi,
// dr = dn . Phi_s - sum_k (dw_k n + w_k dn) . Phi_k. The gap's constant part (the initial gap,
// the clearance) does not enter the frozen-set stiffness.
//
// Limits: the pairing is held, so a node whose closest sub-triangle or branch would change
// under the motion (a point equidistant from two facets) takes the held one's rate.
#include <span>

#include <Eigen/Core>

#include "fem/contact/contact.hpp"
#include "fem/model.hpp"

namespace pkm::fem {

/// d(Phi^T K_c Phi)/ds over the active nodes of `problem` (`active`: one flag per paired node,
/// in ContactProblem::paired_nodes' order) when node n of `model` (the problem's) moves by
/// s velocity[n]; Phi the fields on the DOFs of `dofs` (full DOFs x m). Throws InputError for
/// flags or velocities of the wrong size.
[[nodiscard]] Eigen::MatrixXd contact_penalty_shape_derivative(const ContactProblem& problem, const Model& model,
                                                               const DofMap& dofs, std::span<const char> active,
                                                               const Eigen::MatrixXd& phi,
                                                               std::span<const Vec3> velocity);

/// K_c Phi: the nodal forces the active nodes' penalty exerts against the fields Phi (full DOFs
/// x m): eps A_s a_s (a_s . Phi) per active node.
[[nodiscard]] Eigen::MatrixXd contact_penalty_nodal_forces(const ContactProblem& problem, const DofMap& dofs,
                                                           std::span<const char> active, const Eigen::MatrixXd& phi);

}  // namespace pkm::fem
