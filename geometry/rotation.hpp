#pragma once
// Elementary rotations, active (they rotate vectors), right-handed.
#include <Eigen/Core>
#include <cmath>

namespace pkm::geometry {

[[nodiscard]] inline Eigen::Matrix3d rot_x(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}
[[nodiscard]] inline Eigen::Matrix3d rot_y(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}
[[nodiscard]] inline Eigen::Matrix3d rot_z(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

}  // namespace pkm::geometry
