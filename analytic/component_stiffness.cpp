#include "analytic/component_stiffness.hpp"

#include <fmt/format.h>
#include <cmath>

#include "analytic/errors.hpp"

namespace pkm::analytic {

ModelConstants resolve_constants(const PhysicalParameters& physical, const ModelOptions& options,
                                 double platform_side_m) {
  validate(physical);
  validate(options);
  if (!(std::isfinite(platform_side_m) && platform_side_m > 0.0)) {
    throw OptionsError(fmt::format("platform side a = {} m must be positive", platform_side_m));
  }
  ModelConstants c;
  c.options = options;
  c.youngs_modulus_pa = physical.youngs_modulus_pa;
  if (options.section == LinkSection::exact_tube) {
    const TubeSection t = tube_section(physical.link_outer_diameter_m, physical.link_inner_diameter_m);
    c.link_area_m2 = t.area_m2;
    c.link_bending_inertia_m4 = t.bending_inertia_m4;
  } else {
    c.link_area_m2 = physical.link_area_m2;
    c.link_bending_inertia_m4 = physical.link_bending_inertia_m4;
  }
  c.drive_compliance_m_per_n = physical.screw_friction_coefficient * physical.screw_pitch_diameter_m *
                               physical.screw_lead_m / (2.0 * physical.servo_torsional_stiffness_n_m_per_rad);
  c.s_joint_stiffness_n_per_m = physical.s_joint_stiffness_n_per_m;
  c.r_joint_stiffness_n_per_m = physical.r_joint_stiffness_n_per_m;
  c.joint_compliance_m_per_n = 1.0 / physical.s_joint_stiffness_n_per_m + 1.0 / physical.r_joint_stiffness_n_per_m;
  c.length_scale = options.units == UnitReading::millimetre_lengths ? 1000.0 : 1.0;
  c.characteristic_length_m = options.characteristic_length_m > 0.0 ? options.characteristic_length_m : platform_side_m;
  return c;
}

double link_axial_compliance(const ModelConstants& c, double link_length_m) noexcept {
  return c.length_scale * link_length_m / (c.link_area_m2 * c.youngs_modulus_pa);
}

double constraint_stiffness(const ModelConstants& c, double link_length_m) noexcept {
  const double l = c.length_scale * link_length_m;
  const double cantilever = 3.0 * c.youngs_modulus_pa * c.link_bending_inertia_m4 / (l * l * l);
  const ConstraintJointCompliance& j = c.constraint_joints;
  if (!j.any()) return cantilever;
  return 1.0 / (1.0 / cantilever + j.translation_m_per_n + l * l * j.tilt_rad_per_n_m - 2.0 * l * j.coupling_per_n);
}

double paper_drive_compliance(const ModelConstants& c, double actuator_projection) noexcept {
  switch (c.options.drive_compliance_sign) {
    case DriveComplianceSign::signed_projection:
      return actuator_projection * c.drive_compliance_m_per_n;
    case DriveComplianceSign::absolute_projection:
      return std::abs(actuator_projection) * c.drive_compliance_m_per_n;
    case DriveComplianceSign::omitted:
      return 0.0;
  }
  return 0.0;
}

double paper_actuation_stiffness(const ModelConstants& c, double link_length_m, double actuator_projection, int limb) {
  const double ca = paper_drive_compliance(c, actuator_projection);
  const double cl = link_axial_compliance(c, link_length_m);
  if (c.options.actuation_combination == ActuationCombination::parallel) {
    const double drive = ca == 0.0 ? 0.0 : 1.0 / ca;
    return drive + 1.0 / cl + c.s_joint_stiffness_n_per_m + c.r_joint_stiffness_n_per_m;
  }
  const double total = ca + cl + c.joint_compliance_m_per_n;
  if (!(total > 0.0)) {
    throw StiffnessError(fmt::format("limb {}: the series compliance of Eq. 43a, Ca + Cl + 1/Ksp + 1/Krp = {:.6g} + "
                                     "{:.6g} + {:.6g} = {:.6g} m/N, is not positive",
                                     limb, ca, cl, c.joint_compliance_m_per_n, total),
                         limb);
  }
  return 1.0 / total;
}

double consistent_actuation_stiffness(const ModelConstants& c, double link_length_m,
                                      double actuator_projection) noexcept {
  return 1.0 / (actuator_projection * actuator_projection * c.drive_compliance_m_per_n +
                link_axial_compliance(c, link_length_m) + c.joint_compliance_m_per_n);
}

}  // namespace pkm::analytic
