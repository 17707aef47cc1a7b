#include "sensitivity/analytic_derivatives.hpp"

#include "core/assert.hpp"

#include <cmath>

#include "core/units.hpp"
#include "sensitivity/analytic_geometric_derivative.hpp"

namespace pkm::sensitivity {

namespace {

using Gradient = std::array<double, kInputCount>;

// dA/dp and dIz/dp of the section the model uses.
void section_gradients(const analytic::ModelConstants& c, const analytic::PhysicalParameters& p, Gradient& da,
                       Gradient& di) {
  da.fill(0.0);
  di.fill(0.0);
  if (c.options.section == analytic::LinkSection::exact_tube) {
    const double od = p.link_outer_diameter_m, id = p.link_inner_diameter_m;
    da[slot(Input::link_outer_diameter)] = core::kPi * od / 2.0;
    da[slot(Input::link_inner_diameter)] = -core::kPi * id / 2.0;
    di[slot(Input::link_outer_diameter)] = core::kPi * od * od * od / 16.0;
    di[slot(Input::link_inner_diameter)] = -core::kPi * id * id * id / 16.0;
  } else {
    da[slot(Input::link_area)] = 1.0;
    di[slot(Input::link_bending_inertia)] = 1.0;
  }
}

}  // namespace

StiffnessDerivatives analytic_stiffness_derivatives(const analytic::ModelConstants& c,
                                                    const analytic::PhysicalParameters& p, const geometry::LegState& s,
                                                    PoseHold hold) {
  PKM_ASSERT(!c.constraint_joints.any(), "the closed forms take Kc = 3 E Iz / l^3 (rigid joints across the limb)");
  StiffnessDerivatives out;
  out.result = analytic::evaluate_stiffness(c, s);
  for (auto& m : out.dk) m.setZero();

  // Gradients of the limb-independent constants.
  const double drive = c.drive_compliance_m_per_n;  // C = mu_c ds p / (2 Ksm)
  Gradient d_drive{};
  d_drive[slot(Input::screw_friction_coefficient)] = drive / p.screw_friction_coefficient;
  d_drive[slot(Input::screw_pitch_diameter)] = drive / p.screw_pitch_diameter_m;
  d_drive[slot(Input::screw_lead)] = drive / p.screw_lead_m;
  d_drive[slot(Input::servo_torsional_stiffness)] = -drive / p.servo_torsional_stiffness_n_m_per_rad;
  Gradient d_joint{};  // d(1/Ksp + 1/Krp)/dp
  d_joint[slot(Input::s_joint_stiffness)] = -1.0 / (p.s_joint_stiffness_n_per_m * p.s_joint_stiffness_n_per_m);
  d_joint[slot(Input::r_joint_stiffness)] = -1.0 / (p.r_joint_stiffness_n_per_m * p.r_joint_stiffness_n_per_m);
  Gradient d_area{}, d_inertia{};
  section_gradients(c, p, d_area, d_inertia);
  Gradient d_ln_e{};
  d_ln_e[slot(Input::youngs_modulus)] = 1.0 / c.youngs_modulus_pa;

  const bool paper = c.options.model == analytic::ModelKind::paper;
  const bool parallel = paper && c.options.actuation_combination == analytic::ActuationCombination::parallel;
  for (const auto& limb : out.result.limbs) {
    // s C is the drive term as the model uses it (LimbStiffness::drive_compliance_m_per_n).
    const double s_term = limb.drive_compliance_m_per_n / drive;
    const double cl = limb.link_axial_compliance_m_per_n;
    const double ka = limb.actuation_stiffness_n_per_m;
    for (int k = 0; k < index(kFirstGeometricInput); ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double d_ln_a = d_area[u] / c.link_area_m2;
      const double d_cl = -cl * (d_ln_a + d_ln_e[u]);
      double d_ln_ka = 0.0;
      if (parallel) {
        const double sc = limb.drive_compliance_m_per_n;
        double d_ka = sc == 0.0 ? 0.0 : -s_term * d_drive[u] / (sc * sc);
        d_ka += -d_cl / (cl * cl);
        if (k == index(Input::s_joint_stiffness) || k == index(Input::r_joint_stiffness)) d_ka += 1.0;
        d_ln_ka = d_ka / ka;
      } else {
        d_ln_ka = -ka * (s_term * d_drive[u] + d_cl + d_joint[u]);
      }
      const double d_ln_kc = d_ln_e[u] + d_inertia[u] / c.link_bending_inertia_m4;
      if (d_ln_ka != 0.0) out.dk[u] += d_ln_ka * limb.actuation_part;
      if (d_ln_kc != 0.0) out.dk[u] += d_ln_kc * limb.constraint_part;
    }
  }
  for (int k = index(kFirstGeometricInput); k < kInputCount; ++k) {
    const auto input = static_cast<Input>(k);
    out.dk[static_cast<std::size_t>(k)] =
        analytic_geometric_derivative(c, out.result, s, geometric_direction(input), hold);
  }
  return out;
}

}  // namespace pkm::sensitivity
