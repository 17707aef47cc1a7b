#pragma once
// The limits of Section 2.2: strokes and their segments, S- and R-joint angles (Eqs. 12, 13),
// interference between links (Eq. 14).
#include <array>

#include "geometry/pose.hpp"

namespace pkm::geometry {

enum class Limit { none, stroke_low, stroke_high, s_joint_angle, r_joint_angle, interference };
[[nodiscard]] const char* to_string(Limit l) noexcept;

/// Joint angles and link distances at a pose, with their conventions:
///  theta_i = arccos(ki . z1): S-joint angle between the link and the socket axis, taken as
///            the platform normal z1 (Eq. 12 with Sci = z1);
///  delta_i = arccos(ki . s1i): R-joint angle between the link and the actuator axis
///            (Eq. 13 with bi = s1i, the pushing direction);
///  d_ij    = shortest distance between the centre lines BiSi and BjSj (Eq. 14), pairs
///            (1,2), (1,3), (2,3).
struct JointAngles {
  std::array<double, 3> s_joint_rad{};
  std::array<double, 3> r_joint_rad{};
  std::array<double, 3> link_distance_m{};
};

[[nodiscard]] JointAngles joint_angles(const LegState& st) noexcept;

/// Margins to every limit, positive when satisfied: stroke - min, max - stroke,
/// min(theta - theta_min, theta_max - theta), likewise delta, and d_ij - d. SI units.
struct LimitMargins {
  std::array<double, 3> stroke_low_m{};
  std::array<double, 3> stroke_high_m{};
  std::array<double, 3> s_joint_rad{};
  std::array<double, 3> r_joint_rad{};
  std::array<double, 3> interference_m{};
};

[[nodiscard]] LimitMargins limit_margins(const LegParameters& p, const LegState& st,
                                         const JointAngles& angles) noexcept;

/// The first violated limit (in the order stroke, S joint, R joint, interference), or
/// Limit::none. `index` is the 0-based limb, or the pair index for interference.
struct LimitViolation {
  Limit limit = Limit::none;
  int index = 0;
  double value = 0.0;  ///< the offending value (stroke m, angle rad, distance m)
  double bound = 0.0;  ///< the bound it crosses
};

/// Slack of the limit checks: poses that sit on a bound (the home poses put strokes exactly
/// at a segment end) are accepted when forward kinematics lands them there to round-off.
inline constexpr double kStrokeTolerance_m = 1e-9;
inline constexpr double kAngleTolerance_rad = 1e-9;

/// Checks all limits, each with the slack above. The interference check (CGAL) runs only
/// when the cheaper ones pass.
[[nodiscard]] LimitViolation first_violation(const LegParameters& p, const LegState& st) noexcept;

/// Throws PoseError naming the limb (or link pair), the limit, the value and the bound.
void require_within_limits(const LegParameters& p, const LegState& st);

/// Link pairs of the interference check, 0-based: {0,1}, {0,2}, {1,2}.
inline constexpr std::array<std::array<int, 2>, 3> link_pairs{{{0, 1}, {0, 2}, {1, 2}}};

}  // namespace pkm::geometry
