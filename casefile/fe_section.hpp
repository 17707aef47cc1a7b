#pragma once
// The [fe] section of a case file: how the leg's finite-element model is built.
#include <string>
#include <vector>

#include "fem/beam3d.hpp"
#include "mesh/joint_names.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/leg_solid_model.hpp"

namespace pkm::casefile {

/// beam: links as Timoshenko/Euler-Bernoulli beams; solid: links as meshed tubes, remeshed and
/// solved per pose; solid_reduced: the same tube bodies condensed once into superelements
/// (mesh/leg_reduced_model.hpp), exactly the solid leg's stiffness at beam cost.
enum class FeDiscretisation { beam, solid, solid_reduced };
[[nodiscard]] const char* to_string(FeDiscretisation d) noexcept;
[[nodiscard]] const char* to_string(fem::BeamTheory t) noexcept;
/// Every beam theory's name, in declaration order.
[[nodiscard]] std::vector<std::string> beam_theory_names();

/// The FE model of a case. Every key of [fe] is optional:
///   discretisation = "beam" | "solid" | "solid_reduced"    (beam)
///   beam_theory = "euler_bernoulli" | "timoshenko"         (timoshenko)
///   elements_per_link = 1..10000                           (8)
///   joint_springs = "along_link" | "all_coupled" | "bonded_solids" | "contact_tangent_solids"
///                                                          (along_link, the paper's assumption;
///                                                          bonded_solids: the [joints] solids'
///                                                          full stiffness, joint_superelement.hpp;
///                                                          contact_tangent_solids: their
///                                                          frictionless contact tangents,
///                                                          joints/contact_tangent.hpp)
///   joint_contact_link_load = "compression" | "tension"   (compression; the contact tangents'
///                                                          preload along the link: [joints.contact]
///                                                          preload_n, clearance_um, penalty_factor
///                                                          and level are theirs too)
///   joint_matrices = "joints_section" | "joint_stiffness_file"
///                                                          (joints_section; see JointMatrixSource)
///   poisson_ratio = (-1, 0.5)                              (0.3; the paper gives none)
/// and, for discretisation = "solid" or "solid_reduced":
///   solid_element = "tet10" | "hex20"                      (tet10)
///   element_size_mm = (0.05, 50]                           (1.5; tet10 target edge length)
///   hex_radial_divisions, hex_circumferential_divisions    (2, 16; hex20 sweep)
///   hex_axial_element_length_mm                            (2.0; hex20 axial layer length)
///   face_coupling = "rigid" | "distributing"               (rigid; tube end faces to joint nodes)
/// Where the joints' matrices come from: the case's [joints] S and R solids (bonded_solids:
/// condensed at level 0, its [joints.mesh] sizes; contact_tangent_solids: their contact tangents
/// at [joints.contact] level and preload_n), or the case's [physical] joint_stiffness_file
/// (bonded_solids: its [matrices], version 4 on, the finest level `pkmfem joints` ran;
/// contact_tangent_solids: its [contact_tangents] of joint_contact_link_load, version 5 on, at
/// the file's preload and contact level).
enum class JointMatrixSource { joints_section, joint_stiffness_file };
[[nodiscard]] const char* to_string(JointMatrixSource s) noexcept;

struct FeSpec {
  FeDiscretisation discretisation = FeDiscretisation::beam;
  fem::BeamTheory beam_theory = fem::BeamTheory::Timoshenko;
  int elements_per_link = 8;
  mesh::JointRepresentation joint_springs = mesh::JointRepresentation::along_link;
  JointMatrixSource joint_matrices = JointMatrixSource::joints_section;
  mesh::LinkLoad joint_contact_link_load = mesh::LinkLoad::compression;
  double poisson_ratio = 0.3;
  mesh::LegSolidOptions solid;  ///< reference point and joint springs are set per evaluation
};

/// One line naming the FE model as run: beam (theory, elements per link) or solid (element,
/// mesh sizes in mm, face coupling), joint springs and Poisson ratio.
[[nodiscard]] std::string describe(const FeSpec& fe);

[[nodiscard]] fem::BeamTheory parse_beam_theory(const std::string& s);
[[nodiscard]] FeDiscretisation parse_discretisation(const std::string& s);
[[nodiscard]] mesh::JointRepresentation parse_joint_springs(const std::string& s);

}  // namespace pkm::casefile
