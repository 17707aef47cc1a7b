#pragma once
// The joint-stiffness extraction of `pkmfem joints`: the S and R joint solids of a case's
// [joints] section meshed at refinement levels 0..L-1 (both element sizes divided by the
// ratio r per level), the bonded stiffness along the mechanism's directions at each level
// (extract_bonded_stiffness), Richardson's observed order and extrapolated value from
// the three finest levels (fem/richardson.hpp; used only when monotone with p > 0), and the joint stiffness file's
// content.
#include <functional>
#include <string>
#include <vector>

#include "casefile/joint_stiffness_file.hpp"
#include "casefile/joints_section.hpp"
#include "joints/bonded_extraction.hpp"
#include "joints/contact_tangent.hpp"
#include "joints/joint_contact.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::joints {

struct JointLevel {
  double element_size_m = 0.0;
  double interface_element_size_m = 0.0;
  std::int64_t dofs = 0;
  std::size_t nodes = 0;
  std::size_t elements = 0;
  std::vector<double> k_n_per_m;  ///< per direction
  double mesh_seconds = 0.0;
  double solve_seconds = 0.0;  ///< analysis + condensation (+ fields at the finest level)
};

struct JointConvergenceResult {
  mesh::JointType joint = mesh::JointType::spherical;
  std::vector<mesh::JointDirection> direction_ids;
  std::vector<JointLevel> levels;                               ///< coarse to fine
  std::vector<casefile::JointDirectionConvergence> directions;  ///< per direction: k per level, order, value
  mesh::JointMesh finest_mesh;
  JointStiffness finest;  ///< with fields when asked for
};

/// One load state's contact tangent of a joint (joints/contact_tangent.hpp): the link in
/// compression or in tension at [joints.contact] preload_n, on the mesh of [joints.contact]
/// level (the leg's contact_tangent_solids joints' mesh). A state whose contact does not carry
/// the preload, or whose active set changes under every increment, has no tangent: `error`
/// says why, and the extraction goes on.
struct JointContactTangentResult {
  mesh::LinkLoad link = mesh::LinkLoad::compression;
  bool ok = false;
  JointContactTangent tangent;  ///< when ok (with each part's unit-load fields when fields were asked for)
  std::string error;            ///< when not ok
  double seconds = 0.0;
};

/// One joint's contact extraction ([joints.contact], joints/joint_contact.hpp): the
/// load-deflection curve of each contact direction on each contact mesh level, the bonded
/// stiffness with the same boundary conditions beside it; curves, fields, mesh and sizes are
/// the finest contact level's, `convergence` the measure over the levels.
struct JointContactResult {
  mesh::JointType joint = mesh::JointType::spherical;
  bool run = false;  ///< false: no contact interface was asked for
  int level = 0;     ///< the finest contact level
  double element_size_m = 0.0;
  double interface_element_size_m = 0.0;
  std::int64_t dofs = 0;  ///< full DOFs of the contact model (interface copies included)
  double mesh_seconds = 0.0;
  double seconds = 0.0;  ///< the contact curves and the bonded comparison
  std::string free_modes;
  std::vector<JointContactCurve> curves;
  /// Per curve (same order): the contact measure at load_n on each contact level, its
  /// observed order and Richardson value (the bonded levels' rule); value_n_per_m() is the
  /// measure that becomes Ksp / Krp.
  std::vector<casefile::JointDirectionConvergence> convergence;
  std::vector<JointContactFields> fields;  ///< per curve, at load_n, when fields were asked for
  mesh::JointMesh mesh;
  int tangent_level = 0;                            ///< [joints.contact] level: the tangents' mesh
  std::vector<JointContactTangentResult> tangents;  ///< the link in compression, then in tension
  std::vector<std::string> tangent_part_names;      ///< of the tangents' mesh
};

/// The signed unit load of a direction in the contact run: S axial -z (the stud pressed into
/// the socket: the link in compression), S radial +x, R radial along the link -z (the link
/// pushing the eye onto the pin), R radial across the clevis +x, R axial +y (the eye pushed
/// across its axial play onto the lug_pos_y face).
[[nodiscard]] fem::Vec3 contact_load_direction(mesh::JointDirection direction) noexcept;

/// The chosen measure ([joints.contact] stiffness) of a curve at its last step (load_n).
[[nodiscard]] double contact_measure(const JointContactCurve& c, mesh::ContactMeasure stiffness);

struct JointExtraction {
  JointConvergenceResult spherical, revolute;
  JointContactResult spherical_contact, revolute_contact;  ///< only with [joints.contact] interface = "contact"
  int levels = 0;
  double refinement_ratio = 0.0;
};

/// Runs the levels (and, with interface = "contact", the contact curves; a contact that
/// cannot carry a load throws fem::ContactError naming the joint, direction, load and
/// clearance; and the contact tangents of both link loads, a failed one recorded);
/// `progress` (may be empty) gets one line per step. `with_fields` keeps
/// the finest level's unit-load displacement and von Mises fields (for VTK).
[[nodiscard]] JointExtraction extract_joint_stiffness(const casefile::JointsSpec& spec, int levels, bool with_fields,
                                                      const std::function<void(const std::string&)>& progress);

/// The file content: Ksp = the S joint's `spec.ksp_direction` value, Krp = the R joint's
/// `spec.krp_direction` value (Richardson-extrapolated when the three finest levels are
/// monotone, else the finest level's k), with their meaning and the provenance.
[[nodiscard]] casefile::JointStiffnessFile joint_stiffness_file(
    const JointExtraction& x, const casefile::JointsSpec& spec, const std::string& case_path,
    const std::string& case_hash, const std::string& version, const std::vector<std::string>& overrides = {});

/// The entry of `direction` in `r.directions`; throws std::invalid_argument naming it.
[[nodiscard]] const casefile::JointDirectionConvergence& direction(const JointConvergenceResult& r,
                                                                   mesh::JointDirection direction);

}  // namespace pkm::joints
