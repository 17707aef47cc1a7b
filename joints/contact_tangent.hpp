#pragma once
// The S and R joints' contact tangent stiffness in their constrained directions, at a stated
// preload: the matrix the leg's `contact_tangent_solids` joints take (the counterpart of the
// bonded joint superelement's matrix, mesh/joint_superelement.hpp; same frame, same zero rows
// and columns at the freedoms).
//
// Contact is one-sided, so the tangent belongs to a load state. The models and the preload:
//   S joint: the frictionless ball-in-socket model (joint_contact.hpp), reference rotations
//            held (the ball's spin), preloaded by F along the link: compression pushes the stud
//            into its socket (-z in the joint frame, the stud being at +z), tension pulls it
//            against the socket's rim (+z). Tangent over ux, uy, uz.
//   R joint: one contact model with two interfaces (joint_contact.hpp,
//            make_revolute_bore_and_thrust_model): the pin in the eye bore, and the eye's side
//            face on the +y lug face, the axial play taken up (the -y face would give the mirror
//            image P K P, P = diag(1, -1, 1, -1, 1, -1): the entries odd in y with the other
//            sign). Preloaded by F along the link (compression: the eye pushed towards the
//            clevis, -z; tension +z) and F along +y, which presses the eye on that face;
//            reference ry (the spin about the frictionless pin) held. The bore carries ux, uz,
//            the thrust face uy, both the tilts rx, rz: tangent over ux, uy, uz, rx, rz with all
//            their couplings (the slide along the pin couples with the tilt about x, as in the
//            bonded matrix).
//
// The tangent at the preload with the active set frozen: the contact problem is piecewise
// linear (penalty, fixed pairing and normals), so on the preload's active set S the
// reference's response to a load increment is exactly linear: each column of the tangent
// compliance is (u(F d + delta e_i) - u(F d)) / delta on the reference's free DOFs, the
// increment solved from S and accepted only when the solution's active set is S (else delta is
// divided by 10, up to four times; moments are delta x 10 mm; a set that changes under every increment has nodes at the
// edge of contact and no tangent: refused). The models' weak stabilising spring (k I on the
// reference translations, joint_contact.hpp; and k (10 mm)^2 on the free tilts, which a
// clearance leaves unheld too) is subtracted from the inverted compliance exactly.
//
// Limits: those of the contact models (small sliding, no friction, penalty, one relative
// angle); the S joint's held rotations guide its loaded face (a moment-free release, as the
// bonded matrix has, is singular for a frictionless ball); the tangent holds for load
// increments that keep the active set (small next to the preload).
#include <string>
#include <vector>

#include "core/matrix6.hpp"
#include "joints/joint_contact.hpp"
#include "mesh/joint_models.hpp"
#include "mesh/joint_names.hpp"

namespace pkm::joints {

struct ContactTangentOptions {
  double preload_n = 250.0;                           ///< F, > 0 and finite
  mesh::LinkLoad link = mesh::LinkLoad::compression;  ///< the link's axial force at the preload
  JointContactOptions contact;
  bool with_fields = false;  ///< keep each part's unit-load increment fields (FrozenSetTangent::fields)
};

/// The tangent of one contact model at the preload F d, with the active set frozen, over the
/// reference DOFs not in `held_reference` (in increasing order), N/m, N/rad, N m/rad, the
/// stabilising spring removed.
struct FrozenSetTangent {
  Eigen::MatrixXd stiffness;
  std::vector<int> dofs;
  fem::Vec3 preload_direction = fem::Vec3::Zero();
  std::size_t active_nodes = 0, paired_nodes = 0;
  double increment_fraction = 0.0;  ///< delta / F of the accepted increments
  /// max |C_ik - C_ki| / sqrt(C_ii C_kk) of the tangent compliance before it is symmetrised
  /// (reciprocity on the kept set: the solves' rounding; above 1e-6 refused)
  double asymmetry = 0.0;
  double seconds = 0.0;
  /// When asked for: per DOF of `dofs`, the solid's response to a unit load increment there (1 N,
  /// or 1 N m for a rotation) on the frozen set: displacement_m per N, von_mises_pa of the
  /// incremental stress and contact_pressure_pa of the pressure increment, per unit load; gap_m,
  /// active and paired those of the preload's state. load_n = 1, direction the DOF's axis.
  std::vector<JointContactFields> fields;
};
/// Throws fem::ContactError when the contact does not carry the preload (no node in contact, or
/// the stabilising spring carrying half of it or more) or no increment keeps the set,
/// fem::FemError when the compliance is not symmetric or the tangent, without the springs, not
/// positive definite, std::invalid_argument for a bad preload (not > 0 and finite).
[[nodiscard]] FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, const fem::Vec3& preload_direction,
                                                  double preload_n, fem::DofMask held_reference,
                                                  const JointContactOptions& options, bool with_fields = false);
/// The same for a prepared contact model (its layout's held_reference held), e.g. the R joint's
/// bore and thrust face together; the preload F d may have any direction the model carries.
[[nodiscard]] FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, JointContactModel model,
                                                  const fem::Vec3& preload_direction, double preload_n,
                                                  const JointContactOptions& options, bool with_fields = false);

struct JointContactTangent {
  mesh::JointType type = mesh::JointType::spherical;
  /// Joint frame (S: stud axis z; R: pin y, link z), zero rows and columns at the freedoms
  /// (S the rotations, R ry).
  core::Matrix6 stiffness = core::Matrix6::Zero();
  std::vector<FrozenSetTangent> parts;  ///< S: the ball in its socket; R: the bore and thrust face model
  /// One line: the preload and the models, for reports.
  std::string preload;
};
/// The joint's contact tangent (see the header comment). Throws as frozen_set_tangent, and
/// std::invalid_argument when the mesh is not of `type`.
[[nodiscard]] JointContactTangent joint_contact_tangent(const mesh::JointMesh& joint, mesh::JointType type,
                                                        const ContactTangentOptions& options);

}  // namespace pkm::joints
