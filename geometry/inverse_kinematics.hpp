#pragma once
// Inverse kinematics of the 3-PRS phases (Eqs. 6-11), with the parasitic motions solved.
#include <optional>

#include "geometry/pose.hpp"

namespace pkm::geometry {

/// Why an inverse-kinematics evaluation has no solution.
struct IkFailure {
  int limb = 0;                  ///< 0-based limb whose link cannot reach
  double reach_deficit_m = 0.0;  ///< distance from Si to the actuator line minus the link length
};

/// Solves the leg at the pose given by its independent coordinates.
///
/// Frame O: origin at the intersection of the actuator axes (midpoint of the base edge),
/// Y towards the base vertex, Z up. Actuator axes s11 = +X, s12 = -X, s13 = +Y; the slider
/// end Bi = Di s1i. R-joint axes: configuration I (Y, Y, X), III (Z, Z, X).
/// Steps: R from q (Eq. 7 or its III counterpart); the PRS constraints si2 . (Si - Bi) = 0
/// fix the parasitic coordinates in closed form (I: xc = -(R p3)_x, yc = -(R p1)_y;
/// III: xc = -(R p3)_x, zc = -(R p1)_z); then |Bi Si| = li (Eq. 9) gives
/// Di = s1i . Si + sqrt(li^2 - |Si - (s1i . Si) s1i|^2), the '+' branch (slider outboard of the
/// foot of Si, link leaning in towards the platform), which is the paper's branch at q = 0.
/// Returns the failure instead of a state when a link cannot reach its actuator line.
/// Does not allocate; no limit of Eqs. 12-14 is checked here (see joint_limits.hpp).
[[nodiscard]] std::optional<LegState> try_inverse_kinematics(const LegParameters& p, const PoseCoordinates& pose,
                                                             IkFailure* failure = nullptr) noexcept;

/// As try_inverse_kinematics, but throws PoseError naming the limb and the values.
[[nodiscard]] LegState inverse_kinematics(const LegParameters& p, const PoseCoordinates& pose);

/// Platform orientation R^O_{o1} for the independent angles of a configuration.
[[nodiscard]] Eigen::Matrix3d platform_rotation(Configuration c, double angle1_rad, double angle2_rad) noexcept;

}  // namespace pkm::geometry
