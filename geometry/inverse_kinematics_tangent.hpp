#pragma once
// The derivative of the inverse kinematics (inverse_kinematics.hpp) with respect to the leg's
// architecture at a fixed pose q: how the joint frames move when a, a link length or b changes.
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

/// d/dp of a LegState at fixed q (the rotation R and q's own coordinate do not move).
struct LegStateTangent {
  Eigen::Vector3d platform_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_link_tip = Eigen::Vector3d::Zero();
  std::array<LimbFrameTangent, 3> limbs{};
};

/// The directional derivative of `state` (solved by inverse_kinematics at state.coordinates)
/// along the parameter change `dp`: every LegParameters field of `dp` is the
/// derivative of that parameter (1 for the one differentiated, 0 for the others; any linear
/// combination is allowed). Exact, by differentiating the closed form of inverse_kinematics:
///   S_i = o1 + R s_i(a), with s_i linear in a and the parasitic components of o1 linear in R s_i;
///   D_i = s1.S_i + sqrt(l_i^2 - |S_i - (s1.S_i) s1|^2), so
///   dD_i = s1.dS_i + (l_i dl_i - n_i.(dS_i - (s1.dS_i) s1)) / sqrt(l_i^2 - |n_i|^2),
///   n_i = S_i - (s1.S_i) s1;  k_i = (S_i - D_i s1)/l_i,  dk_i = (dS_i - dD_i s1 - k_i dl_i)/l_i;
///   the tip o1 + b z1 moves by do1 + db z1.
/// Only the fields inverse_kinematics reads matter: a, the three link lengths, b and the two D0
/// (which move the stroke reading only). Limits are not the business of this function.
[[nodiscard]] LegStateTangent inverse_kinematics_tangent(const LegState& state, const LegParameters& dp) noexcept;

}  // namespace pkm::geometry
