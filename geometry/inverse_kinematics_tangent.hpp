#pragma once
// The derivative of the inverse kinematics (inverse_kinematics.hpp) with respect to the leg's
// architecture and the pose coordinates q: how the joint frames move when a, a link length, b or
// q changes; and the change of q that keeps the strokes fixed.
#include <array>

#include "geometry/pose.hpp"

namespace pkm::geometry {

/// d/dp of one limb's frame. The actuator and R-joint axes are fixed by the configuration.
struct LimbFrameTangent {
  Eigen::Vector3d r_joint_centre = Eigen::Vector3d::Zero();  ///< dBi
  Eigen::Vector3d s_joint_centre = Eigen::Vector3d::Zero();  ///< dSi
  Eigen::Vector3d link_axis = Eigen::Vector3d::Zero();       ///< dki
  double link_length_m = 0.0;                                ///< dli
  double slider_position_m = 0.0;                            ///< dDi
  double stroke_m = 0.0;                                     ///< dDi - dD0i
};

/// d/dp of a LegState.
struct LegStateTangent {
  Eigen::Vector3d platform_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_link_tip = Eigen::Vector3d::Zero();
  std::array<LimbFrameTangent, 3> limbs{};
};

/// LegParameters with every field inverse_kinematics_tangent reads zero (a, the three link
/// lengths, b, the two D0): no change of the architecture.
[[nodiscard]] LegParameters no_architecture_change() noexcept;

/// The directional derivative of `state` (solved by inverse_kinematics at state.coordinates)
/// along the parameter change `dp` and the pose change `dq`: every LegParameters field of `dp`
/// is the derivative of that parameter (1 for the one differentiated, 0 for the others; any
/// linear combination is allowed), dq that of q. Exact, by differentiating the closed form of
/// inverse_kinematics:
///   R(q): dR = [e2]x R dq2 + R2 [e1]x R1 dq1 for R = R2(q2) R1(q1) (Eq. 7 and its III form);
///   S_i = o1 + R s_i(a), with s_i linear in a and the parasitic components of o1 linear in R s_i;
///   D_i = s1.S_i + sqrt(l_i^2 - |S_i - (s1.S_i) s1|^2), so
///   dD_i = s1.dS_i + (l_i dl_i - n_i.(dS_i - (s1.dS_i) s1)) / sqrt(l_i^2 - |n_i|^2),
///   n_i = S_i - (s1.S_i) s1;  k_i = (S_i - D_i s1)/l_i,  dk_i = (dS_i - dD_i s1 - k_i dl_i)/l_i;
///   the tip o1 + b z1 moves by do1 + db z1 + b dz1.
/// Only the fields inverse_kinematics reads matter: a, the three link lengths, b and the two D0
/// (which move the stroke reading only). Limits are not the business of this function.
[[nodiscard]] LegStateTangent inverse_kinematics_tangent(const LegState& state, const LegParameters& dp,
                                                         const std::array<double, 3>& dq = {0.0, 0.0, 0.0}) noexcept;

/// The change dq of the pose coordinates that keeps the three strokes fixed under the
/// architecture change `dp`: J dq = -(d strokes/dp at fixed q), J = d strokes/dq (3 x 3, from
/// inverse_kinematics_tangent). Non-finite where J is singular (a singularity of the forward
/// kinematics).
[[nodiscard]] std::array<double, 3> fixed_stroke_pose_change(const LegState& state, const LegParameters& dp) noexcept;

}  // namespace pkm::geometry
