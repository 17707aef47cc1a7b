#pragma once
// The bonded joint's stiffness: the S or R joint solid of mesh/joint_models.hpp with its
// parts bonded, its mounting faces held and its loaded face rigidly coupled to the centre,
// solved and condensed onto the centre (one factorization). SI units.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fem/static_analysis.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::joints {

/// Stiffness of the joint along each direction d: a force through the joint centre with
/// no moment (the joints transmit forces only: an S joint no moment at all, an R joint
/// none about its axis), k = 1 / (d^T C_tt d) with C the reference node's 6x6 compliance.
struct JointStiffness {
  std::vector<mesh::JointDirection> direction_ids;
  std::vector<fem::Vec3> directions;
  std::vector<double> stiffness_n_per_m;
  fem::Condensation condensation;
  std::int64_t num_dofs = 0;   ///< full DOFs of the model
  double solve_seconds = 0.0;  ///< analysis + condensation (+ fields) wall time
  /// Only with `with_fields`: the field of a 1 N force along each direction at the joint
  /// centre (linear: scale by the load). displacement_m: (3 x mesh nodes) x directions,
  /// node-major (ux uy uz of mesh node 0, ...); von_mises_pa: mesh nodes x directions, the
  /// nodal stress averaged over the elements sharing the node, then von Mises.
  Eigen::MatrixXd displacement_m;
  Eigen::MatrixXd von_mises_pa;
};
[[nodiscard]] JointStiffness extract_bonded_stiffness(const mesh::JointMesh& joint, bool with_fields = false);

}  // namespace pkm::joints
