#include "casefile/detail/sections.hpp"

#include <fmt/format.h>
#include <filesystem>

#include "analytic/errors.hpp"
#include "casefile/case_error.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "core/units.hpp"

namespace pkm::casefile {

analytic::PhysicalParameters parse_physical(TableReader r, std::string* joint_stiffness_file,
                                            std::vector<JointMatrixRecord>* joint_matrices,
                                            std::vector<JointContactTangentRecord>* contact_tangents) {
  analytic::PhysicalParameters p;
  // Each input within the range of a real leg, checked where it enters (the case file and
  // --set alike), so that no derived quantity (a drive stiffness, a section, K) can overflow,
  // underflow or lose definiteness in floating point for want of a check.
  auto ranged = [&r](const char* key, double lo, double hi, const char* unit) {
    const double v = r.number(key);
    r.require_range(key, v, lo, hi, unit);
    return v;
  };
  p.youngs_modulus_pa = ranged("youngs_modulus_pa", 1e6, 1e13, "Pa");
  p.link_area_m2 = ranged("link_area_m2", 1e-12, 1.0, "m^2");
  p.link_bending_inertia_m4 = ranged("link_bending_inertia_m4", 1e-24, 1.0, "m^4");
  p.link_outer_diameter_m = core::mm_to_m(ranged("link_outer_diameter_mm", 0.01, 1e4, "mm"));
  p.link_inner_diameter_m = core::mm_to_m(ranged("link_inner_diameter_mm", 0.0, 1e4, "mm"));
  if (auto file = r.optional_string("joint_stiffness_file")) {
    // The file replaces both joint stiffnesses; giving them too would leave two sources of
    // one number, so it is an error rather than a precedence rule.
    for (const char* key : {"s_joint_stiffness_n_per_m", "r_joint_stiffness_n_per_m"}) {
      if (r.has(key)) {
        throw CaseError(
            fmt::format("{}: is given together with joint_stiffness_file ({}); the file replaces "
                        "s_joint_stiffness_n_per_m and r_joint_stiffness_n_per_m: remove one or the other",
                        r.where(key), r.where("joint_stiffness_file")));
      }
    }
    // Relative to the case file's folder.
    namespace fs = std::filesystem;
    fs::path path(*file);
    if (path.is_relative()) path = fs::path(r.file()).parent_path() / path;
    const std::string resolved = path.lexically_normal().string();
    JointStiffnessFile f;
    try {
      f = read_joint_stiffness_file(resolved);
    } catch (const CaseError& e) {
      throw CaseError(fmt::format("{}: {}", r.where("joint_stiffness_file"), e.what()));
    }
    p.s_joint_stiffness_n_per_m = f.ksp.value_n_per_m;
    p.r_joint_stiffness_n_per_m = f.krp.value_n_per_m;
    if (joint_stiffness_file != nullptr) *joint_stiffness_file = resolved;
    if (joint_matrices != nullptr) *joint_matrices = f.matrices;
    if (contact_tangents != nullptr) *contact_tangents = f.contact_tangents;
  } else {
    p.s_joint_stiffness_n_per_m = ranged("s_joint_stiffness_n_per_m", 1.0, 1e15, "N/m");
    p.r_joint_stiffness_n_per_m = ranged("r_joint_stiffness_n_per_m", 1.0, 1e15, "N/m");
  }
  p.servo_torsional_stiffness_n_m_per_rad = ranged("servo_torsional_stiffness_n_m_per_rad", 1e-3, 1e12, "N m/rad");
  p.screw_friction_coefficient = ranged("screw_friction_coefficient", 1e-6, 1.0, "");
  p.screw_pitch_diameter_m = core::mm_to_m(ranged("screw_pitch_diameter_mm", 0.01, 1e4, "mm"));
  p.screw_lead_m = core::mm_to_m(ranged("screw_lead_mm", 1e-3, 1e4, "mm"));
  // The drive stiffness the four drive keys make (Eqs. 38-40): 1/Ca = 2 Ksmi / (mu_c ds p).
  // Each key in range can still give a drive stiffer than any joint by ten or more orders of
  // magnitude, which no stiffness matrix survives in floating point: checked here, by name.
  const double drive = 2.0 * p.servo_torsional_stiffness_n_m_per_rad /
                       (p.screw_friction_coefficient * p.screw_pitch_diameter_m * p.screw_lead_m);
  if (!(drive >= 1.0 && drive <= 1e13)) {
    throw CaseError(fmt::format(
        "{}: [physical]: the drive stiffness 2 servo_torsional_stiffness_n_m_per_rad / (screw_friction_coefficient x "
        "screw_pitch_diameter_mm x screw_lead_mm) = 2 x {:g} / ({:g} x {:g} mm x {:g} mm) = {:.6g} N/m is outside "
        "[1, 1e13] N/m (Table 2 gives 1.16e11 N/m)",
        r.file(), p.servo_torsional_stiffness_n_m_per_rad, p.screw_friction_coefficient, p.screw_pitch_diameter_m * 1e3,
        p.screw_lead_m * 1e3, drive));
  }
  r.finish();
  try {
    analytic::validate(p);
  } catch (const analytic::OptionsError& e) {
    throw CaseError(fmt::format("{}: [physical]: {}", r.file(), e.what()));
  }
  return p;
}

analytic::ModelOptions parse_analytic_options(TableReader r) {
  analytic::ModelOptions o;
  if (auto v = r.optional_string("model", analytic::model_kind_names())) o.model = analytic::parse_model_kind(*v);
  if (auto v = r.optional_string("reference_point", analytic::reference_point_names())) {
    o.reference_point = analytic::parse_reference_point(*v);
  }
  if (auto v = r.optional_string("homogenisation", analytic::homogenisation_names())) {
    o.homogenisation = analytic::parse_homogenisation(*v);
  }
  if (auto v = r.optional_number("characteristic_length_mm")) {
    r.require_range("characteristic_length_mm", *v, 0.0, 1e5, "mm");
    o.characteristic_length_m = core::mm_to_m(*v);
  }
  if (auto v = r.optional_string("link_section", analytic::link_section_names())) {
    o.section = analytic::parse_link_section(*v);
  }
  if (auto v = r.optional_string("units", analytic::unit_reading_names())) o.units = analytic::parse_unit_reading(*v);
  if (auto v = r.optional_string("actuation_combination", analytic::actuation_combination_names())) {
    o.actuation_combination = analytic::parse_actuation_combination(*v);
  }
  if (auto v = r.optional_string("drive_compliance_sign", analytic::drive_compliance_sign_names())) {
    o.drive_compliance_sign = analytic::parse_drive_compliance_sign(*v);
  }
  if (auto v = r.optional_string("actuation_row_scaling", analytic::actuation_row_scaling_names())) {
    o.actuation_row_scaling = analytic::parse_actuation_row_scaling(*v);
  }
  r.finish();
  try {
    analytic::validate(o);
  } catch (const analytic::OptionsError& e) {
    throw CaseError(fmt::format("{}: [analytic]: {}", r.file(), e.what()));
  }
  return o;
}

}  // namespace pkm::casefile
