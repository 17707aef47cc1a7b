#pragma once
// The springs' share of the adjoint of a condensed FE leg (docs/sensitivity.md): each spring's
// K_e is linear in its stiffness, so dK_e/dp = (d ln k/dp) K_e, and its term is
// (d ln k/dp) U_e^T K_e U_e. The drive's k = 2 Ksm / (mu_c ds p), the S joint's Ksp, the R
// joint's Krp; with the joints as the joint solids' matrices (bonded_solids,
// contact_tangent_solids) a joint spring depends on none of the case's inputs (Input); the
// joint solids' own inputs enter through joint_matrix_terms (the bonded matrices' derivatives
// from sensitivity/joint_solid_derivatives.hpp, the contact tangents' from
// joints/contact_tangent_derivatives.hpp).
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "analytic/physical_parameters.hpp"
#include "core/matrix6.hpp"
#include "fem/model.hpp"
#include "mesh/joint_names.hpp"
#include "mesh/leg_beam_model.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity::detail {

/// Adds every spring's term of U^T (dK/dp) U to g (one 6 x 6 per input), U the unit-load fields
/// (full DOFs of `dofs` x 6). Throws core::Error (internal) for a spring of no known part.
void add_spring_terms(const mesh::LegFeModel& leg, const fem::DofMap& dofs, const Eigen::MatrixXd& u,
                      const analytic::PhysicalParameters& p, std::array<core::Matrix6, kInputCount>& g);

/// With the joints as the joint solids' matrices (bonded or contact tangents): U^T (dK/dp) U of the leg's joints of
/// `type` (the springs of the parts limbN_s_joint or limbN_r_joint) for each d K_j/dp of `dkj` (joint frame): each
/// spring's term with its local stiffness replaced by d K_j/dp, which the frame turns as it turns K_j. Throws
/// core::Error (internal) when the leg's joints are not joint matrices (mesh::uses_joint_matrices).
[[nodiscard]] std::vector<core::Matrix6> joint_matrix_terms(const mesh::LegFeModel& leg, const fem::DofMap& dofs,
                                                            const Eigen::MatrixXd& u, mesh::JointType type,
                                                            std::span<const core::Matrix6> dkj);

}  // namespace pkm::sensitivity::detail
