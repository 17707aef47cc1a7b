#pragma once
// The independent pose coordinates of a 3-PRS phase and the leg's state at a pose.
#include <Eigen/Core>
#include <array>

#include "geometry/leg_parameters.hpp"

namespace pkm::geometry {

/// The three independent coordinates of the platform in a configuration.
///  I:   q = (alpha, beta, zc): R = Rot(Y, beta) Rot(X, alpha) (Eq. 7), zc the height of o1.
///  III: q = (alpha', gamma, yc): R = Rot(Z, gamma) Rot(X, alpha'), yc the Y position of o1.
/// Angles in radians, lengths in metres. The other three coordinates of o1 and R are
/// dependent (the parasitic motions) and are solved from the PRS constraints.
struct PoseCoordinates {
  Configuration configuration = Configuration::I;
  std::array<double, 3> q{0.0, 0.0, 0.0};
};

/// Names of q's components in a configuration, with their units, for output.
[[nodiscard]] std::array<const char*, 3> coordinate_names(Configuration c) noexcept;

/// One PRS limb at a pose: the joint frames that the analytic and FE models use.
/// All vectors in frame O, metres; unit vectors are exactly normalised.
struct LimbFrame {
  Eigen::Vector3d r_joint_centre;  ///< Bi: R-joint centre = slider end, on the actuator axis
  Eigen::Vector3d s_joint_centre;  ///< Si: S-joint centre, on the platform
  Eigen::Vector3d actuator_axis;   ///< s1i: unit, the direction the slider moves as the stroke grows
  Eigen::Vector3d r_joint_axis;    ///< s2i: unit R-joint axis, normal to the limb plane
  Eigen::Vector3d link_axis;       ///< ki: unit vector from Bi to Si
  double link_length_m = 0.0;      ///< |BiSi|
  double slider_position_m = 0.0;  ///< Di: distance from O to Bi along s1i
  double stroke_m = 0.0;           ///< Di - D0i
};

/// The leg at a pose: platform position and orientation, the end-link tip, the three limbs.
struct LegState {
  PoseCoordinates coordinates;      ///< the independent coordinates it was solved from
  Eigen::Vector3d platform_centre;  ///< o1 in O (includes the parasitic components)
  Eigen::Matrix3d rotation;         ///< R^O_{o1}: columns are x1, y1, z1 in O
  Eigen::Vector3d end_link_tip;     ///< o1 + b z1
  std::array<LimbFrame, 3> limbs;
  /// The parasitic (dependent) coordinates: configuration I (xc, yc), III (xc, zc), metres.
  [[nodiscard]] std::array<double, 2> parasitic_m() const noexcept;
  [[nodiscard]] std::array<double, 3> strokes_m() const noexcept {
    return {limbs[0].stroke_m, limbs[1].stroke_m, limbs[2].stroke_m};
  }
};

/// S-joint centres in the platform frame o1-x1y1z1: an equilateral triangle of side a
/// centred at o1, S3 on +y1 (towards the vertex of the base triangle), S1 on the +x1 side.
[[nodiscard]] inline std::array<Eigen::Vector3d, 3> platform_joint_layout(double a) noexcept {
  const double s3 = 1.7320508075688772;  // sqrt(3)
  return {Eigen::Vector3d(a / 2, -s3 * a / 6, 0.0), Eigen::Vector3d(-a / 2, -s3 * a / 6, 0.0),
          Eigen::Vector3d(0.0, s3 * a / 3, 0.0)};
}

}  // namespace pkm::geometry
