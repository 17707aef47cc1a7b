#pragma once
// The joint stiffness file: what `pkmfem joints` extracts from the solid S and R joint
// models and what a case's [physical] joint_stiffness_file key feeds into the analytic and
// leg FE models in place of s_joint_stiffness_n_per_m (Ksp) and r_joint_stiffness_n_per_m
// (Krp). TOML, written atomically; format described in docs/joints.md ("The joint
// stiffness file"). SI units, the unit in every key.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/matrix6.hpp"
#include "fem/contact/load_step.hpp"
#include "mesh/joint_names.hpp"

namespace pkm::casefile {

inline constexpr const char* kJointStiffnessFormat = "pkmfem-joint-stiffness";
/// Written: 5; read: 1 (bonded only), 2 (adds [contact], without the R axial curve), 3
/// (adds [contact.revolute_axial], the thrust-face curve, and allows it as a contact Krp), 4
/// (adds [matrices.spherical] and [matrices.revolute], the bonded joints' matrices) and 5 (adds,
/// with a contact interface, [contact_tangents.<joint>_<link load>], the contact tangents).
inline constexpr int kJointStiffnessVersion = 5;

/// [matrices.<joint>] (version 4): the bonded joint's stiffness in its constrained directions at
/// the finest bonded level, in the joint frame, the joint's freedoms released (zero rows and
/// columns), as mesh/joint_superelement.hpp defines it: the finest level the extraction ran. The
/// leg's bonded_solids joints take these with [fe] joint_matrices = "joint_stiffness_file";
/// otherwise they condense [joints] at level 0 themselves.
struct JointMatrixRecord {
  mesh::JointType joint = mesh::JointType::spherical;
  int level = 0;  ///< the bonded refinement level it was condensed at
  std::int64_t dofs = 0;
  std::string frame;     ///< the joint frame, and how the leg places it at a pose
  std::string freedoms;  ///< "rx ry rz" (S) | "ry" (R)
  /// Of the parts as meshed: R the clevis angle ([joints.revolute] clevis_angle_deg, 0: the lugs
  /// straight opposite the arm); S 0 (the stud along the housing's axis).
  double relative_angle_deg = 0.0;
  std::vector<double> stiffness;  ///< 36 entries, row-major, ux uy uz rx ry rz: N/m, N/rad, N m/rad
};

/// [contact_tangents.<joint>_<compression|tension>] (version 5, contact interface only): the
/// joint's frictionless contact tangent stiffness in its constrained directions at the preload,
/// with the link in compression or in tension (joints/contact_tangent.hpp), in the joint frame of
/// [matrices.<joint>], zero rows and columns at the freedoms; what the leg's
/// contact_tangent_solids joints take with [fe] joint_matrices = "joint_stiffness_file". A
/// load state without a tangent (the contact does not carry the preload, or the active set does
/// not hold under an increment) keeps the reason instead of the matrix.
struct JointContactTangentRecord {
  mesh::JointType joint = mesh::JointType::spherical;
  mesh::LinkLoad link = mesh::LinkLoad::compression;
  double preload_n = 0.0;
  int level = 0;  ///< the contact mesh level ([joints.contact] level, the leg's)
  std::string frame;
  std::string freedoms;
  std::string models;  ///< the contact models and the preload, one line
  /// With a tangent, of its contact model (one per joint; arrays of one): nodes in contact at
  /// the preload, paired nodes, and the frozen-set compliance's asymmetry (reciprocity; below
  /// 1e-6 accepted).
  std::vector<std::int64_t> active_nodes, paired_nodes;
  std::vector<double> asymmetry;
  std::string no_tangent;         ///< why there is none; empty when `stiffness` holds the tangent
  std::vector<double> stiffness;  ///< 36 entries, row-major, ux uy uz rx ry rz: N/m, N/rad, N m/rad; or empty
  [[nodiscard]] bool has_tangent() const { return no_tangent.empty(); }
};

/// A stored joint matrix's 36 entries (row-major, ux uy uz rx ry rz, as [matrices] and
/// [contact_tangents] hold them) as the 6 x 6, and the 6 x 6 as those entries. The entries must
/// be 36 (the reader checks it).
[[nodiscard]] core::Matrix6 joint_matrix(const std::vector<double>& row_major);
[[nodiscard]] std::vector<double> joint_matrix_entries(const core::Matrix6& k);

/// The freedoms' names of a joint ("rx ry rz" for the S joint, "ry" for the R joint).
[[nodiscard]] const char* joint_freedom_names(mesh::JointType joint) noexcept;

/// Where a value of the file comes from: the bonded levels' Richardson value or their finest
/// level's k, or the contact measure (secant or tangent) of the direction's curve.
enum class ValueSource { richardson, finest, contact_secant, contact_tangent };
/// "richardson" | "finest" | "contact_secant" | "contact_tangent" (the file's value_source).
[[nodiscard]] const char* name(ValueSource s) noexcept;
/// The value source named `name` (as name() writes it); none for another name.
[[nodiscard]] std::optional<ValueSource> find_value_source(std::string_view name) noexcept;
/// The value source of the contact measure `m`.
[[nodiscard]] ValueSource contact_value_source(mesh::ContactMeasure m) noexcept;

/// One extracted direction of one joint over the refinement levels (coarse to fine).
struct JointDirectionConvergence {
  mesh::JointDirection direction = mesh::JointDirection::spherical_radial;  ///< of its joint
  std::vector<double> element_size_m;
  std::vector<double> interface_element_size_m;
  std::vector<std::int64_t> dofs;
  std::vector<double> k_n_per_m;
  bool monotone = false;        ///< >= 3 levels and the two finest differences of one sign
  double observed_order = 0.0;  ///< p of the three finest levels; only when monotone
  /// Richardson's value is used only when monotone and p > 0: a negative p (differences
  /// growing with refinement) means the levels are not in the asymptotic range, and the
  /// "extrapolation" would step away from the finest value, against the convergence.
  bool extrapolated = false;
  double extrapolated_n_per_m = 0.0;  ///< the value used: Richardson's when extrapolated, else the finest k
  [[nodiscard]] double value_n_per_m() const { return extrapolated_n_per_m; }
  [[nodiscard]] ValueSource value_source() const {
    return extrapolated ? ValueSource::richardson : ValueSource::finest;
  }
};

/// The value that replaces one [physical] key.
struct JointStiffnessValue {
  double value_n_per_m = 0.0;
  mesh::JointDirection direction = mesh::JointDirection::spherical_axial;  ///< of its joint
  ValueSource value_source = ValueSource::finest;
  std::string meaning;
};

/// [contact] of a version-2 or -3 file with interface = "contact": the settings of the curves.
struct JointContactSettings {
  double clearance_m = 0.0;
  double preload_n = 0.0;
  double load_n = 0.0;  ///< the stated load: where the measure is taken
  int load_steps = 0;
  mesh::ContactMeasure stiffness = mesh::ContactMeasure::secant;  ///< which measure became Ksp / Krp
  double penalty_factor = 0.0;
  int level = 0;   ///< the finest contact level (whose curves the file holds)
  int levels = 1;  ///< contact mesh levels (version 3; a version-2 file: 1)
  double element_size_m = 0.0;
  double interface_element_size_m = 0.0;
};

/// [contact.<joint>_<direction>]: one load-deflection curve (preload first, load_n last).
struct JointContactCurveRecord {
  mesh::JointDirection direction = mesh::JointDirection::spherical_radial;
  std::vector<double> load_direction;           ///< the unit load vector (3)
  std::vector<fem::LoadDeflectionPoint> steps;  ///< load_steps + 1 points, the preload first
  std::int64_t paired_nodes = 0;
  std::int64_t dofs = 0;
  double bonded_n_per_m = 0.0;  ///< bonded, with the contact model's boundary conditions
  /// Version 3: the chosen measure at load_n on each contact level (coarse to fine), their
  /// DOFs, and the Richardson rule's outcome over the three finest (as for the bonded levels).
  std::vector<double> level_k_n_per_m;
  std::vector<std::int64_t> level_dofs;
  bool monotone = false;
  double observed_order = 0.0;  ///< only when monotone
  bool extrapolated = false;
  double value_n_per_m = 0.0;  ///< the Richardson value when extrapolated, else the finest level's measure
};

/// The contact directions of each joint in a file of `version` (2: no revolute axial; 3: all
/// five), in the file's [contact.<joint>_<direction>] order.
[[nodiscard]] std::vector<mesh::JointDirection> joint_contact_direction_keys(int version = kJointStiffnessVersion);

struct JointStiffnessFile {
  JointStiffnessValue ksp;  ///< replaces s_joint_stiffness_n_per_m
  JointStiffnessValue krp;  ///< replaces r_joint_stiffness_n_per_m
  std::string interface_model = "bonded";
  std::string loading;
  int levels = 0;
  double refinement_ratio = 0.0;
  std::string case_file;
  std::string case_fnv1a64;    ///< FNV-1a-64 of the case file's bytes, 16 hex digits
  std::string case_overrides;  ///< the --set overrides applied on top of the file, space-separated ("" for none)
  std::string pkmfem_version;
  std::vector<JointDirectionConvergence> convergence;   ///< S radial, S axial, R along, R across, R axial
  int version = kJointStiffnessVersion;                 ///< as read (1 to 4); written: always kJointStiffnessVersion
  JointContactSettings contact;                         ///< only when interface_model == "contact"
  std::vector<JointContactCurveRecord> contact_curves;  ///< joint_contact_direction_keys() order
  std::vector<JointMatrixRecord> matrices;              ///< version 4: spherical, revolute; empty before
  /// Version 5 with a contact interface: spherical compression, tension, revolute compression,
  /// tension (joint_contact_tangent_order()); empty otherwise.
  std::vector<JointContactTangentRecord> contact_tangents;
};

/// The joints and link loads of [contact_tangents.*], in the file's order.
[[nodiscard]] const std::vector<std::pair<mesh::JointType, mesh::LinkLoad>>& joint_contact_tangent_order();
/// The table name of a contact tangent: "<joint>_<link load>" ("spherical_compression", ...).
[[nodiscard]] std::string contact_tangent_key(mesh::JointType joint, mesh::LinkLoad link);

/// The directions of both joints, in the file's [convergence.<joint>_<direction>] order.
[[nodiscard]] const std::vector<mesh::JointDirection>& joint_direction_keys();

/// Writes `f` atomically (temporary + rename). Throws std::runtime_error naming the path.
void write_joint_stiffness_file(const std::string& path, const JointStiffnessFile& f);

/// Reads and validates the file. Throws CaseError naming file:line, [section] key and value
/// for a missing file, a TOML error, a foreign format, a wrong version, a missing, mistyped
/// or unknown key, or a stiffness that is not finite and positive.
[[nodiscard]] JointStiffnessFile read_joint_stiffness_file(const std::string& path);

/// FNV-1a 64 of bytes, as 16 hex digits.
[[nodiscard]] std::string fnv1a64_hex(std::string_view bytes);

}  // namespace pkm::casefile
