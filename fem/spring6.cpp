#include "fem/spring6.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include "fem/error.hpp"

namespace pkm::fem {

Matrix6 spring_ground_stiffness(const Matrix6& k, const Mat3& q) {
  Matrix6 p = Matrix6::Zero();
  p.topLeftCorner<3, 3>() = q;
  p.bottomRightCorner<3, 3>() = q;
  return p * k * p.transpose();
}

Mat12 spring_pair_stiffness(const Matrix6& k, const Mat3& q) {
  const Matrix6 g = spring_ground_stiffness(k, q);
  Mat12 out;
  out.topLeftCorner<6, 6>() = g;
  out.bottomRightCorner<6, 6>() = g;
  out.topRightCorner<6, 6>() = -g;
  out.bottomLeftCorner<6, 6>() = -g;
  return out;
}

void validate_spring(const Matrix6& k, const Mat3& q) {
  const double scale = k.cwiseAbs().maxCoeff();
  if (!std::isfinite(scale)) throw InputError("spring: stiffness has non-finite entries");
  if ((k - k.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw InputError("spring: 6x6 stiffness is not symmetric");
  }
  const double min_eig = Eigen::SelfAdjointEigenSolver<Matrix6>(k).eigenvalues().minCoeff();
  if (min_eig < -1e-12 * scale) {
    throw InputError(fmt::format("spring: stiffness is not positive semidefinite (eigenvalue {})", min_eig));
  }
  if ((q.transpose() * q - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-9) {
    throw InputError("spring: frame is not orthonormal");
  }
}

}  // namespace pkm::fem
