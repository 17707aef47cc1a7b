#include "fem/element_results.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "fem/beam3d.hpp"
#include "fem/element_loop.hpp"
#include "fem/error.hpp"

namespace pkm::fem {

Eigen::Matrix<double, 12, 1> beam_end_forces(const Model& m, const DofMap& d, std::int32_t beam,
                                             const Eigen::VectorXd& u) {
  if (beam < 0 || static_cast<std::size_t>(beam) >= m.beams().size()) {
    throw InputError(fmt::format("beam_end_forces: beam {} does not exist", beam));
  }
  const BeamElement& b = m.beams()[static_cast<std::size_t>(beam)];
  const Vec3 pa = m.node(b.a).position;
  const Vec3 pb = m.node(b.b).position;
  const Mat3 r = beam_rotation(pa, pb, b.orientation);
  Eigen::Matrix<double, 12, 1> ul;
  for (int c = 0; c < 2; ++c) {
    ul.segment<3>(3 * c) = r * u.segment<3>(d.dof(b.a, 3 * c));
    ul.segment<3>(6 + 3 * c) = r * u.segment<3>(d.dof(b.b, 3 * c));
  }
  return beam_local_stiffness((pb - pa).norm(), b.material, b.section, b.theory) * ul;
}

Vector6 spring_force(const Model& m, const DofMap& d, std::int32_t spring, const Eigen::VectorXd& u) {
  if (spring < 0 || static_cast<std::size_t>(spring) >= m.springs().size()) {
    throw InputError(fmt::format("spring_force: spring {} does not exist", spring));
  }
  const SpringElement& s = m.springs()[static_cast<std::size_t>(spring)];
  Vector6 rel = -u.segment<6>(d.dof(s.a, 0));
  if (s.b != SpringElement::kGround)
    rel += u.segment<6>(d.dof(s.b, 0));
  else
    rel = -rel;
  Vector6 local;
  local.head<3>() = s.frame.transpose() * rel.head<3>();
  local.tail<3>() = s.frame.transpose() * rel.tail<3>();
  return s.local_stiffness * local;
}

namespace {
template <class E>
Eigen::Matrix<double, 6, Eigen::Dynamic> strain_at_nodes(const Model& m, const DofMap& d, const SolidElement& e,
                                                         const Eigen::VectorXd& u) {
  constexpr int n = E::num_nodes;
  const SolidCoords<n> x = solid_coordinates<E>(m, e);
  Eigen::Matrix<double, 3, n> ue;
  for (int a = 0; a < n; ++a) ue.col(a) = u.segment<3>(d.dof(e.nodes[a], 0));
  const auto xi = E::node_coordinates();
  Eigen::Matrix<double, 6, Eigen::Dynamic> out(6, n);
  for (int a = 0; a < n; ++a) out.col(a) = solid_strain<E>(x, ue, xi[static_cast<std::size_t>(a)]);
  return out;
}
}  // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> solid_nodal_strain(const Model& m, const DofMap& d, std::int32_t element,
                                                            const Eigen::VectorXd& u) {
  if (element < 0 || static_cast<std::size_t>(element) >= m.solids().size()) {
    throw InputError(fmt::format("solid_nodal_strain: element {} does not exist", element));
  }
  const SolidElement& e = m.solids()[static_cast<std::size_t>(element)];
  switch (e.type) {
    case SolidType::Tet4:
      return strain_at_nodes<Tet4>(m, d, e, u);
    case SolidType::Tet10:
      return strain_at_nodes<Tet10>(m, d, e, u);
    case SolidType::Hex8:
      return strain_at_nodes<Hex8>(m, d, e, u);
    case SolidType::Hex20:
      return strain_at_nodes<Hex20>(m, d, e, u);
  }
  return {};
}

Eigen::Matrix<double, 6, Eigen::Dynamic> solid_nodal_stress(const Model& m, const DofMap& d, std::int32_t element,
                                                            const Eigen::VectorXd& u) {
  const auto strain = solid_nodal_strain(m, d, element, u);
  const SolidElement& e = m.solids()[static_cast<std::size_t>(element)];
  return m.solid_materials()[static_cast<std::size_t>(e.material)].elasticity_matrix() * strain;
}

Eigen::MatrixXd averaged_nodal_stress(const Model& model, const DofMap& dofs, const Eigen::VectorXd& u,
                                      Eigen::Index num_nodes) {
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(6, num_nodes);
  std::vector<int> count(static_cast<std::size_t>(num_nodes), 0);
  for (std::size_t e = 0; e < model.solids().size(); ++e) {
    const auto st = solid_nodal_stress(model, dofs, static_cast<std::int32_t>(e), u);
    const auto& el = model.solids()[e];
    for (Eigen::Index a = 0; a < st.cols(); ++a) {
      const auto node = el.nodes[static_cast<std::size_t>(a)];
      if (node >= num_nodes) continue;
      sum.col(node) += st.col(a);
      ++count[static_cast<std::size_t>(node)];
    }
  }
  for (Eigen::Index i = 0; i < num_nodes; ++i) {
    const int n = count[static_cast<std::size_t>(i)];
    if (n > 0) sum.col(i) /= n;
  }
  return sum;
}

double von_mises(const Vector6& s) {
  return std::sqrt(0.5 *
                       ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) + (s[2] - s[0]) * (s[2] - s[0])) +
                   3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

Eigen::VectorXd nodal_von_mises(const Model& model, const DofMap& dofs, const Eigen::VectorXd& u,
                                Eigen::Index num_nodes) {
  const Eigen::MatrixXd s = averaged_nodal_stress(model, dofs, u, num_nodes);
  Eigen::VectorXd vm(num_nodes);
  for (Eigen::Index i = 0; i < num_nodes; ++i) vm(i) = von_mises(s.col(i));
  return vm;
}

}  // namespace pkm::fem
