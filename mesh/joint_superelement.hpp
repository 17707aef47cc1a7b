#pragma once
// The S and R joints as superelements, for the assembled leg: each joint solid
// (mesh/joint_models.hpp, bonded interface) is condensed onto two 6-DOF nodes at the joint
// centre, the mount-side part (its mounting face rigidly coupled to the node `mount`) and the
// link-side part (its loaded face rigidly coupled to the node `link`). The superelement is free
// (no supports: six rigid modes) and its boundary is {mount, link}, so its anchor is the mount
// node and the link node's block is K_c = C^-1, C the link node's 6x6 compliance with the
// mounting face held: the compliance `pkmfem joints` extracts Ksp and Krp from.
//
// Joint frame (the solid's own axes, joint_models.hpp): S joint stud axis z, the stud (link
// side) at +z; R joint pin axis y, link along +z. DOF order ux uy uz rx ry rz, about the centre.
//
// The joint's freedoms are released from K_c by static condensation with zero load on them
// (K_rr - K_rf K_ff^-1 K_fr, f the freedoms): S the three rotations, R the rotation about the
// pin (ry). What remains is the joint's stiffness in its constrained directions: S a 3x3
// translational block (= C_tt^-1), R the translations and the two tilts rx, rz with their
// couplings (= C_cc^-1 over c = {ux, uy, uz, rx, rz}), zero rows and columns at the freedoms.
// A force through the centre (no moment) then sees exactly the extraction's compliance, so
// 1/(d^T C_tt d) with C = (K_cc)^-1 is the extracted Ksp or Krp along d. What differs from the
// extraction is the leg's use: the extraction keeps one number per direction under a pure
// force, the leg the whole matrix; a link bending out of its limb's plane loads the R joint with
// a force along s2 and a moment about s2 x k, which the extraction never applies.
//
// Limits: one relative angle (the stud along the housing axis, the eye's arm along the lugs);
// bonded, so no play; the joint's stubs (the stud's neck, the eye's arm) overlap the link that
// the leg models from the joint centre, so their compliance is counted twice (the stubs are
// 12 mm of a stiffer section against a 260-357 mm tube).
#include <string>

#include "core/matrix6.hpp"
#include "fem/superelement.hpp"
#include "fem/types.hpp"
#include "mesh/joint_models.hpp"
#include "mesh/joint_names.hpp"

namespace pkm::mesh {

/// Everything a joint superelement depends on: the joint and its solid model's options (the
/// options of the other type are not used).
struct JointBody {
  JointType type = JointType::spherical;
  SphericalJointOptions spherical;
  RevoluteJointOptions revolute;
};

/// The canonical text of every input of the body (geometry, materials, mesh, Gmsh version,
/// superelement format): the on-disk cache's key.
[[nodiscard]] std::string identity(const JointBody& body);
/// "S joint, tet10 1.5 / 0.6 mm, bonded" for messages.
[[nodiscard]] std::string describe(const JointBody& body);

/// Boundary node order of a joint superelement.
inline constexpr int kJointMountNode = 0;
inline constexpr int kJointLinkNode = 1;

/// Condenses the meshed joint onto {mount, link} (bonded interface). Throws fem errors.
[[nodiscard]] fem::Superelement condense_joint_mesh(const JointMesh& joint, const std::string& name,
                                                    fem::SuperelementReport* report = nullptr);
/// Meshes the body with Gmsh and condenses it. Throws GmshError or fem errors.
[[nodiscard]] fem::Superelement condense_joint_body(const JointBody& body, fem::SuperelementReport* report = nullptr);

/// The joint's freedoms in its frame: S rx ry rz, R ry.
[[nodiscard]] fem::DofMask joint_freedoms(JointType type) noexcept;

/// The joint's stiffness in its constrained directions (joint frame, N/m, N/rad, N m/rad): the
/// link node's block of the superelement with the freedoms released, symmetric, zero at the
/// freedoms. Throws fem::FemError when the block is not positive definite.
[[nodiscard]] core::Matrix6 joint_stiffness_matrix(const fem::Superelement& joint, JointType type);

/// The joint's compliance under loads on its constrained directions (joint frame; the freedoms
/// free, their rows and columns zero): the inverse of the matrix's constrained block. The same
/// inverse maps a compliance C (e.g. the bonded extraction's, mounting face held) to the
/// joint's stiffness matrix, C_cc^-1.
[[nodiscard]] core::Matrix6 joint_compliance(const core::Matrix6& stiffness, JointType type);

/// The joint frame in the leg (columns: the joint's x, y, z in frame O) from the limb's unit
/// link axis k (B to S) and R axis s2: R joint y = s2, z = k (the eye's arm points to S); S
/// joint z = -k (the stud points back along the link to B), x = s2.
[[nodiscard]] fem::Mat3 joint_frame_in_leg(JointType type, const fem::Vec3& link_axis, const fem::Vec3& r_axis);

}  // namespace pkm::mesh
