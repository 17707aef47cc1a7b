#pragma once
// The case file: a TOML description of the mechanism, the pose and what to run, with
// explicit units in every key (_mm, _deg, ...), validated on load. SI units after load.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analytic/model_options.hpp"
#include "analytic/physical_parameters.hpp"
#include "casefile/fe_section.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "casefile/joints_section.hpp"
#include "casefile/study_spec.hpp"
#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"
#include "geometry/workspace.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::casefile {

/// How the case gives its pose.
///  coordinates: the independent coordinates; any of them may be "home" (the stated home).
///  strokes:     three actuator strokes, solved by forward kinematics from the home pose.
struct PoseSpec {
  geometry::Configuration configuration = geometry::Configuration::I;
  enum class Kind { coordinates, strokes } kind = Kind::coordinates;
  std::array<std::optional<double>, 3> q{};  ///< nullopt = "home"; radians, metres
  std::array<double, 3> strokes_m{};
  /// The case's own statement that its pose breaks a limit of Eqs. 12-14 on purpose (the
  /// paper's configuration-III home): the commands then run there, as with
  /// --allow-limit-violations, and every output names the violation.
  bool allow_limit_violations = false;
};

struct WorkspaceSpec {
  std::size_t samples = 300000;
  std::uint64_t seed = 1;
  std::optional<geometry::CoordinateBox> box;  ///< nullopt: default_workspace_box()
};

struct CaseFile {
  std::string path;
  std::string name;
  std::string description;
  geometry::LegParameters mechanism;
  PoseSpec pose;
  WorkspaceSpec workspace;
  analytic::PhysicalParameters physical;          ///< [physical] (Table 2); Table 2 when absent
  std::string joint_stiffness_file;               ///< [physical] joint_stiffness_file, resolved; empty: Ksp, Krp inline
  std::vector<JointMatrixRecord> joint_matrices;  ///< that file's [matrices] (version 4), for [fe] joint_matrices
  /// That file's [contact_tangents] (version 5, a contact interface), for [fe] joint_matrices with
  /// joint_springs = "contact_tangent_solids".
  std::vector<JointContactTangentRecord> joint_contact_tangents;
  analytic::ModelOptions analytic;  ///< [analytic]; analytic::default_options() when absent
  FeSpec fe;                        ///< [fe]; FeSpec{} defaults when absent
  JointsSpec joints;                ///< [joints] (the solid joint models); defaults when absent
  std::optional<StudySpec> study;   ///< [study] (casefile/study_spec.hpp); only batch runs need it
  std::optional<sensitivity::UncertaintySpec> uncertainty;  ///< [sensitivity] (docs/sensitivity.md)
};

/// Parses and validates a case file, after applying `overrides` ("section.key=value", the
/// value in TOML syntax; a bare word is taken as a string). Throws CaseError naming the
/// file, line, key and value of the first problem.
[[nodiscard]] CaseFile load_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// As load_case, from TOML text (for tests and embedded cases); `origin` names it.
[[nodiscard]] CaseFile parse_case(std::string_view text, const std::string& origin,
                                  const std::vector<std::string>& overrides = {});

/// The pose coordinates that the case's pose spec describes (home values filled in, or
/// forward kinematics run). Throws geometry::PoseError when the pose cannot be solved.
[[nodiscard]] geometry::PoseCoordinates resolve_pose(const CaseFile& c);

/// The leg's state at the case's pose (inverse kinematics of resolve_pose). A pose that
/// cannot be solved is a geometry::PoseError whose message starts with the case file and
/// "[pose]", so that it names its source like every other error about a case.
[[nodiscard]] geometry::LegState resolve_state(const CaseFile& c);

}  // namespace pkm::casefile
