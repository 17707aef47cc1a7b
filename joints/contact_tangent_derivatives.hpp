#pragma once
// The contact tangent of a joint (joints/contact_tangent.hpp) with its derivatives with respect
// to the joint solid's inputs (sensitivity::joint_solid_inputs): the matrix and derivatives the
// legs with `contact_tangent_solids` joints take, as the bonded joints' come from
// sensitivity/joint_solid_derivatives.hpp.
//
//   a part's E or nu: exact on the frozen active set, the penalty and the stabilising springs
//                     held (FrozenSetTangent::material_derivatives); the R clevis's constants
//                     are those of both lugs, the sum of the two parts' derivatives;
//   a dimension:      not differentiated (NaN, JointSolidInput::differentiated false). The
//                     contact's pairing moves with the mesh: the gaps, the normals and the
//                     master faces' projection points, and the penalty through h, the shortest
//                     slave edge (a min(), with no derivative where two edges tie). The shape
//                     derivative of those terms is not formed.
#include <vector>

#include "core/matrix6.hpp"
#include "joints/contact_tangent.hpp"
#include "mesh/joint_superelement.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::joints {

struct ContactTangentInputDerivatives {
  JointContactTangent tangent;                       ///< with part_material_derivatives
  std::vector<sensitivity::JointSolidInput> inputs;  ///< joint_solid_inputs(body); the dimensions not differentiated
  std::vector<core::Matrix6> dk;  ///< d stiffness / dp per input, joint frame, per SI unit (NaN: not differentiated)
};

/// The derivatives of `tangent`, the contact tangent of `body`'s joint meshed as `joint`
/// (mesh::mesh_spherical_joint or mesh_revolute_joint of the body's options) formed with
/// ContactTangentOptions::with_material_derivatives. Throws core::Error (internal) when the
/// tangent has no material derivatives or the mesh's parts are not the body's.
[[nodiscard]] ContactTangentInputDerivatives contact_tangent_input_derivatives(const mesh::JointBody& body,
                                                                               const mesh::JointMesh& joint,
                                                                               JointContactTangent tangent);

}  // namespace pkm::joints
