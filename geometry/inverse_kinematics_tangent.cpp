#include "geometry/inverse_kinematics_tangent.hpp"

#include <Eigen/LU>

#include "geometry/rotation.hpp"

namespace pkm::geometry {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// dR for R = R2(q2) R1(q1): R1 = Rot(X) in both configurations, R2 = Rot(Y) (I) or Rot(Z) (III).
Eigen::Matrix3d rotation_tangent(const LegState& state, const std::array<double, 3>& dq) noexcept {
  const PoseCoordinates& q = state.coordinates;
  const Eigen::Vector3d axis2 =
      q.configuration == Configuration::I ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d r2 = q.configuration == Configuration::I ? rot_y(q.q[1]) : rot_z(q.q[1]);
  return skew(axis2) * state.rotation * dq[1] + r2 * skew(Eigen::Vector3d::UnitX()) * rot_x(q.q[0]) * dq[0];
}

}  // namespace

LegParameters no_architecture_change() noexcept {
  LegParameters d;
  d.platform_side_m = d.link_length_prrs_m = d.link_length_prps_config1_m = d.link_length_prps_config3_m = 0.0;
  d.end_link_m = d.zero_stroke_position_prrs_m = d.zero_stroke_position_prps_m = 0.0;
  return d;
}

LegStateTangent inverse_kinematics_tangent(const LegState& state, const LegParameters& dp,
                                           const std::array<double, 3>& dq) noexcept {
  const Configuration c = state.coordinates.configuration;
  const Eigen::Matrix3d& r = state.rotation;
  const Eigen::Matrix3d dr = rotation_tangent(state, dq);
  LegStateTangent t;
  // d(R s_i) = dR s_i + R ds_i, the layout s_i = R^T (S_i - o1) linear in a: ds_i = s_i(1) da.
  const auto unit_layout = platform_joint_layout(1.0);
  std::array<Eigen::Vector3d, 3> d_arm;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d local = r.transpose() * (state.limbs[i].s_joint_centre - state.platform_centre);
    d_arm[i] = dr * local + r * (dp.platform_side_m * unit_layout[i]);
  }
  if (c == Configuration::I) {
    t.platform_centre = Eigen::Vector3d(-d_arm[2].x(), -d_arm[0].y(), dq[2]);
  } else {
    t.platform_centre = Eigen::Vector3d(-d_arm[2].x(), dq[2], -d_arm[0].z());
  }
  const double b = (state.end_link_tip - state.platform_centre).dot(r.col(2));
  t.end_link_tip = t.platform_centre + dp.end_link_m * r.col(2) + b * dr.col(2);

  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LimbFrame& f = state.limbs[ui];
    LimbFrameTangent& d = t.limbs[ui];
    d.s_joint_centre = t.platform_centre + d_arm[ui];
    d.link_length_m = link_length_m(dp, c, i);
    const Eigen::Vector3d& s1 = f.actuator_axis;
    const double along = s1.dot(f.s_joint_centre);
    const double d_along = s1.dot(d.s_joint_centre);
    const Eigen::Vector3d normal = f.s_joint_centre - along * s1;
    const Eigen::Vector3d d_normal = d.s_joint_centre - d_along * s1;
    // sqrt(l^2 - |n|^2) = D_i - s1.S_i, the component of B_i - S_i along s1 (the '+' branch):
    // -l k.s1, zero at an actuation singularity.
    const double root = f.slider_position_m - along;
    d.slider_position_m = d_along + (f.link_length_m * d.link_length_m - normal.dot(d_normal)) / root;
    d.stroke_m = d.slider_position_m - zero_stroke_position_m(dp, i);
    d.r_joint_centre = d.slider_position_m * s1;
    d.link_axis = (d.s_joint_centre - d.r_joint_centre - f.link_axis * d.link_length_m) / f.link_length_m;
  }
  return t;
}

std::array<double, 3> fixed_stroke_pose_change(const LegState& state, const LegParameters& dp) noexcept {
  const LegParameters none = no_architecture_change();
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k) {
    std::array<double, 3> unit{0.0, 0.0, 0.0};
    unit[static_cast<std::size_t>(k)] = 1.0;
    const LegStateTangent t = inverse_kinematics_tangent(state, none, unit);
    for (int i = 0; i < 3; ++i) j(i, k) = t.limbs[static_cast<std::size_t>(i)].stroke_m;
  }
  const LegStateTangent t = inverse_kinematics_tangent(state, dp);
  const Eigen::Vector3d ds(t.limbs[0].stroke_m, t.limbs[1].stroke_m, t.limbs[2].stroke_m);
  const Eigen::Vector3d dq = j.partialPivLu().solve(-ds);
  return {dq.x(), dq.y(), dq.z()};
}

}  // namespace pkm::geometry
