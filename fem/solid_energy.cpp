#include "fem/solid_energy.hpp"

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
  const double lambda = young * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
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

}  // namespace

SolidMaterialDerivatives solid_material_derivatives(const Model& m, const DofMap& dofs, const Eigen::MatrixXd& u) {
  SolidMaterialDerivatives out{Eigen::MatrixXd::Zero(u.cols(), u.cols()), Eigen::MatrixXd::Zero(u.cols(), u.cols())};
  for (const SolidElement& e : m.solids()) {
    switch (e.type) {
      case SolidType::Tet4:
        add_element<Tet4>(m, dofs, u, e, out);
        break;
      case SolidType::Tet10:
        add_element<Tet10>(m, dofs, u, e, out);
        break;
      case SolidType::Hex8:
        add_element<Hex8>(m, dofs, u, e, out);
        break;
      case SolidType::Hex20:
        add_element<Hex20>(m, dofs, u, e, out);
        break;
    }
  }
  return out;
}

}  // namespace pkm::fem
