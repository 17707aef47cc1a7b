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
// compliance is the reference's motion under a unit load at one free reference DOF, solved on
// S with its nodes as bilateral springs (fem::ContactProblem::frozen_set_increment, the
// preload's factor reused). The tangent holds for increments that keep S: it is accepted when
// an increment delta = 1e-2 F of each (a moment delta x 10 mm) keeps every paired node's gap
// on its side, else delta is divided by 10, up to four times; a set that changes under every
// increment has nodes at the edge of contact and no tangent: refused. The models' weak
// stabilising spring (k I on the reference translations, joint_contact.hpp; and k (10 mm)^2 on
// the free tilts, which a clearance leaves unheld too) is subtracted from the inverted
// compliance exactly.
//
// The tangent's derivatives with respect to a part's E or nu and along design velocities (when
// asked for): on the frozen set
// the increments solve one linear system K_t u = f, K_t = K_solids(E, nu) + K_penalty + the
// springs, and the reference's compliance is C = U^T K_t U over the unit-load fields U, so
//   dC/dp = -U^T (dK_solids/dp) U,   d(C^-1)/dp = C^-1 (U^T dK_solids/dp U) C^-1,
// exact (fem::solid_material_derivatives over that part's solids), with the penalty eps and the
// stabilising springs held: they are numerical parameters of the contact model, not the
// joint's (eps = factor E_min / h follows min(E) of the parts, which has no derivative where
// the parts' moduli are equal, as the steel defaults are; the springs are removed exactly
// whatever their value). The springs lie on the kept reference DOFs, so they drop out of
// d(C^-1) - d(springs) = d(stiffness). Along a design velocity V (the mesh's nodes moving by
// s V), with Phi = U C^-1 the fields of unit reference motions, the derivative of the minimum
// energy is the Lagrangian's (sensitivity/condensed_body.hpp):
//   dS = Phi^T (K_solids' + K_penalty') Phi + the loaded face's coupling term,
// K_solids' the solids' shape derivative, K_penalty' the penalty's with the pairing and eps
// held (fem/contact/contact_shape_derivative.hpp), the coupling term from the face's nodal
// forces (K_solids + K_penalty) Phi. The mount is held in Phi and adds no term.
//
// Limits: those of the contact models (small sliding, no friction, penalty, one relative
// angle); the S joint's held rotations guide its loaded face (a moment-free release, as the
// bonded matrix has, is singular for a frictionless ball); the tangent holds for load
// increments that keep the active set (small next to the preload).
#include <array>
#include <span>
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
  /// form the derivatives with respect to the parts' materials (FrozenSetTangent::material_derivatives)
  bool with_material_derivatives = false;
  /// Design velocities, each one per node of the joint's mesh (mesh::JointMesh::mesh.nodes): the
  /// tangent's shape derivative along each (JointContactTangent::shape_derivatives).
  std::vector<std::vector<fem::Vec3>> design_velocities;
};

/// What frozen_set_tangent keeps beside the tangent.
struct FrozenSetOutputs {
  bool fields = false;                ///< FrozenSetTangent::fields
  bool material_derivatives = false;  ///< FrozenSetTangent::material_derivatives
  /// FrozenSetTangent::shape_derivatives along each (one velocity per node of the joint's mesh)
  std::span<const std::vector<fem::Vec3>> design_velocities;
};

/// d stiffness / dE and d stiffness / d nu of one solid material, over FrozenSetTangent::dofs.
struct MaterialTangentDerivative {
  Eigen::MatrixXd youngs;   ///< per Pa
  Eigen::MatrixXd poisson;  ///< per unit of nu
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
  /// When asked for: per solid material i of the contact model (the joint's part i,
  /// mesh::JointMesh::part_names), the tangent's derivatives with respect to that part's E and
  /// nu, the penalty and the springs held (see the header comment).
  std::vector<MaterialTangentDerivative> material_derivatives;
  /// When asked for: per design velocity V, d stiffness / ds when the mesh's nodes move by s V
  /// (the contact model's interface copies with their originals), the pairing, the penalty and
  /// the springs held (see the header comment).
  std::vector<Eigen::MatrixXd> shape_derivatives;
  double penalty_n_per_m3 = 0.0;  ///< the contact's eps
};
/// Throws fem::ContactError when the contact does not carry the preload (no node in contact, or
/// the stabilising spring carrying half of it or more) or no increment keeps the set,
/// fem::FemError when the compliance is not symmetric or the tangent, without the springs, not
/// positive definite, std::invalid_argument for a bad preload (not > 0 and finite).
[[nodiscard]] FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, const fem::Vec3& preload_direction,
                                                  double preload_n, fem::DofMask held_reference,
                                                  const JointContactOptions& options, FrozenSetOutputs outputs = {});
/// The same for a prepared contact model (its layout's held_reference held), e.g. the R joint's
/// bore and thrust face together; the preload F d may have any direction the model carries.
[[nodiscard]] FrozenSetTangent frozen_set_tangent(const mesh::JointMesh& joint, JointContactModel model,
                                                  const fem::Vec3& preload_direction, double preload_n,
                                                  const JointContactOptions& options, FrozenSetOutputs outputs = {});

struct JointContactTangent {
  mesh::JointType type = mesh::JointType::spherical;
  /// Joint frame (S: stud axis z; R: pin y, link z), zero rows and columns at the freedoms
  /// (S the rotations, R ry).
  core::Matrix6 stiffness = core::Matrix6::Zero();
  std::vector<FrozenSetTangent> parts;  ///< S: the ball in its socket; R: the bore and thrust face model
  /// With ContactTangentOptions::with_material_derivatives: per part of the joint's mesh
  /// (mesh::JointMesh::part_names), d stiffness / dE and d stiffness / d nu of that part alone
  /// (joint frame, per Pa and per 1, zero at the freedoms; the penalty and the springs held).
  std::vector<std::array<core::Matrix6, 2>> part_material_derivatives;
  /// Per ContactTangentOptions::design_velocities: d stiffness / ds along it (joint frame, zero
  /// at the freedoms; the pairing, the penalty and the springs held).
  std::vector<core::Matrix6> shape_derivatives;
  /// One line: the preload and the models, for reports.
  std::string preload;
};
/// The joint's contact tangent (see the header comment). Throws as frozen_set_tangent, and
/// std::invalid_argument when the mesh is not of `type`.
[[nodiscard]] JointContactTangent joint_contact_tangent(const mesh::JointMesh& joint, mesh::JointType type,
                                                        const ContactTangentOptions& options);

}  // namespace pkm::joints
