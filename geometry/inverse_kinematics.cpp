#include "geometry/inverse_kinematics.hpp"

#include <fmt/format.h>
#include <cmath>

#include "geometry/errors.hpp"
#include "geometry/rotation.hpp"

namespace pkm::geometry {

std::array<const char*, 3> coordinate_names(Configuration c) noexcept {
  if (c == Configuration::I) return {"alpha_rad", "beta_rad", "zc_m"};
  return {"alpha_prime_rad", "gamma_rad", "yc_m"};
}

std::array<double, 2> LegState::parasitic_m() const noexcept {
  if (coordinates.configuration == Configuration::I) return {platform_centre.x(), platform_centre.y()};
  return {platform_centre.x(), platform_centre.z()};
}

Eigen::Matrix3d platform_rotation(Configuration c, double angle1_rad, double angle2_rad) noexcept {
  if (c == Configuration::I) return rot_y(angle2_rad) * rot_x(angle1_rad);  // Eq. 7
  return rot_z(angle2_rad) * rot_x(angle1_rad);
}

std::optional<LegState> try_inverse_kinematics(const LegParameters& p, const PoseCoordinates& pose,
                                               IkFailure* failure) noexcept {
  const Configuration c = pose.configuration;
  LegState st;
  st.coordinates = pose;
  st.rotation = platform_rotation(c, pose.q[0], pose.q[1]);
  const auto local = platform_joint_layout(p.platform_side_m);
  const Eigen::Vector3d rp1 = st.rotation * local[0];
  const Eigen::Vector3d rp3 = st.rotation * local[2];

  // Parasitic coordinates from the constraints of limbs 1 and 3 (limb 2's holds by the
  // structure of R: its first column has no component along the limb-1/2 R axis).
  if (c == Configuration::I) {
    st.platform_centre = Eigen::Vector3d(-rp3.x(), -rp1.y(), pose.q[2]);
  } else {
    st.platform_centre = Eigen::Vector3d(-rp3.x(), pose.q[2], -rp1.z());
  }
  st.end_link_tip = st.platform_centre + p.end_link_m * st.rotation.col(2);

  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();
  const std::array<Eigen::Vector3d, 3> actuator{ex, -ex, ey};
  const Eigen::Vector3d prrs_r_axis = (c == Configuration::I) ? ey : ez;
  const std::array<Eigen::Vector3d, 3> r_axis{prrs_r_axis, prrs_r_axis, ex};

  for (int i = 0; i < 3; ++i) {
    LimbFrame& f = st.limbs[static_cast<std::size_t>(i)];
    const auto ui = static_cast<std::size_t>(i);
    f.s_joint_centre = st.platform_centre + st.rotation * local[ui];
    f.actuator_axis = actuator[ui];
    f.r_joint_axis = r_axis[ui];
    f.link_length_m = link_length_m(p, c, i);
    const double along = f.actuator_axis.dot(f.s_joint_centre);
    const double perp2 = (f.s_joint_centre - along * f.actuator_axis).squaredNorm();
    const double l2 = f.link_length_m * f.link_length_m;
    if (!(perp2 <= l2)) {
      if (failure != nullptr) {
        failure->limb = i;
        failure->reach_deficit_m = std::sqrt(perp2) - f.link_length_m;
      }
      return std::nullopt;
    }
    f.slider_position_m = along + std::sqrt(l2 - perp2);
    f.stroke_m = f.slider_position_m - zero_stroke_position_m(p, i);
    f.r_joint_centre = f.slider_position_m * f.actuator_axis;
    f.link_axis = (f.s_joint_centre - f.r_joint_centre) / f.link_length_m;
  }
  return st;
}

LegState inverse_kinematics(const LegParameters& p, const PoseCoordinates& pose) {
  IkFailure failure;
  auto st = try_inverse_kinematics(p, pose, &failure);
  if (!st) {
    const auto names = coordinate_names(pose.configuration);
    throw PoseError(fmt::format("pose unreachable in configuration {}: limb {} cannot reach its actuator axis "
                                "(the S-joint centre is {:.6g} mm farther from the axis than the link length) "
                                "at {}={:.6g}, {}={:.6g}, {}={:.6g}",
                                to_string(pose.configuration), failure.limb + 1, failure.reach_deficit_m * 1e3,
                                names[0], pose.q[0], names[1], pose.q[1], names[2], pose.q[2]),
                    failure.limb + 1);
  }
  return *st;
}

}  // namespace pkm::geometry
