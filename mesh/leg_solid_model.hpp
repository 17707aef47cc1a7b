#pragma once
// The FE model of the whole leg at a pose with each link a solid 10/7 mm tube (Gmsh OCC
// cylinder minus cylinder, tet10 or a structured hex20 sweep: mesh/tube_mesher.hpp), tied
// at its end faces to 6-DOF link-end nodes at B_i and S_i by rigid (RBE2-like) or
// distributing (RBE3-like) couplings. Actuators, joints, joint springs and the rigid
// platform are those of the beam model (add_limb_around_link in leg_beam_model.hpp).
//
// The tube's end faces are the joint interfaces: a rigid coupling makes each face a rigid
// disc (it stiffens the ends slightly against the ovalling a real pin or ball allows). A
// distributing coupling spreads the joint load over the face without stiffening it: its
// reference node (the link end) is an RBE3 slave of the face and also the joint's slave,
// which fem/ solves as a multipoint constraint (fem/constraints.hpp). Since every rigid
// face motion satisfies the RBE3 equations, the rigid model's admissible set is a subset of
// the distributing one's: K_rigid - K_distributing is positive semi-definite.
#include "fem/model.hpp"
#include "mesh/leg_beam_model.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {

enum class FaceCoupling { rigid, distributing };
[[nodiscard]] const char* to_string(FaceCoupling c) noexcept;

struct LegSolidOptions {
  fem::SolidType element = fem::SolidType::Tet10;
  double element_size_m = 1.5e-3;        ///< tet10: target edge length
  int radial_divisions = 2;              ///< hex20: through the wall
  int circumferential_divisions = 16;    ///< hex20: multiple of 4
  double axial_element_length_m = 2e-3;  ///< hex20: axial layers = round(l / this)
  FaceCoupling coupling = FaceCoupling::rigid;
  JointRepresentation joint_springs = JointRepresentation::along_link;
  fem::Vec3 reference_point_m = fem::Vec3::Zero();
};
/// Throws fem::InputError naming the option unless sizes are positive, the divisions valid
/// and the element quadratic (Tet10 or Hex20).
void validate(const LegSolidOptions& o);

/// Builds the solid model of the leg at `state`. Opens Gmsh sessions (none may be active).
/// Throws mesh::GmshError or fem::InputError naming the part and the values.
[[nodiscard]] LegFeModel build_leg_solid_model(const geometry::LegState& state, const LegFeProperties& properties,
                                               const LegSolidOptions& options);

}  // namespace pkm::mesh
