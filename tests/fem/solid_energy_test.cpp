// fem::solid_material_derivatives and fem::solid_shape_derivative against central differences
// of the solids' energy product U^T K_s U assembled from the element stiffnesses
// (fem::for_each_element, the solid kernel), for random fields on the distorted patch meshes
// of the four solid families: E, nu, and the nodes moved along a random velocity field; and
// fem::solid_nodal_forces against the assembled K_s U.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <span>

#include "fem/solid_energy.hpp"
#include "solid_patch.hpp"

namespace pkm::fem {
namespace {

// U^T K_s U over the solids of `solids` (nodes and elements), all of `material`, node n moved
// by s * velocity[n] when a velocity is given.
Eigen::MatrixXd energy_product(const Model& solids, const IsotropicMaterial& material, const Eigen::MatrixXd& u,
                               std::span<const Vec3> velocity = {}, double s = 0.0) {
  Model m;
  for (std::size_t k = 0; k < solids.nodes().size(); ++k) {
    const Node& n = solids.nodes()[k];
    (void)m.add_node(velocity.empty() ? n.position : Vec3(n.position + s * velocity[k]), n.num_dofs);
  }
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

// Four random displacement fields (1 mm scale) on the DOFs of `dofs`.
Eigen::MatrixXd random_fields(const DofMap& dofs, std::mt19937& gen) {
  std::normal_distribution<double> n01;
  Eigen::MatrixXd u(dofs.size(), 4);
  for (Eigen::Index i = 0; i < u.rows(); ++i)
    for (Eigen::Index j = 0; j < u.cols(); ++j) u(i, j) = 1e-3 * n01(gen);
  return u;
}

TEST(SolidEnergy, MaterialDerivativesEqualCentralDifferencesOfTheAssembledEnergy) {
  // E enters K linearly: the central difference is exact but for rounding (bar 1e-10 of the
  // largest entry). nu enters through lambda ~ 1/(1 - 2 nu): truncation (h/nu)^2 / 6 ~ 2e-8 of
  // the derivative at h = 1e-4 nu (bar 1e-7).
  for (SolidType type : {SolidType::Tet4, SolidType::Tet10, SolidType::Hex8, SolidType::Hex20}) {
    const test::PatchMesh pm = test::patch_mesh(type);
    const DofMap dofs(pm.model);
    std::mt19937 gen(7);
    const Eigen::MatrixXd u = random_fields(dofs, gen);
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

// A material mask selects the elements of those materials: with the patch's elements split
// between two materials of the same constants, the derivative over material 0 is the energy of
// its elements alone over E (assembled independently), and the two masks sum to the whole.
TEST(SolidEnergy, AMaterialMaskTakesTheElementsOfThoseMaterialsOnly) {
  const test::PatchMesh pm = test::patch_mesh(SolidType::Tet10);
  const IsotropicMaterial base = pm.model.solid_materials().at(0);
  Model split, first;
  for (const Node& n : pm.model.nodes()) {
    (void)split.add_node(n.position, n.num_dofs);
    (void)first.add_node(n.position, n.num_dofs);
  }
  const int m0 = split.add_solid_material(base), m1 = split.add_solid_material(base);
  (void)first.add_solid_material(base);
  int k = 0;
  for (const SolidElement& e : pm.model.solids()) {
    const std::span<const NodeId> nodes(e.nodes.data(), static_cast<std::size_t>(num_nodes(e.type)));
    (void)split.add_solid(e.type, k % 2 == 0 ? m0 : m1, nodes);
    if (k % 2 == 0) (void)first.add_solid(e.type, 0, nodes);
    ++k;
  }
  ASSERT_GE(k, 2);
  const DofMap dofs(split);
  std::mt19937 gen(11);
  const Eigen::MatrixXd u = random_fields(dofs, gen);
  const auto all = solid_material_derivatives(split, dofs, u);
  const auto d0 = solid_material_derivatives(split, dofs, u, 1U);
  const auto d1 = solid_material_derivatives(split, dofs, u, 2U);
  const Eigen::MatrixXd energy0 = energy_product(first, base, u);
  EXPECT_LE((d0.youngs * base.youngs_modulus_pa - energy0).cwiseAbs().maxCoeff(),
            1e-12 * energy0.cwiseAbs().maxCoeff());
  EXPECT_LE((d0.youngs + d1.youngs - all.youngs).cwiseAbs().maxCoeff(), 1e-12 * all.youngs.cwiseAbs().maxCoeff());
  EXPECT_LE((d0.poisson + d1.poisson - all.poisson).cwiseAbs().maxCoeff(), 1e-12 * all.poisson.cwiseAbs().maxCoeff());
  EXPECT_GT((d0.youngs - d1.youngs).cwiseAbs().maxCoeff(), 1e-3 * all.youngs.cwiseAbs().maxCoeff());
  EXPECT_TRUE(solid_material_derivatives(split, dofs, u, 4U).youngs.isZero());
}

TEST(SolidEnergy, ShapeDerivativeEqualsCentralDifferencesOfTheEnergyOnMovedNodes) {
  // A random velocity (every node its own direction, 5 % of the patch's size): the energy is a
  // rational function of the node positions, so the central difference at step h = 1e-4 has a
  // truncation of order h^2 (the bar, 1e-6 of the largest entry, leaves room for a hundredfold
  // larger constant; a missing term of the derivative is of the order of the derivative).
  for (SolidType type : {SolidType::Tet4, SolidType::Tet10, SolidType::Hex8, SolidType::Hex20}) {
    const test::PatchMesh pm = test::patch_mesh(type);
    const DofMap dofs(pm.model);
    std::mt19937 gen(11);
    const Eigen::MatrixXd u = random_fields(dofs, gen);
    std::normal_distribution<double> n01;
    double size = 0.0;
    for (const Node& n : pm.model.nodes()) size = std::max(size, n.position.norm());
    std::vector<Vec3> v(pm.model.nodes().size());
    for (Vec3& x : v) x = 0.05 * size * Vec3(n01(gen), n01(gen), n01(gen));
    const IsotropicMaterial mat = pm.model.solid_materials().at(0);
    const Eigen::MatrixXd exact = solid_shape_derivative(pm.model, dofs, u, v);
    const double h = 1e-4;
    const Eigen::MatrixXd fd =
        (energy_product(pm.model, mat, u, v, h) - energy_product(pm.model, mat, u, v, -h)) / (2.0 * h);
    EXPECT_GT(fd.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LE((exact - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff()) << num_nodes(type);
    // A rigid translation of every node changes nothing; a uniform dilation x -> (1 + s) x
    // scales a 3D energy product by (1 + s) (gradients by 1/(1 + s), volume by (1 + s)^3).
    std::vector<Vec3> t(v.size(), Vec3(0.3, -0.2, 0.1));
    EXPECT_LE(solid_shape_derivative(pm.model, dofs, u, t).cwiseAbs().maxCoeff(), 1e-12 * exact.cwiseAbs().maxCoeff());
    std::vector<Vec3> dilation;
    for (const Node& n : pm.model.nodes()) dilation.push_back(n.position);
    const Eigen::MatrixXd energy = energy_product(pm.model, mat, u);
    EXPECT_LE((solid_shape_derivative(pm.model, dofs, u, dilation) - energy).cwiseAbs().maxCoeff(),
              1e-12 * energy.cwiseAbs().maxCoeff());
    // The nodal forces: K_s U, whose product with U is the energy product.
    const Eigen::MatrixXd f = solid_nodal_forces(pm.model, dofs, u);
    EXPECT_LE((u.transpose() * f - energy).cwiseAbs().maxCoeff(), 1e-12 * energy.cwiseAbs().maxCoeff());
  }
}

}  // namespace
}  // namespace pkm::fem
