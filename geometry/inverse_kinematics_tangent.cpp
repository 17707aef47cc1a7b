#include "geometry/inverse_kinematics_tangent.hpp"

#include <cmath>

namespace pkm::geometry {

LegStateTangent inverse_kinematics_tangent(const LegState& state, const LegParameters& dp) noexcept {
  const Configuration c = state.coordinates.configuration;
  LegStateTangent t;
  // The layout is linear in a: d s_i = s_i(1) da.
  const auto unit_layout = platform_joint_layout(1.0);
  std::array<Eigen::Vector3d, 3> d_local;
  for (std::size_t i = 0; i < 3; ++i) d_local[i] = dp.platform_side_m * unit_layout[i];
  const Eigen::Vector3d d_rp1 = state.rotation * d_local[0];
  const Eigen::Vector3d d_rp3 = state.rotation * d_local[2];
  if (c == Configuration::I) {
    t.platform_centre = Eigen::Vector3d(-d_rp3.x(), -d_rp1.y(), 0.0);
  } else {
    t.platform_centre = Eigen::Vector3d(-d_rp3.x(), 0.0, -d_rp1.z());
  }
  t.end_link_tip = t.platform_centre + dp.end_link_m * state.rotation.col(2);

  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LimbFrame& f = state.limbs[ui];
    LimbFrameTangent& d = t.limbs[ui];
    d.s_joint_centre = t.platform_centre + state.rotation * d_local[ui];
    d.link_length_m = link_length_m(dp, c, i);
    const Eigen::Vector3d& s1 = f.actuator_axis;
    const double along = s1.dot(f.s_joint_centre);
    const double d_along = s1.dot(d.s_joint_centre);
    const Eigen::Vector3d normal = f.s_joint_centre - along * s1;
    const Eigen::Vector3d d_normal = d.s_joint_centre - d_along * s1;
    // sqrt(l^2 - |n|^2) is the component of S_i - B_i along s1 (the '+' branch), = l k.s1.
    const double root = f.slider_position_m - along;
    d.slider_position_m = d_along + (f.link_length_m * d.link_length_m - normal.dot(d_normal)) / root;
    d.stroke_m = d.slider_position_m - zero_stroke_position_m(dp, i);
    d.r_joint_centre = d.slider_position_m * s1;
    d.link_axis = (d.s_joint_centre - d.r_joint_centre - f.link_axis * d.link_length_m) / f.link_length_m;
  }
  return t;
}

}  // namespace pkm::geometry
