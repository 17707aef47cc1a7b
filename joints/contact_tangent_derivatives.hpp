#pragma once
// The contact tangent of a joint (joints/contact_tangent.hpp) with its derivatives with respect
// to the joint solid's inputs (sensitivity::joint_solid_inputs): the matrix and derivatives the
// legs with `contact_tangent_solids` joints take, as the bonded joints' come from
// sensitivity/joint_solid_derivatives.hpp.
//
//   a part's E or nu: exact on the frozen active set, the penalty and the stabilising springs
//                     held (FrozenSetTangent::material_derivatives); the R clevis's constants
//                     are those of both lugs, the sum of the two parts' derivatives;
//   a dimension:      the shape derivative along the bonded joint's design velocity of that
//                     dimension (sensitivity::joint_design_velocity; the interface copies move
//                     with their originals), on the frozen active set with the pairing (each
//                     slave node's master sub-triangle and the branch of its closest point)
//                     and the penalty eps held (FrozenSetTangent::shape_derivatives). eps =
//                     factor E_min / h follows the shortest slave edge h, a min() with no
//                     derivative where edges tie: like the stabilising springs, a numerical
//                     parameter of the contact model, held. The dimensions the bonded joint
//                     does not differentiate (the tilted S housing's rims) stay NaN.
#include <vector>

#include "core/matrix6.hpp"
#include "joints/contact_tangent.hpp"
#include "mesh/joint_superelement.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::joints {

struct ContactTangentInputDerivatives {
  JointContactTangent tangent;                       ///< with part_material_derivatives
  std::vector<sensitivity::JointSolidInput> inputs;  ///< joint_solid_inputs(body)
  std::vector<core::Matrix6> dk;  ///< d stiffness / dp per input, joint frame, per SI unit (NaN: not differentiated)
};

/// `options` asking for what contact_tangent_input_derivatives needs: the material derivatives
/// and the design velocity of each differentiated dimension of `body` on its mesh `joint`.
[[nodiscard]] ContactTangentOptions with_input_derivatives(const mesh::JointBody& body, const mesh::JointMesh& joint,
                                                           ContactTangentOptions options);

/// The derivatives of `tangent`, the contact tangent of `body`'s joint meshed as `joint`
/// (mesh::mesh_spherical_joint or mesh_revolute_joint of the body's options) formed with
/// with_input_derivatives(body, joint, ...). Throws core::Error (internal) when the tangent has
/// not those derivatives or the mesh's parts are not the body's.
[[nodiscard]] ContactTangentInputDerivatives contact_tangent_input_derivatives(const mesh::JointBody& body,
                                                                               const mesh::JointMesh& joint,
                                                                               JointContactTangent tangent);

}  // namespace pkm::joints
