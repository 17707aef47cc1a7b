// fem::solid_material_derivatives against central differences of the solids' energy product
// U^T K_s U assembled from the element stiffnesses (fem::for_each_element, the solid kernel),
// for random fields on the distorted patch meshes of the four solid families: E and nu.
#include <gtest/gtest.h>

#include <random>
#include <span>

#include "fem/solid_energy.hpp"
#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

// U^T K_s U over the solids of `solids` (nodes and elements), all of `material`.
Eigen::MatrixXd energy_product(const Model& solids, const IsotropicMaterial& material, const Eigen::MatrixXd& u) {
  Model m;
  for (const Node& n : solids.nodes()) (void)m.add_node(n.position, n.num_dofs);
  const int mat = m.add_solid_material(material);
  for (const SolidElement& e : solids.solids())
    (void)m.add_solid(e.type, mat,
                      std::span<const NodeId>(e.nodes.data(), static_cast<std::size_t>(num_nodes(e.type))));
  const DofMap dofs(m);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(u.cols(), u.cols());
  for_each_element<true>(m, dofs, [&](const auto& d, const auto* k) {
    Eigen::MatrixXd ue(static_cast<Eigen::Index>(d.size()), u.cols());
    for (std::size_t i = 0; i < d.size(); ++i) ue.row(static_cast<Eigen::Index>(i)) = u.row(d[i]);
    out += ue.transpose() * (*k) * ue;
  });
  return out;
}

TEST(SolidEnergy, MaterialDerivativesEqualCentralDifferencesOfTheAssembledEnergy) {
  // E enters K linearly: the central difference is exact but for rounding (bar 1e-10 of the
  // largest entry). nu enters through lambda ~ 1/(1 - 2 nu): truncation (h/nu)^2 / 6 ~ 2e-8 of
  // the derivative at h = 1e-4 nu (bar 1e-7).
  for (SolidType type : {SolidType::Tet4, SolidType::Tet10, SolidType::Hex8, SolidType::Hex20}) {
    const test::PatchMesh pm = test::patch_mesh(type);
    const DofMap dofs(pm.model);
    std::mt19937 gen(7);
    std::normal_distribution<double> n01;
    Eigen::MatrixXd u(dofs.size(), 4);
    for (Eigen::Index i = 0; i < u.rows(); ++i)
      for (Eigen::Index j = 0; j < u.cols(); ++j) u(i, j) = 1e-3 * n01(gen);
    const IsotropicMaterial base = pm.model.solid_materials().at(0);
    const auto exact = solid_material_derivatives(pm.model, dofs, u);
    const auto central = [&](bool young, double relative) {
      IsotropicMaterial lo = base, hi = base;
      double& plo = young ? lo.youngs_modulus_pa : lo.poisson_ratio;
      double& phi = young ? hi.youngs_modulus_pa : hi.poisson_ratio;
      const double h = relative * (young ? base.youngs_modulus_pa : base.poisson_ratio);
      plo -= h, phi += h;
      return Eigen::MatrixXd((energy_product(pm.model, hi, u) - energy_product(pm.model, lo, u)) / (2.0 * h));
    };
    const Eigen::MatrixXd fd_e = central(true, 1e-3), fd_nu = central(false, 1e-4);
    EXPECT_LE((exact.youngs - fd_e).cwiseAbs().maxCoeff(), 1e-10 * fd_e.cwiseAbs().maxCoeff()) << num_nodes(type);
    EXPECT_LE((exact.poisson - fd_nu).cwiseAbs().maxCoeff(), 1e-7 * fd_nu.cwiseAbs().maxCoeff()) << num_nodes(type);
    // And dE is the energy over E: U^T K U / E (K linear in E).
    const Eigen::MatrixXd energy = energy_product(pm.model, base, u);
    EXPECT_LE((exact.youngs * base.youngs_modulus_pa - energy).cwiseAbs().maxCoeff(),
              1e-12 * energy.cwiseAbs().maxCoeff());
  }
}

}  // namespace
}  // namespace pkm::fem
