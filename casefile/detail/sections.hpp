#pragma once
// The case file's sections parsed from TOML: the one header of casefile/ that names the
// parsers. The layering test keeps it inside casefile/ (a folder's detail/ headers are its
// own) and toml++ in casefile's sources and detail/ headers, so no public header carries it.
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analytic/model_options.hpp"
#include "analytic/physical_parameters.hpp"
#include "casefile/detail/table_reader.hpp"
#include "casefile/fe_section.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "casefile/joints_section.hpp"
#include "casefile/study_spec.hpp"
#include "geometry/workspace.hpp"
#include "sensitivity/uncertainty.hpp"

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
[[nodiscard]] analytic::PhysicalParameters parse_physical(
    TableReader r, std::string* joint_stiffness_file = nullptr,
    std::vector<JointMatrixRecord>* joint_matrices = nullptr,
    std::vector<JointContactTangentRecord>* contact_tangents = nullptr);

/// [analytic]: the model options, every key optional (defaults: analytic::default_options()):
///   model, reference_point, homogenisation, characteristic_length_mm (0 = platform side),
///   link_section, units, actuation_combination, drive_compliance_sign, actuation_row_scaling.
/// Values are the option names of analytic/model_options.hpp. Throws CaseError.
[[nodiscard]] analytic::ModelOptions parse_analytic_options(TableReader r);

/// Parses [fe] (the keys at FeSpec, casefile/fe_section.hpp); throws CaseError naming file:line, key
/// and value.
[[nodiscard]] FeSpec parse_fe(TableReader r);

/// Parses [joints] (the keys at JointsSpec, casefile/joints_section.hpp); throws CaseError naming
/// file:line, [joints.sub] key and value; the cross-key conditions of mesh::validate() are
/// reported with the section and its message.
[[nodiscard]] JointsSpec parse_joints(TableReader r);

/// [sensitivity]: the uncertain inputs of a case and how their spread is propagated.
///
///   [sensitivity]
///   monte_carlo_samples = 2000        # 0 .. 1e7; 0: first order only (default 1000)
///   solid_monte_carlo_samples = 20    # 0 .. 1e7: the first N of them for the legs whose solids
///                                     # the spread changes (joint solids, the reduced leg's link
///                                     # bodies), each sample condensing them anew (default 0:
///                                     # those legs have the first order only)
///   seed = 20261220                   # of the Monte Carlo samples (default 20261220)
///   [sensitivity.uncertain]           # each key an input: its case key or its symbol
///   Ksp = { interval = [4.488e8, 5.171e8] }                  # uniform on [lower, upper]
///   "physical.link_outer_diameter_mm" = { normal = [10.0, 0.02] }   # mean, standard deviation
/// Values are in the unit of the input's case key (mm for the _mm keys). Errors name the file,
/// line, key and values.
[[nodiscard]] sensitivity::UncertaintySpec parse_sensitivity(TableReader r);
/// Throws CaseError naming the [sensitivity.uncertain] key unless the joint solids stay valid
/// (mesh::validate) with each uncertain joint-solid input at its centre and at the ends of its
/// spread (an interval's; a normal's mean -/+ 6 sd, as the inputs' domains are checked).
void check_joint_spread(const sensitivity::UncertaintySpec& spec, const JointsSpec& joints);

/// Parses root["study"] (which must exist) of the document `root` from `file`, and sets
/// content_hash. Throws CaseError naming file:line, key and value of the first problem.
[[nodiscard]] StudySpec parse_study(const toml::table& root, const std::string& file);

/// The hash described at StudySpec::content_hash.
[[nodiscard]] std::uint64_t case_content_hash(const toml::table& root);

/// I: alpha, beta, zc; III: alpha_prime, gamma, yc (angles then the position coordinate).
[[nodiscard]] std::array<const char*, 3> coordinate_keys(geometry::Configuration c) noexcept;

/// Reads <q1>_range_deg, <q2>_range_deg, <q3>_range_mm ([min, max] each) into a box in rad
/// and m; nullopt when none is given. Throws CaseError naming file:line and key for a range
/// with min > max or when only some of the three are given.
[[nodiscard]] std::optional<geometry::CoordinateBox> parse_coordinate_box(TableReader& r, geometry::Configuration c);

}  // namespace pkm::casefile
