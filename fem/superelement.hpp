#pragma once
// Static (Guyan) condensation of a linear-elastic sub-model onto boundary nodes: a
// superelement, a dense symmetric matrix on the boundary DOFs that a Model places by a rigid
// motion and assembles like any other element (Model::add_superelement).
//
// Method (exact in linear elasticity, not an approximation):
//   A free body is supported statically determinately on six "anchor" DOFs s of its boundary
//   (the six DOFs of a 6-DOF boundary node, or 3-2-1 translations of three 3-DOF nodes), so
//   the supports remove the rigid-body motions and stress nothing. The remaining boundary DOFs
//   f are loaded one by one with unit loads (one factorization, n_f solves); their
//   displacements give the compliance C_ff and K_c = C_ff^-1 (the stiffness with s held).
//   Any boundary motion u_b is a rigid motion R alpha matched to the anchor,
//   alpha = R_s^-1 u_s, plus a deformation delta_f = u_f - R_f alpha with delta_s = 0, and
//   the strain energy depends on the deformation only, so
//       K = H^T K_c H,   H = [-R_f R_s^-1 | I]   (columns in the order s, f),
//   where R (boundary DOFs x 6) holds the rigid modes u = t + theta x (x - x_0), theta.
//   K R = 0 by construction; K has six rigid modes and is otherwise positive definite.
//   A sub-model that already has supports is not free: no anchor, K = C_bb^-1 over all
//   boundary DOFs.
// Recovery: the sub-model's displacement for a boundary motion u_b is
//   u = R_full alpha + Psi delta_f,   Psi = U_f K_c,
// U_f being the unit-load displacement fields, kept with the superelement.
//
// Every quantity is in the sub-model's own frame ("body frame"); the boundary DOFs are
// ordered node by node, each node's 3 or 6 DOFs (ux uy uz [rx ry rz]).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fem/model.hpp"
#include "fem/static_analysis.hpp"
#include "fem/types.hpp"

namespace pkm::fem {

struct Superelement {
  std::string name;                      ///< for messages ("link 280 mm tet10 1.5 mm")
  std::vector<Vec3> boundary_positions;  ///< body frame [m]
  std::vector<int> boundary_num_dofs;    ///< 3 or 6 per boundary node
  Eigen::MatrixXd stiffness;             ///< boundary DOFs squared, body frame, symmetric
  bool free = true;                      ///< no supports in the sub-model: six rigid modes
  // Interior recovery (body frame): the sub-model's node positions and DOF counts, the anchor
  // and the deformation modes.
  std::vector<Vec3> model_positions;
  std::vector<int> model_num_dofs;
  std::vector<NodeId> boundary_model_nodes;  ///< the sub-model node of each boundary node
  std::vector<SolidElement> model_solids;    ///< the sub-model's solids (for drawing a recovery)
  std::vector<IsotropicMaterial> model_materials;
  std::vector<int> anchor_dofs;  ///< boundary-DOF indices of s (empty when not free)
  std::vector<int> loaded_dofs;  ///< boundary-DOF indices of f
  Eigen::MatrixXd recovery;      ///< Psi: full sub-model DOFs x f

  [[nodiscard]] int num_boundary_dofs() const { return static_cast<int>(stiffness.rows()); }
  /// Offset of boundary node i's first DOF in the boundary-DOF order.
  [[nodiscard]] int boundary_offset(std::size_t node) const;
};

struct SuperelementOptions {
  AnalysisOptions analysis;
  /// Rigid-mode check of a free superelement, on K scaled to N/m (rotations times the body's
  /// size): the six smallest |eigenvalues| at most this fraction of the largest, the seventh
  /// above it.
  double rigid_mode_fraction = 1e-9;
  /// ||K - K^T||_max / ||K||_max above this throws (K is then symmetrized).
  double max_asymmetry = 1e-8;
};

/// What the build found (reported with the superelement).
struct SuperelementReport {
  std::int64_t model_dofs = 0;
  double asymmetry = 0.0;               ///< before symmetrization
  double seventh_eigen_fraction = 0.0;  ///< lambda_7 / lambda_max (free; scaled K)
  double sixth_eigen_fraction = 0.0;    ///< |lambda_6| / lambda_max (free; scaled K)
  double max_backward_error = 0.0;
  double seconds = 0.0;
};

/// Condenses `model` onto `boundary` (distinct nodes of it, in the order the superelement's
/// DOFs take). Throws InputError for an empty or repeated boundary, a free body whose
/// boundary cannot anchor it (no 6-DOF node and fewer than three non-collinear nodes), and
/// FemError when the rigid-mode or symmetry check fails or the solve does.
[[nodiscard]] Superelement condense_to_superelement(const Model& model, std::span<const NodeId> boundary,
                                                    const std::string& name, const SuperelementOptions& options = {},
                                                    SuperelementReport* report = nullptr);

/// The rigid-mode and symmetry checks of condense_to_superelement on a given superelement
/// (for one read from a cache); throws FemError naming the superelement when they fail.
void check_superelement(const Superelement& s, const SuperelementOptions& options = {},
                        SuperelementReport* report = nullptr);

/// Interior recovery: the sub-model's displacements (full DOFs, body frame) for the boundary
/// displacements `u_boundary` (body frame; columns are load cases).
[[nodiscard]] Eigen::MatrixXd recover_interior(const Superelement& s, const Eigen::MatrixXd& u_boundary);

/// The rows of `u` (full DOFs of `dofs` x load cases) at a placed superelement's boundary
/// DOFs, in the body's boundary-DOF order and turned into its frame (each 3-block by R^T): the
/// boundary motions that recover_interior and the body's own matrices take.
[[nodiscard]] Eigen::MatrixXd boundary_motion_in_body_frame(const SuperelementInstance& s, const DofMap& dofs,
                                                            const Eigen::MatrixXd& u);

/// Each 3-row block of `u` turned by `q` (a body-frame field into frame O with q = R).
[[nodiscard]] Eigen::MatrixXd rotate_row_blocks(const Mat3& q, const Eigen::MatrixXd& u);

/// Rigid-body modes (rows: DOFs of the given nodes, node by node; columns: tx ty tz rx ry rz
/// about `origin`).
[[nodiscard]] Eigen::MatrixXd rigid_modes(std::span<const Vec3> positions, std::span<const int> num_dofs,
                                          const Vec3& origin);

}  // namespace pkm::fem
