#pragma once
// A joint superelement (mesh/joint_superelement.hpp) drawn as its solid under unit loads, for
// ParaView: the mount node held, a unit load at the link node in the joint frame (forces of
// 1 N along x, y and z; for the R joint also moments of 1 N m about x and z, its tilts; none
// about a freedom), no load on any other DOF of the link node, so a force is applied through
// the joint centre with no moment, as `pkmfem joints` loads the joint. The link node's
// displacements u = K_ll^-1 f (K_ll the superelement's link block, the mount node anchoring it)
// give the interior by fem::recover_interior; the drawn model is the joint's solids with the two
// centre nodes (mesh/reduced_leg_expansion.hpp), written by postproc::write_leg_vtu.
#include <memory>
#include <string>
#include <vector>

#include "fem/superelement.hpp"
#include "mesh/joint_superelement.hpp"
#include "mesh/reduced_leg_expansion.hpp"

namespace pkm::mesh {

struct DrawnJoint {
  ExpandedLeg drawn;                    ///< nodes 0 and 1 the mount and link nodes, then the joint's solid nodes
  std::vector<std::string> case_names;  ///< "Fx", "Fy", "Fz" (and for R "Mx", "Mz")
};

/// Throws fem::InputError when the superelement carries no interior model or is not a joint's
/// {mount, link} pair of 6-DOF nodes, fem::FemError when its link block is not positive definite.
[[nodiscard]] DrawnJoint draw_joint_unit_loads(std::shared_ptr<const fem::Superelement> joint, JointType type);

}  // namespace pkm::mesh
