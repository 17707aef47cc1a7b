#pragma once
// Fixed-size screw algebra: unit wrenches, skew matrices, 6-vectors ordered (x, y, z, u, v, w)
// = forces then moments for wrenches, translations then rotations for twists.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include "core/matrix6.hpp"

namespace pkm::analytic {

using core::Matrix6;
using core::Vector6;

/// [v]x, the matrix with skew(v) u = v x u.
[[nodiscard]] inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// The unit wrench of a force of direction n (unit) acting on a line through the point at
/// r from the reference point: w = [n; r x n]. It is also the row that maps a twist
/// t = [dp; dtheta] about the reference point to the displacement n . (dp + dtheta x r)
/// of that point along n: w^T t.
[[nodiscard]] inline Vector6 unit_wrench(const Eigen::Vector3d& n, const Eigen::Vector3d& r) noexcept {
  Vector6 w;
  w.head<3>() = n;
  w.tail<3>() = r.cross(n);
  return w;
}

}  // namespace pkm::analytic
