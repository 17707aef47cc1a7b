#pragma once
// The 6x6 matrix of a platform stiffness or compliance, and its 6-vectors. Order
// (x, y, z, u, v, w): forces then moments, translations then rotations. Which point it refers
// to and in which frame is stated by whoever holds one (analytic::ModelOptions, fem's
// condensation), never implied by the type.
#include <Eigen/Core>

namespace pkm::core {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

}  // namespace pkm::core
