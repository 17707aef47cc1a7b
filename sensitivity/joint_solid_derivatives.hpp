#pragma once
// Derivatives of a joint solid's matrix with respect to the joint model's own inputs: the
// parts' materials and the dimensions (docs/sensitivity.md, "Joint solids"). The matrix is the
// one the legs with `bonded_solids` joints take (mesh/joint_superelement.hpp): the joint
// superelement's link-node block with the mount held and the joint's freedoms released,
//   K_j = K_hh - K_hf K_ff^-1 K_fh   (h: the constrained directions, f: the freedoms),
// in the joint frame. It is the minimum of the solid's energy over everything but the link
// node's constrained directions, so along the static modes Phi (the solid's fields for a unit
// motion of each constrained direction, the freedoms at their released values, the mount held;
// recovered from the superelement) the derivative is dK_j = Phi^T dK Phi, exact:
//   - a part's E or nu: that part's solids (fem::solid_material_derivatives);
//   - a dimension: the shape derivative along a design velocity V that carries the joint's mesh
//     onto the joint of the changed dimension with the same topology
//     (condensed_shape_derivative, with the loaded face's rigid coupling to the link
//     node; the mount is held in Phi, so its face adds no term).
// The design velocities (joint frame; rho the distance from the axis named, each map continuous,
// every face of the model kept on its moved face):
//   R pin diameter:        rho about y: the pin scaled radially (V = rho/(2 r_p) e_rho), the
//                          eye and lugs graded to rest at min(r_e, r_l);
//   R eye / lug thickness, axial gap: y piecewise linear, the stations +-t_e/2, +-(t_e/2 + g),
//                          +-(t_e/2 + g + t_l); what lies beyond the changed span shifts;
//   R arm length:          the eye beyond z = r_e stretched along z to the loaded face;
//   R lug height:          the lugs beyond r_l from the pin stretched along their axis;
//   R eye (lug) outer diameter: in the eye (lug) only, w = (rho - r_p)/(r_e - r_p) clamped to
//                          [0, 1]; on the round side V = w rho/(2 r_e) e_rho, on the arm's
//                          (the lug's post) side V = w x/(2 r_e) e_x: the round face grows
//                          radially, the flat sides move by 1/2, the bore stays;
//   S stud length:         the neck beyond the ball (z > sqrt(r_b^2 - r_n^2)) stretched along z;
//   S housing diameter:    the housing beyond rho = r_b from its axis graded radially;
//   S housing depth:       the housing below z = -r_b stretched along its axis;
//   S ball diameter, neck diameter, housing top: fields that move the spheres and the neck's
//                          cylinder normally and slide the rims where two faces meet (the
//                          socket's at the top face, the neck's where it leaves the ball) along
//                          both (joint_solid_derivatives.cpp); for the housing along the stud
//                          (housing_tilt_rad = 0) with its top above the ball's centre
//                          (housing_top_m > 0), else not differentiated (NaN).
// Checks (tests/sensitivity/joint_solid_sensitivity_test.cpp): each derivative is the central
// difference of the joint condensed on its mesh morphed by +-h V; each V changes the parts'
// volumes at the exact geometry's rate; all the dimensions together are Euler's scaling.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/matrix6.hpp"
#include "fem/static_analysis.hpp"
#include "fem/superelement.hpp"
#include "mesh/joint_models.hpp"
#include "mesh/joint_superelement.hpp"
#include "mesh/leg_beam_model.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::sensitivity {

/// The inputs of the body's joint model, in the [joints] section's order: the parts' E and nu,
/// then the dimensions.
[[nodiscard]] std::vector<JointSolidInput> joint_solid_inputs(const mesh::JointBody& body);

/// d K_j / dp for each input of joint_solid_inputs(body) (joint frame, per SI unit, symmetric;
/// NaN where not differentiated), K_j = mesh::joint_stiffness_matrix(*joint, body.type), with
/// `joint` the body's superelement (condense_joint_mesh of its mesh). Condensed once per
/// superelement and kept while it lives. Throws core::Error (internal) when the superelement's
/// parts' materials are not the body's or it has no node on the body's loaded face (the checks
/// of its identity; its geometry is not compared otherwise), fem::FemError when its freedoms'
/// stiffness is not positive definite.
[[nodiscard]] std::shared_ptr<const std::vector<core::Matrix6>> joint_matrix_derivatives(
    const std::shared_ptr<const fem::Superelement>& joint, const mesh::JointBody& body);

/// dK_ref/dp of an FE leg whose joints are the joint solids' matrices, for each d K_j/dp of
/// `dkj` (the joint `type`'s, joint frame): the adjoint of the condensation, K_ref (U^T dK/dp U)
/// K_ref, over the leg's three joints of that type, with `unit_loads` the six unit wrenches at
/// the reference node solved on `leg` and `condensed` their stiffness (physical, frame O).
[[nodiscard]] std::vector<core::Matrix6> leg_joint_solid_derivatives(const mesh::LegFeModel& leg,
                                                                     const fem::StaticSolution& unit_loads,
                                                                     const fem::Condensation& condensed,
                                                                     mesh::JointType type,
                                                                     std::span<const core::Matrix6> dkj);

/// The design velocity of the dimension input `key` (a key of joint_solid_inputs(body) that is
/// a differentiated dimension) at nodes at `positions` (joint frame) belonging to the parts
/// `node_parts` (bit i: part i of mesh::JointMesh::part_names; 0 for a node of no part, which
/// stays). Throws core::Error (internal) for another key.
[[nodiscard]] std::vector<fem::Vec3> joint_design_velocity(const mesh::JointBody& body, std::string_view key,
                                                           std::span<const fem::Vec3> positions,
                                                           std::span<const std::uint32_t> node_parts);

/// The same at the nodes of the joint's mesh, each node of the parts of the elements it belongs
/// to (mesh::JointMesh::element_part).
[[nodiscard]] std::vector<fem::Vec3> joint_mesh_design_velocity(const mesh::JointBody& body, std::string_view key,
                                                                const mesh::JointMesh& joint);

}  // namespace pkm::sensitivity
