#include "fem/solid_energy.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>

#include "fem/element_loop.hpp"
#include "fem/solid_kernel.hpp"

namespace pkm::fem {

namespace {

// One element's contribution: at each quadrature point the displacement gradients of the n
// fields, their divergences and symmetric parts, weighted by w det J and the material's
// (d lambda, d mu) for E and for nu.
template <class E>
void add_element(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u, const SolidElement& e,
                 SolidMaterialDerivatives& out) {
  constexpr int n = E::num_nodes;
  const IsotropicMaterial& mat = m.solid_materials()[static_cast<std::size_t>(e.material)];
  const double young = mat.youngs_modulus_pa, nu = mat.poisson_ratio;
  const double lambda = mat.lame_lambda_pa();
  const double mu = mat.shear_modulus_pa();
  const double dlambda_dnu =
      young * (1.0 + 2.0 * nu * nu) / ((1.0 + nu) * (1.0 + nu) * (1.0 - 2.0 * nu) * (1.0 - 2.0 * nu));
  const double dmu_dnu = -young / (2.0 * (1.0 + nu) * (1.0 + nu));
  SolidCoords<n> x;
  for (int a = 0; a < n; ++a) x.col(a) = m.nodes()[static_cast<std::size_t>(e.nodes[a])].position;
  const Eigen::Index cases = u.cols();
  Eigen::MatrixXd ue(3 * n, cases);  // the element's nodal displacements per field
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < 3; ++c) ue.row(3 * a + c) = u.row(dofs.dof(e.nodes[a], c));
  ShapeGradients<n> g;
  Eigen::VectorXd div(cases);
  std::vector<Eigen::Matrix3d> strain(static_cast<std::size_t>(cases));
  for (const QuadraturePoint& q : E::quadrature) {
    const double w = q.weight * cartesian_gradients<E>(x, Eigen::Vector3d(q.xi, q.eta, q.zeta), g);
    for (Eigen::Index i = 0; i < cases; ++i) {
      Eigen::Matrix3d grad = Eigen::Matrix3d::Zero();  // grad(r, s) = d u_r / d x_s
      for (int a = 0; a < n; ++a) grad += ue.col(i).segment<3>(3 * a) * g.row(a);
      div(i) = grad.trace();
      strain[static_cast<std::size_t>(i)] = 0.5 * (grad + grad.transpose());
    }
    for (Eigen::Index i = 0; i < cases; ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) {
        const double volumetric = w * div(i) * div(j);
        const double deviatoric =
            2.0 * w * strain[static_cast<std::size_t>(i)].cwiseProduct(strain[static_cast<std::size_t>(j)]).sum();
        const double dyoung = (lambda * volumetric + mu * deviatoric) / young;
        const double dnu = dlambda_dnu * volumetric + dmu_dnu * deviatoric;
        out.youngs(i, j) += dyoung;
        out.poisson(i, j) += dnu;
        if (j != i) out.youngs(j, i) += dyoung, out.poisson(j, i) += dnu;
      }
    }
  }
}

// Calls f.template operator()<E>(e) for every solid element e of family E.
template <class F>
void for_each_solid(const Model& m, F&& f) {
  for (const SolidElement& e : m.solids()) {
    switch (e.type) {
      case SolidType::Tet4:
        f.template operator()<Tet4>(e);
        break;
      case SolidType::Tet10:
        f.template operator()<Tet10>(e);
        break;
      case SolidType::Hex8:
        f.template operator()<Hex8>(e);
        break;
      case SolidType::Hex20:
        f.template operator()<Hex20>(e);
        break;
    }
  }
}

// One element's shape derivative (solid_energy.hpp): at each quadrature point the fields'
// gradients H_i, the velocity's gradient G, dH_i = -H_i G, and the integrand's derivative.
template <class E>
void add_shape_element(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u, std::span<const Vec3> velocity,
                       const SolidElement& e, Eigen::MatrixXd& out) {
  constexpr int n = E::num_nodes;
  const IsotropicMaterial& mat = m.solid_materials()[static_cast<std::size_t>(e.material)];
  const double lambda = mat.lame_lambda_pa();
  const double mu = mat.shear_modulus_pa();
  SolidCoords<n> x, v;
  for (int a = 0; a < n; ++a) {
    const auto node = static_cast<std::size_t>(e.nodes[a]);
    x.col(a) = m.nodes()[node].position;
    v.col(a) = velocity[node];
  }
  const Eigen::Index cases = u.cols();
  Eigen::MatrixXd ue(3 * n, cases);
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < 3; ++c) ue.row(3 * a + c) = u.row(dofs.dof(e.nodes[a], c));
  ShapeGradients<n> g;
  std::vector<Eigen::Matrix3d> h(static_cast<std::size_t>(cases)), dh(static_cast<std::size_t>(cases));
  for (const QuadraturePoint& q : E::quadrature) {
    const double w = q.weight * cartesian_gradients<E>(x, Eigen::Vector3d(q.xi, q.eta, q.zeta), g);
    const Eigen::Matrix3d vg = v * g;  // G(r, s) = d V_r / d x_s
    const double trg = vg.trace();
    for (Eigen::Index i = 0; i < cases; ++i) {
      Eigen::Matrix3d grad = Eigen::Matrix3d::Zero();
      for (int a = 0; a < n; ++a) grad += ue.col(i).segment<3>(3 * a) * g.row(a);
      h[static_cast<std::size_t>(i)] = grad;
      dh[static_cast<std::size_t>(i)] = -grad * vg;
    }
    for (Eigen::Index i = 0; i < cases; ++i) {
      const Eigen::Matrix3d& hi = h[static_cast<std::size_t>(i)];
      const Eigen::Matrix3d& dhi = dh[static_cast<std::size_t>(i)];
      const Eigen::Matrix3d ei = 0.5 * (hi + hi.transpose());
      for (Eigen::Index j = 0; j <= i; ++j) {
        const Eigen::Matrix3d& hj = h[static_cast<std::size_t>(j)];
        const Eigen::Matrix3d& dhj = dh[static_cast<std::size_t>(j)];
        const Eigen::Matrix3d ej = 0.5 * (hj + hj.transpose());
        const double f = lambda * hi.trace() * hj.trace() + 2.0 * mu * ei.cwiseProduct(ej).sum();
        // eps_j is symmetric, so d eps_i : eps_j = dH_i : eps_j.
        const double df = lambda * (dhi.trace() * hj.trace() + hi.trace() * dhj.trace()) +
                          2.0 * mu * (dhi.cwiseProduct(ej).sum() + ei.cwiseProduct(dhj).sum());
        const double d = w * (trg * f + df);
        out(i, j) += d;
        if (j != i) out(j, i) += d;
      }
    }
  }
}

}  // namespace

SolidMaterialDerivatives solid_material_derivatives(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u,
                                                    std::uint32_t materials) {
  SolidMaterialDerivatives out{Eigen::MatrixXd::Zero(u.cols(), u.cols()), Eigen::MatrixXd::Zero(u.cols(), u.cols())};
  const auto selected = [&](int material) {
    return materials == kEverySolidMaterial || (material >= 0 && material < 32 && ((materials >> material) & 1U) != 0U);
  };
  for_each_solid(m, [&]<class E>(const SolidElement& e) {
    if (selected(e.material)) add_element<E>(m, dofs, u, e, out);
  });
  return out;
}

Eigen::MatrixXd solid_shape_derivative(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u,
                                       std::span<const Vec3> velocity) {
  if (velocity.size() != m.nodes().size()) {
    throw InputError(fmt::format("solid_shape_derivative: {} velocities for a model of {} nodes", velocity.size(),
                                 m.nodes().size()));
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(u.cols(), u.cols());
  for_each_solid(m, [&]<class E>(const SolidElement& e) { add_shape_element<E>(m, dofs, u, velocity, e, out); });
  return out;
}

Eigen::MatrixXd solid_nodal_forces(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(u.rows(), u.cols());
  for_each_solid(m, [&]<class E>(const SolidElement& e) {
    constexpr int n = E::num_nodes;
    const IsotropicMaterial& mat = m.solid_materials()[static_cast<std::size_t>(e.material)];
    SolidMatrix<n> k;
    solid_stiffness<E>(solid_coordinates<E>(m, e), mat.lame_lambda_pa(), mat.shear_modulus_pa(), k);
    std::array<std::int64_t, 3 * n> d{};
    for (int a = 0; a < n; ++a)
      for (int c = 0; c < 3; ++c) d[static_cast<std::size_t>(3 * a + c)] = dofs.dof(e.nodes[a], c);
    Eigen::MatrixXd ue(3 * n, u.cols());
    for (int i = 0; i < 3 * n; ++i) ue.row(i) = u.row(d[static_cast<std::size_t>(i)]);
    const Eigen::MatrixXd fe = k * ue;
    for (int i = 0; i < 3 * n; ++i) out.row(d[static_cast<std::size_t>(i)]) += fe.row(i);
  });
  return out;
}

}  // namespace pkm::fem
