#pragma once
// The leg turned rigidly as a whole: one physical problem in other axes. An FE leg built from
// the turned state has, in exact arithmetic, the stiffness T K T^T (T = diag(q, q)) of the
// unturned one; in double precision its element matrices, placements and solves round
// differently, so the difference of the two, turned back, is the rounding floor of any
// comparison of two formations of that leg.
#include <Eigen/Core>

#include "core/matrix6.hpp"
#include "geometry/pose.hpp"

namespace pkm::testing {

/// `s` turned by q about the origin: every point and direction (the coordinates and the scalar
/// lengths and strokes are kept).
inline geometry::LegState turned_leg_state(const geometry::LegState& s, const Eigen::Matrix3d& q) {
  geometry::LegState t = s;
  t.platform_centre = q * s.platform_centre;
  t.rotation = q * s.rotation;
  t.end_link_tip = q * s.end_link_tip;
  for (auto& f : t.limbs) {
    f.r_joint_centre = q * f.r_joint_centre;
    f.s_joint_centre = q * f.s_joint_centre;
    f.actuator_axis = q * f.actuator_axis;
    f.r_joint_axis = q * f.r_joint_axis;
    f.link_axis = q * f.link_axis;
  }
  return t;
}

/// A stiffness k_turned of the turned leg (frame O turned by q) back in the unturned axes:
/// T^T k_turned T.
inline core::Matrix6 turned_back(const core::Matrix6& k_turned, const Eigen::Matrix3d& q) {
  core::Matrix6 t = core::Matrix6::Zero();
  t.topLeftCorner<3, 3>() = q;
  t.bottomRightCorner<3, 3>() = q;
  return t.transpose() * k_turned * t;
}

}  // namespace pkm::testing
