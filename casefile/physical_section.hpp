#pragma once
// The [physical] (Table 2) and [analytic] (model options) sections of a case file.
#include <string>

#include "analytic/model_options.hpp"
#include "analytic/physical_parameters.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "casefile/table_reader.hpp"

namespace pkm::casefile {

/// [physical]: Table 2 with the unit in every key, converted to SI:
///   youngs_modulus_pa, link_area_m2, link_bending_inertia_m4, link_outer_diameter_mm,
///   link_inner_diameter_mm, s_joint_stiffness_n_per_m, r_joint_stiffness_n_per_m,
///   servo_torsional_stiffness_n_m_per_rad, screw_friction_coefficient,
///   screw_pitch_diameter_mm, screw_lead_mm.
/// Every key is required (the table is the record of what was computed), except that
/// joint_stiffness_file = "path" (relative to the case file's folder; written by `pkmfem
/// joints`, casefile/joint_stiffness_file.hpp) replaces s_joint_stiffness_n_per_m and
/// r_joint_stiffness_n_per_m by the file's [ksp] and [krp] values; giving the file and
/// either key is an error naming both. The resolved path goes to `joint_stiffness_file`, and
/// the file's [matrices] (version 4; empty before) to `joint_matrices`.
/// Throws CaseError naming file:line and key for a missing, mistyped, unknown or
/// non-positive value, and the case key and the stiffness file's own file:line and key for
/// a missing, foreign, malformed or wrong-version stiffness file.
[[nodiscard]] analytic::PhysicalParameters parse_physical(TableReader r, std::string* joint_stiffness_file = nullptr,
                                                          std::vector<JointMatrixRecord>* joint_matrices = nullptr);

/// [analytic]: the model options, every key optional (defaults: analytic::default_options()):
///   model, reference_point, homogenisation, characteristic_length_mm (0 = platform side),
///   link_section, units, actuation_combination, drive_compliance_sign, actuation_row_scaling.
/// Values are the option names of analytic/model_options.hpp. Throws CaseError.
[[nodiscard]] analytic::ModelOptions parse_analytic_options(TableReader r);

}  // namespace pkm::casefile
