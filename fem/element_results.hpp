#pragma once
// Per-element results for post-processing: beam end forces, spring forces, solid strain
// and stress at the element nodes.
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

}  // namespace pkm::fem
