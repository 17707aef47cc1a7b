#include "fem/material.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fem/error.hpp"

namespace pkm::fem {

Eigen::Matrix<double, 6, 6> IsotropicMaterial::elasticity_matrix() const {
  const double lambda = lame_lambda_pa();
  const double mu = shear_modulus_pa();
  Eigen::Matrix<double, 6, 6> d = Eigen::Matrix<double, 6, 6>::Zero();
  d.topLeftCorner<3, 3>().setConstant(lambda);
  d.topLeftCorner<3, 3>().diagonal().array() += 2.0 * mu;
  d.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
  return d;
}

void validate(const IsotropicMaterial& material) {
  if (!(material.youngs_modulus_pa > 0.0) || !std::isfinite(material.youngs_modulus_pa)) {
    throw InputError(
        fmt::format("IsotropicMaterial: Young's modulus must be > 0, got {} Pa", material.youngs_modulus_pa));
  }
  if (!(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5)) {
    throw InputError(
        fmt::format("IsotropicMaterial: Poisson's ratio must be in (-1, 0.5), got {}", material.poisson_ratio));
  }
}

}  // namespace pkm::fem
