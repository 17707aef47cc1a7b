#pragma once
// Isotropic linear-elastic material.
#include <Eigen/Core>

namespace pkm::fem {

/// Isotropic linear elasticity: Young's modulus E [Pa] and Poisson's ratio nu.
struct IsotropicMaterial {
  double youngs_modulus_pa = 0.0;
  double poisson_ratio = 0.0;

  /// G = E / (2 (1 + nu)).
  [[nodiscard]] double shear_modulus_pa() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }
  /// Lame's lambda = E nu / ((1 + nu) (1 - 2 nu)); mu is the shear modulus.
  [[nodiscard]] double lame_lambda_pa() const {
    const double nu = poisson_ratio;
    return youngs_modulus_pa * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  }
  /// 6x6 elasticity matrix D in Voigt order (xx, yy, zz, yz, xz, xy) with engineering
  /// shear strains (gamma = 2 eps): sigma = D eps.
  [[nodiscard]] Eigen::Matrix<double, 6, 6> elasticity_matrix() const;
};

/// Throws InputError unless E > 0 and -1 < nu < 0.5.
void validate(const IsotropicMaterial& material);

}  // namespace pkm::fem
