#include "sensitivity/fe_beam_derivatives.hpp"

#include <fmt/format.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "fem/beam3d.hpp"
#include "fem/section.hpp"
#include "fem/spring6.hpp"
#include "sensitivity/detail/element_rows.hpp"

namespace pkm::sensitivity {

namespace {

using Gradient = std::array<double, kInputCount>;

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// d ln k / dp of a spring of the part `name`: the drive 1/C, Ksp or Krp. With the joints as
// the joint solids' matrices (bonded_solids, contact_tangent_solids), a joint's spring depends on no input: the solids'
// dimensions and materials are the [joints] section's, and Ksp and Krp do not enter.
Gradient spring_log_gradient(const std::string& name, const analytic::PhysicalParameters& p,
                             mesh::JointRepresentation joints) {
  Gradient g{};
  const bool joint = ends_with(name, "_s_joint") || ends_with(name, "_r_joint");
  if (joint && mesh::uses_joint_matrices(joints)) return g;
  if (ends_with(name, "_drive")) {  // k = 2 Ksm / (mu_c ds p)
    g[slot(Input::screw_friction_coefficient)] = -1.0 / p.screw_friction_coefficient;
    g[slot(Input::screw_pitch_diameter)] = -1.0 / p.screw_pitch_diameter_m;
    g[slot(Input::screw_lead)] = -1.0 / p.screw_lead_m;
    g[slot(Input::servo_torsional_stiffness)] = 1.0 / p.servo_torsional_stiffness_n_m_per_rad;
  } else if (ends_with(name, "_s_joint")) {
    g[slot(Input::s_joint_stiffness)] = 1.0 / p.s_joint_stiffness_n_per_m;
  } else if (ends_with(name, "_r_joint")) {
    g[slot(Input::r_joint_stiffness)] = 1.0 / p.r_joint_stiffness_n_per_m;
  } else {
    throw core::Error(
        core::ErrorKind::internal,
        fmt::format("FE sensitivity: a spring of part \"{}\" has no known dependence on the inputs", name));
  }
  return g;
}

using detail::element_rows;

}  // namespace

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
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    const fem::SpringElement& sp = m.springs()[s];
    const Gradient gl =
        spring_log_gradient(leg.part_names.at(static_cast<std::size_t>(leg.spring_part.at(s))), ph, leg.joints);
    core::Matrix6 q;  // U_e^T K_e U_e
    if (sp.b == fem::SpringElement::kGround) {
      std::array<std::int64_t, 6> d{};
      for (int c = 0; c < 6; ++c) d[static_cast<std::size_t>(c)] = dofs.dof(sp.a, c);
      const auto ue = element_rows(u, d);
      q = ue.transpose() * fem::spring_ground_stiffness(sp.local_stiffness, sp.frame) * ue;
    } else {
      std::array<std::int64_t, 12> d{};
      for (int c = 0; c < 6; ++c) {
        d[static_cast<std::size_t>(c)] = dofs.dof(sp.a, c);
        d[static_cast<std::size_t>(6 + c)] = dofs.dof(sp.b, c);
      }
      const auto ue = element_rows(u, d);
      q = ue.transpose() * fem::spring_pair_stiffness(sp.local_stiffness, sp.frame) * ue;
    }
    for (std::size_t k = 0; k < gl.size(); ++k) {
      if (gl[k] != 0.0) g[k] += gl[k] * q;
    }
  }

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
