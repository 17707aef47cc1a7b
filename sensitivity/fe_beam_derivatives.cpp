#include "sensitivity/fe_beam_derivatives.hpp"

#include <fmt/format.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "fem/beam3d.hpp"
#include "fem/section.hpp"
#include "sensitivity/detail/element_rows.hpp"
#include "sensitivity/detail/spring_terms.hpp"

namespace pkm::sensitivity {

using detail::element_rows;

FeStiffnessDerivatives fe_beam_stiffness_derivatives(const mesh::LegFeModel& leg, const fem::StaticSolution& unit_loads,
                                                     const fem::Condensation& condensed, const InputValues& inputs) {
  const fem::Model& m = leg.model;
  if (!m.solids().empty() || !m.superelements().empty()) {
    throw core::Error(core::ErrorKind::internal,
                      "FE sensitivity: the adjoint is implemented for the beam leg only (the model has solids or "
                      "superelements)");
  }
  const fem::DofMap dofs(m);
  const Eigen::MatrixXd& u = unit_loads.displacements;
  std::array<core::Matrix6, kInputCount> g;  // U^T dK/dp U
  for (auto& x : g) x.setZero();

  // Beams: E, nu (through G and Cowper's factor), D and d (through the section).
  const auto& ph = inputs.physical;
  const double nu = inputs.poisson_ratio;
  struct BeamTangent {
    Input input;
    double d_youngs, d_shear;
    fem::BeamSection d_section;
  };
  const double e = ph.youngs_modulus_pa;
  const double od = ph.link_outer_diameter_m, id = ph.link_inner_diameter_m;
  const std::array<BeamTangent, 4> tangents{{
      {Input::youngs_modulus, 1.0, 1.0 / (2.0 * (1.0 + nu)), fem::BeamSection{}},
      {Input::poisson_ratio, 0.0, -e / (2.0 * (1.0 + nu) * (1.0 + nu)),
       fem::circular_tube_derivative(od, id, nu, 0.0, 0.0, 1.0)},
      {Input::link_outer_diameter, 0.0, 0.0, fem::circular_tube_derivative(od, id, nu, 1.0, 0.0, 0.0)},
      {Input::link_inner_diameter, 0.0, 0.0, fem::circular_tube_derivative(od, id, nu, 0.0, 1.0, 0.0)},
  }};
  for (const fem::BeamElement& b : m.beams()) {
    std::array<std::int64_t, 12> d{};
    for (int c = 0; c < 6; ++c) {
      d[static_cast<std::size_t>(c)] = dofs.dof(b.a, c);
      d[static_cast<std::size_t>(6 + c)] = dofs.dof(b.b, c);
    }
    const auto ue = element_rows(u, d);
    const fem::Vec3 pa = m.node(b.a).position, pb = m.node(b.b).position;
    const fem::Mat3 r = fem::beam_rotation(pa, pb, b.orientation);
    const double length = (pb - pa).norm();
    for (const auto& t : tangents) {
      const fem::Mat12 dkl = fem::beam_local_stiffness_derivative(length, b.material, b.section, b.theory, t.d_youngs,
                                                                  t.d_shear, t.d_section);
      g[slot(t.input)].noalias() += ue.transpose() * fem::beam_rotate_to_global(r, dkl) * ue;
    }
  }

  // Springs: K_e linear in the spring's stiffness, dK_e/dp = (d ln k/dp) K_e.
  detail::add_spring_terms(leg, dofs, u, ph, g);

  FeStiffnessDerivatives out;
  out.k = condensed.stiffness;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const core::Matrix6 gs = 0.5 * (g[k] + g[k].transpose());
    out.dk[k] = out.k * gs * out.k;
    if (is_geometric(static_cast<Input>(k))) out.dk[k].setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace pkm::sensitivity
