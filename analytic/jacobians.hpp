#pragma once
// Jacobians of constraints (Eq. 33) and actuations (Eq. 36) of the 3-PRS phases, and the
// homogenised overall Jacobian (Eq. 37). Fixed size, no allocation.
#include <Eigen/Core>

#include "analytic/model_options.hpp"
#include "analytic/screw.hpp"
#include "geometry/pose.hpp"

namespace pkm::analytic {

using Matrix36d = Eigen::Matrix<double, 3, 6>;

/// The position in O of a named reference point at a pose: O, o1 or the end-link tip.
[[nodiscard]] Eigen::Vector3d reference_point_position(const geometry::LegState& s, ReferencePoint r) noexcept;

/// Eq. 33: row i is the reciprocal screw of limb i, w_ci = [s2i; (Si - P) x s2i]: the
/// constraint force along the R axis through the S-joint centre. Jc t is the displacement of
/// each Si along its s2i for the twist t about P; for every motion the leg allows, Jc t = 0.
[[nodiscard]] Matrix36d constraint_jacobian(const geometry::LegState& s, const Eigen::Vector3d& p) noexcept;

/// Eq. 36: row i is w_ai / (ki . s1i) with w_ai = [ki; (Si - P) x ki] (inverse_projection),
/// or w_ai itself (none). With the scaling, Ja t is the slider displacement dDi needed for
/// the twist t with all links rigid (ki . (dSi - dDi s1i) = 0). Throws StiffnessError if
/// ki . s1i = 0 (the limb is at an actuation singularity) and the scaling is asked for.
[[nodiscard]] Matrix36d actuation_jacobian(const geometry::LegState& s, const Eigen::Vector3d& p,
                                           ActuationRowScaling scaling);

/// Eq. 37: J = [Ja; Jc] H, H = diag(I3, s I3), s = homogenisation_scale(h, a).
[[nodiscard]] Matrix6 overall_jacobian(const Matrix36d& ja, const Matrix36d& jc, Homogenisation h, double a) noexcept;

}  // namespace pkm::analytic
