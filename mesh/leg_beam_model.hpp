#pragma once
// The FE model of the whole leg at a pose, links as 3D beams meshed by Gmsh.
//
// Per limb i (all in frame O, from the geometry's joint frames):
//   ground node G_i at B_i, fixed;
//   slider node P_i at B_i: a prismatic joint to G_i along the actuator axis s1_i (all
//     rotations and the two transverse translations coupled) and an axial spring to ground
//     of the drive stiffness k_d = 1/C_i (Eqs. 38-39: C_i = mu_c ds p / (2 Ksm));
//   R joint at B_i between P_i and the link's first node: three translations and the two
//     rotations normal to s2_i coupled, rotation about s2_i free;
//   link B_i -> S_i: Gmsh line elements (transfinite, `elements_per_link`), each a
//     two-node beam (Euler-Bernoulli or Timoshenko) with the 10/7 mm tube section;
//   S joint at S_i between the link's last node and the platform node: three
//     translations coupled, rotations free;
//   joint compliance (JointRepresentation):
//     along_link: the coupling along the link direction k_i is replaced by a spring (Ksp at
//       S, Krp at R): the paper's assumption;
//     all_coupled: every coupled translation is replaced by a spring of that stiffness
//       (rotational couplings stay rigid: the paper gives no rotational joint stiffness);
//     bonded_solids: no coupling; each joint is the 6x6 stiffness of its bonded solid in its
//       constrained directions (mesh/joint_superelement.hpp: S translations, R translations
//       and tilts with their couplings, the joint's freedoms free), placed in the joint frame
//       at the pose (joint_frame_in_leg);
//     contact_tangent_solids: the same with the joints' contact tangent matrices.
// Platform and end link rigid (the paper's assumptions 3 and 5): the three platform S
// nodes are rigid links of the reference node, which sits at `reference_point_m`.
// Physical groups name every part: limb<i>_link (curves), limb<i>_r_joint,
// limb<i>_s_joint (points), platform (points S1..S3 and the reference point).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fem/model.hpp"
#include "geometry/pose.hpp"

namespace pkm::mesh {

/// Material and stiffness data of the leg FE models, SI units.
struct LegFeProperties {
  double youngs_modulus_pa = 2.03e11;
  double poisson_ratio = 0.3;            ///< not in the paper; steel
  double tube_outer_diameter_m = 0.010;  ///< Table 2's A and Iz are this 10/7 mm tube
  double tube_inner_diameter_m = 0.007;
  double s_joint_stiffness_n_per_m = 2.5e8;  ///< Ksp
  double r_joint_stiffness_n_per_m = 0.8e8;  ///< Krp
  double drive_stiffness_n_per_m = 1.16e11;  ///< along the actuator axis, 1/C_i
  /// The joints' stiffness in their own frames (mesh/joint_superelement.hpp), for the
  /// representations that use joint matrices (uses_joint_matrices) only; zero otherwise.
  core::Matrix6 s_joint_matrix = core::Matrix6::Zero();
  core::Matrix6 r_joint_matrix = core::Matrix6::Zero();
  /// Directions (joint frame, bits ux..rz) the joint holds rigidly instead, their rows and
  /// columns of the matrix zero: none for a joint solid. With them the same joint element
  /// expresses the scalar-spring models (e.g. R: all but uz and ry rigid, K = Krp e_z e_z^T).
  fem::DofMask s_joint_rigid = 0;
  fem::DofMask r_joint_rigid = 0;
};
void validate(const LegFeProperties& p);
/// Throws fem::InputError unless the joint matrices (uses_joint_matrices) are symmetric positive
/// semidefinite, zero exactly at the joints' freedoms and rigid directions, the freedoms not
/// rigid, and with a positive diagonal elsewhere.
void validate_joint_matrices(const LegFeProperties& p);

/// contact_tangent_solids: as bonded_solids, the matrices being the joints' frictionless
/// contact tangents at a stated preload (joints/contact_tangent.hpp).
enum class JointRepresentation { along_link, all_coupled, bonded_solids, contact_tangent_solids };
/// True for the representations whose joints are the joint solids' matrices (bonded_solids,
/// contact_tangent_solids): LegFeProperties::s_joint_matrix and r_joint_matrix.
[[nodiscard]] constexpr bool uses_joint_matrices(JointRepresentation r) noexcept {
  return r == JointRepresentation::bonded_solids || r == JointRepresentation::contact_tangent_solids;
}
[[nodiscard]] const char* to_string(JointRepresentation d) noexcept;
/// The representation named `name` (as to_string writes it); none for another name.
[[nodiscard]] std::optional<JointRepresentation> find_joint_representation(std::string_view name) noexcept;
/// Every name, in declaration order (for messages and case-file validation).
[[nodiscard]] std::vector<std::string> joint_representation_names();

struct LegBeamOptions {
  fem::BeamTheory theory = fem::BeamTheory::EulerBernoulli;
  int elements_per_link = 8;
  JointRepresentation joint_springs = JointRepresentation::along_link;
  fem::Vec3 reference_point_m = fem::Vec3::Zero();  ///< where the wrench is applied (frame O)
};
/// Throws fem::InputError naming the option unless elements_per_link is in [1, 10000].
void validate(const LegBeamOptions& o);

/// What each element of the model is, for post-processing.
struct LegFeModel {
  fem::Model model;
  fem::NodeId reference_node = -1;
  std::vector<std::string> part_names;  ///< part id -> name (the Gmsh physical group names)
  std::vector<int> beam_part;           ///< part id of each beam element
  std::vector<int> spring_part;         ///< part id of each spring element
  std::vector<int> solid_part;          ///< part id of each solid element (solid links only)
  std::vector<int> superelement_part;   ///< part id of each superelement (reduced solid links only)
  struct Limb {
    fem::NodeId ground, slider, link_first, link_last, platform;
    std::vector<fem::NodeId> link_nodes;  ///< B_i to S_i, in order
  };
  std::array<Limb, 3> limbs{};
  /// What the joint springs are: along_link and all_coupled, springs of Ksp and Krp;
  /// bonded_solids and contact_tangent_solids, the joint solids' matrices
  /// (LegFeProperties::s_joint_matrix, r_joint_matrix).
  JointRepresentation joints = JointRepresentation::along_link;
  /// Rigid-body segments to draw (reference node to each platform S node), with their part.
  std::vector<std::array<fem::NodeId, 2>> rigid_segments;
  int rigid_part = -1;
};

/// The actuator, joints and platform of limb `limb` (0-based) around the link's end nodes
/// `link_first` (6 DOFs, at B) and `link_last` (6 DOFs, at S), as described above; shared by
/// the beam and the solid models. Records the limb's nodes, parts and rigid segment in `leg`
/// (the reference node must exist). Returns the link's part id.
int add_limb_around_link(LegFeModel& leg, const geometry::LimbFrame& f, int limb, const LegFeProperties& props,
                         JointRepresentation joint_springs, fem::NodeId link_first, fem::NodeId link_last);

/// Builds the beam model of the leg at `state`. Opens its own Gmsh session (none may be
/// active). Throws mesh::GmshError or fem::InputError naming the part and the values.
[[nodiscard]] LegFeModel build_leg_beam_model(const geometry::LegState& state, const LegFeProperties& properties,
                                              const LegBeamOptions& options);

/// The link nodes of each limb, B_i to S_i in order (options.elements_per_link + 1 each).
using LinkNodes = std::array<std::vector<fem::Vec3>, 3>;

/// What build_leg_beam_model builds once Gmsh has meshed the links: the model around the given
/// link nodes, with the same node, element and part numbering. No Gmsh; for models that share
/// a mesh's topology (the same leg with its architecture perturbed).
[[nodiscard]] LegFeModel assemble_leg_beam_model(const geometry::LegState& state, const LegFeProperties& properties,
                                                 const LegBeamOptions& options, const LinkNodes& link_nodes);

}  // namespace pkm::mesh
