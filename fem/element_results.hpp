#pragma once
// Per-element results for post-processing: beam end forces, spring forces, solid strain
// and stress at the element nodes, the nodal stress averaged over the elements, von Mises.
#include <Eigen/Core>

#include "fem/model.hpp"

namespace pkm::fem {

/// Beam end forces in the beam's local frame, K_local R u_e: (N Vy Vz T My Mz) at node a
/// then at node b, as forces the nodes exert on the element. `u` is a full displacement
/// vector (one column of StaticSolution::displacements).
Eigen::Matrix<double, 12, 1> beam_end_forces(const Model& model, const DofMap& dofs, std::int32_t beam,
                                             const Eigen::VectorXd& u);

/// Spring force in its local frame: k P^T (u_b - u_a) (u_a = 0 for ground springs, sign
/// flipped so that a positive value always stretches the spring).
Vector6 spring_force(const Model& model, const DofMap& dofs, std::int32_t spring, const Eigen::VectorXd& u);

/// Strain (rows: xx yy zz yz xz xy, engineering shear) evaluated at each element node
/// (columns, element node order). Direct evaluation of the element field at the nodes:
/// exact for constant-strain states, no averaging between elements.
Eigen::Matrix<double, 6, Eigen::Dynamic> solid_nodal_strain(const Model& model, const DofMap& dofs,
                                                            std::int32_t element, const Eigen::VectorXd& u);
/// Stress D * strain at each element node [Pa].
Eigen::Matrix<double, 6, Eigen::Dynamic> solid_nodal_stress(const Model& model, const DofMap& dofs,
                                                            std::int32_t element, const Eigen::VectorXd& u);

/// The stress at the nodes 0..num_nodes-1 (columns; rows xx yy zz yz xz xy, Pa): the
/// element-node stresses of the solid elements sharing the node, averaged with equal weights
/// (a node of no solid element: zero). Smooth only where the mesh is; not a recovery.
Eigen::MatrixXd averaged_nodal_stress(const Model& model, const DofMap& dofs, const Eigen::VectorXd& u,
                                      Eigen::Index num_nodes);

/// Von Mises equivalent stress of s (xx yy zz yz xz xy):
/// sqrt(((sxx - syy)^2 + (syy - szz)^2 + (szz - sxx)^2) / 2 + 3 (syz^2 + sxz^2 + sxy^2)).
[[nodiscard]] double von_mises(const Vector6& s);

/// von_mises of averaged_nodal_stress at each of the nodes 0..num_nodes-1.
Eigen::VectorXd nodal_von_mises(const Model& model, const DofMap& dofs, const Eigen::VectorXd& u,
                                Eigen::Index num_nodes);

}  // namespace pkm::fem
