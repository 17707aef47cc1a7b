#pragma once
// The record a batch keeps for one pose (format: docs/batch.md, "Records"), as a type with one
// JSON mapping: to_json writes every key of the record file and pose_record_from_json reads
// them back. The study evaluation builds it; the store writes, tabulates and reads it; the
// report reduces it. The sensitivity and Richardson blocks are types of their own with their
// mappings (record_sensitivity, record_extrapolation).
#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "analytic/indices.hpp"
#include "analytic/stiffness_matrix.hpp"
#include "batch/record_extrapolation.hpp"
#include "batch/record_sensitivity.hpp"
#include "core/error.hpp"
#include "core/matrix6.hpp"
#include "fem/beam3d.hpp"
#include "geometry/pose.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::batch {

/// The format name and version written into every record and checked on load.
inline constexpr const char* kRecordFormat = "pkmfem-batch-record";
inline constexpr int kRecordFormatVersion = 1;

/// ok: every model has a result; partial: some have; failed: none has (or the pose failed).
enum class PoseStatus { ok, partial, failed };
[[nodiscard]] const char* to_string(PoseStatus s) noexcept;
[[nodiscard]] std::optional<PoseStatus> find_pose_status(std::string_view s) noexcept;
[[nodiscard]] std::vector<std::string> pose_status_names();

/// An error recorded against a model of the pose, or against "pose" (no inverse kinematics, a
/// limit violated) or "comparisons" (two matrices in different conventions).
struct RecordedError {
  std::string model;
  std::optional<core::ErrorKind> kind;  ///< optional in the format (a record of an older pkmfem lacks it)
  std::string type;                     ///< the exception's class: "PoseError", "SolverError", ...
  std::string message;
};

/// The convention every matrix of a record is in: the case's analytic model at the pose (its
/// reference point and homogenisation), in frame O, order x, y, z, u, v, w.
struct RecordConvention {
  analytic::ReferencePoint reference = analytic::ReferencePoint::origin;
  Eigen::Vector3d reference_point_m = Eigen::Vector3d::Zero();
  analytic::Homogenisation homogenisation = analytic::Homogenisation::none;
  double characteristic_length_m = 1.0;
};
[[nodiscard]] RecordConvention record_convention(const analytic::StiffnessMatrix& k) noexcept;

/// What an FE leg's solve reports (every FE model but the extrapolated one).
struct FeLegFigures {
  std::int64_t dofs = 0;
  double symmetry_error = 0.0;        ///< of the condensed K, relative
  double equilibrium_residual = 0.0;  ///< the largest relative residual of the six unit load cases
  fem::BeamTheory beam_theory = fem::BeamTheory::Timoshenko;
  int elements_per_link = 0;
  mesh::JointRepresentation joint_springs = mesh::JointRepresentation::along_link;
};

/// The Richardson-extrapolated reduced solid leg: its finest level's DOFs and the block of
/// batch/record_extrapolation.hpp.
struct ExtrapolatedFigures {
  std::int64_t dofs = 0;
  mesh::JointRepresentation joint_springs = mesh::JointRepresentation::along_link;
  ExtrapolationRecord richardson;
};

/// One model's result at the pose: K in the record's convention, its indices and what its
/// kind of model reports besides (nothing for an analytic model).
struct ModelResult {
  core::Matrix6 k = core::Matrix6::Zero();
  analytic::StiffnessIndices indices;  ///< compliance_trace +inf when K is not positive definite
  std::variant<std::monostate, FeLegFigures, ExtrapolatedFigures> figures;
  std::optional<SensitivityRecord> sensitivity;  ///< with [study] sensitivity
};

/// An FE model against an analytic one, entry by entry (postproc::compare_stiffness).
struct ComparisonResult {
  std::string fe;
  std::string analytic;
  double relative_tolerance = 0.0;
  core::Matrix6 relative_difference = core::Matrix6::Zero();
  int significant_entries = 0;
  int disagreeing_entries = 0;
  double max_relative_difference = 0.0;
  bool all_agree = true;
};

struct PoseRecord {
  std::string key;        ///< 16 hex digits (batch/study_poses.hpp)
  std::string case_hash;  ///< hex64 of the case's study content hash
  geometry::Configuration configuration = geometry::Configuration::I;
  std::array<double, 3> q{};                    ///< SI (rad, rad, m)
  std::array<std::string, 3> coordinate_names;  ///< with their units: "alpha_rad", ..., "zc_m"
  std::optional<RecordConvention> convention;   ///< none when the pose itself failed
  std::vector<RecordedError> errors;
  std::map<std::string, ModelResult> models;            ///< by casefile::StudyModel name
  std::map<std::string, ComparisonResult> comparisons;  ///< by "fe:analytic"
  PoseStatus status = PoseStatus::failed;
  /// Seconds per model and "total" (the whole pose); none in a record read back without them.
  std::optional<std::map<std::string, double>> timings;
};

/// q in the units of the results table and the report: degrees, degrees, millimetres.
[[nodiscard]] std::array<double, 3> q_display(const PoseRecord& r) noexcept;

[[nodiscard]] nlohmann::json to_json(const PoseRecord& r);
/// The parts of the record the report shows as the record file holds them.
[[nodiscard]] nlohmann::json to_json(const RecordedError& e);
[[nodiscard]] nlohmann::json to_json(const RecordConvention& c);

/// The record of `j` (batch/pose_record_reader.cpp). Throws core::Error of kind io naming the
/// field and its value ("models.fe_beam.dofs is 1.5, not a whole number from 0 to 9007199254740992") at a key
/// it lacks, a value of the wrong type or range, or a name it does not know. The consistency of
/// the record (its status against its models and errors, the store's models) is record_defect's.
[[nodiscard]] PoseRecord pose_record_from_json(const nlohmann::json& j);

}  // namespace pkm::batch
