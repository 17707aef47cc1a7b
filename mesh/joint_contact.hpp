#pragma once
// The spherical joint with a frictionless unilateral contact interface instead of the bonded
// one (fem/contact.hpp): the ball and the socket meshed conformingly as before, then the
// housing's elements given their own copies of the interface nodes, so that the two parts
// touch without sharing nodes. Slave surface: the ball's cap (part 0, the stud); master:
// the socket (part 1, the housing). A clearance opens every initial gap by the same amount
// (a ball smaller than the socket by 2 c in diameter).
//
// Loading: a force F d at the joint centre's reference node (RBE2 to the stud's loaded face),
// housing mounting face held, and the reference node's rotations held. The rotations must be
// held: a frictionless ball in a spherical socket is free to spin about its centre (the
// bonded model is not). Its normal contact forces pass through the centre, so the held
// rotations carry (almost) no moment; the bonded comparison uses the same boundary
// conditions: k_bonded = 1 / (d^T K_tt^-1 d) with K_tt the translational block of the
// condensed stiffness (rotations held), which is >= the contact stiffness (contact only
// relaxes the bonded interface: unilateral, no tangential tie, penalty compliance).
//
// Limits: those of fem/contact.hpp (small sliding, fixed pairing and normals, no friction,
// penalty). The revolute joint is not done: its pin is a free body in contact (it needs its
// axial sliding and spin held), see docs/joints.md.
#include <vector>

#include "fem/contact.hpp"
#include "mesh/joint_models.hpp"

namespace pkm::mesh {

struct JointContactModel {
  JointModel joint;  ///< mesh_nodes: the part-0 (and non-interface) model node of each mesh node
  std::vector<fem::NodeId> duplicate_of_interface;  ///< housing-side copy of each joint.interface_nodes[i]
  std::vector<fem::SurfaceFace> slave_faces;        ///< the ball's cap
  std::vector<fem::SurfaceFace> master_faces;       ///< the socket
};
/// Throws std::invalid_argument unless the joint has exactly the parts "stud", "housing".
JointContactModel make_spherical_contact_model(const JointMesh& joint);

struct ContactLoadStep {
  double load_n = 0.0;
  double deflection_m = 0.0;     ///< d . u of the reference node
  double secant_n_per_m = 0.0;   ///< load / deflection
  double tangent_n_per_m = 0.0;  ///< (load - previous load) / (deflection - previous); the first step: secant
  int iterations = 0;            ///< active-set iterations (linear solves)
  std::size_t active_nodes = 0;
  std::size_t paired_nodes = 0;
  double normal_force_n = 0.0;  ///< sum of p A over the active nodes
  double max_penetration_m = 0.0;
};

struct JointContactOptions {
  double clearance_m = 0.0;
  double penalty_factor = 100.0;  ///< eps = factor * E_min / interface_element_size
  double penetration_tolerance_m = 1e-7;
  int max_iterations = 40;
};

/// The load-deflection curve along the unit direction d at the loads (N, increasing; the
/// first is the preload), one contact solve per load. Throws fem::ContactError when a load
/// cannot be carried (e.g. pulled out of an open socket).
std::vector<ContactLoadStep> spherical_contact_load_deflection(const JointMesh& joint, const fem::Vec3& direction,
                                                               const std::vector<double>& loads_n,
                                                               const JointContactOptions& options);

/// The bonded stiffness along d with the same boundary conditions (reference rotations held).
double bonded_stiffness_rotations_held(const JointMesh& joint, const fem::Vec3& direction);

}  // namespace pkm::mesh
