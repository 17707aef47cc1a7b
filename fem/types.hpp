#pragma once
// Fixed-size Eigen aliases used across the fem library.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include "core/matrix6.hpp"

namespace pkm::fem {

using Vec3 = Eigen::Vector3d;
using core::Vector6;
using Mat3 = Eigen::Matrix3d;
using core::Matrix6;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Index of a node in a Model (dense, 0-based, in insertion order).
using NodeId = std::int32_t;

/// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

}  // namespace pkm::fem
