#pragma once
// The case's joint solids for the leg's `bonded_solids` joints (and, below, the contact tangents
// of `contact_tangent_solids`): the [joints] S and R solids
// (level 0: the [joints.mesh] sizes) condensed into joint superelements once per process and
// folder (pipeline/superelement_store.hpp), and their stiffness in the constrained directions
// (mesh/joint_superelement.hpp); or, with [fe] joint_matrices = "joint_stiffness_file", the
// matrices of the case's joint stiffness file (the finest level `pkmfem joints` ran), no
// superelement built.
#include <memory>
#include <string>

#include "analytic/component_stiffness.hpp"
#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/superelement.hpp"
#include "joints/contact_tangent.hpp"
#include "mesh/joint_superelement.hpp"
#include "mesh/leg_beam_model.hpp"
#include "pipeline/joint_matrix_cache.hpp"

namespace pkm::pipeline {

struct JointSolids {
  std::shared_ptr<const fem::Superelement> s_joint, r_joint;  ///< null when read from the file
  core::Matrix6 s_matrix = core::Matrix6::Zero();             ///< S joint frame: stud axis z
  core::Matrix6 r_matrix = core::Matrix6::Zero();             ///< R joint frame: pin y, link z
  core::Matrix6 s_compliance = core::Matrix6::Zero();         ///< mesh::joint_compliance of s_matrix
  core::Matrix6 r_compliance = core::Matrix6::Zero();
  /// Along the link, a force through the centre with no moment (what `pkmfem joints` extracts
  /// as Ksp axial and Krp radial along the link): 1/C_S(z, z) and 1/C_R(z, z).
  [[nodiscard]] double s_along_link_n_per_m() const { return 1.0 / s_compliance(2, 2); }
  [[nodiscard]] double r_along_link_n_per_m() const { return 1.0 / r_compliance(2, 2); }
};

/// The case's [joints] solid of `type` at refinement level `level` (0: the [joints.mesh] sizes).
[[nodiscard]] mesh::JointBody case_joint_body(const casefile::CaseFile& c, mesh::JointType type, int level);

/// Builds (or reads from the cache) the case's two joint superelements. Throws what meshing and
/// condensing throw.
[[nodiscard]] JointSolids case_joint_solids(const casefile::CaseFile& c);

/// What the case's contact tangents are computed from: the [joints] S and R bodies at the
/// [joints.contact] level, the tangent's options, and the key that names them all (the
/// tangents' cache key, pipeline/joint_matrix_cache.hpp).
struct ContactTangentSetup {
  mesh::JointBody s, r;
  joints::ContactTangentOptions options;
  std::string key;
};
[[nodiscard]] ContactTangentSetup contact_tangent_setup(const casefile::CaseFile& c);

/// The contact tangent of the setup's `type` joint on its mesh `joint`, computed with `options`
/// (the setup's, or with derivatives asked for); a contact that does not carry the preload or
/// gives no tangent throws casefile::CaseError naming the case's keys and values.
[[nodiscard]] joints::JointContactTangent case_contact_tangent(const casefile::CaseFile& c,
                                                               const ContactTangentSetup& setup,
                                                               const mesh::JointMesh& joint, mesh::JointType type,
                                                               const joints::ContactTangentOptions& options);

/// The case's joints for the leg's `contact_tangent_solids`: the [joints] S and R solids meshed
/// at the [joints.contact] level, their frictionless contact tangents (joints/contact_tangent.hpp)
/// at [joints.contact] preload_n along the link in [fe] joint_contact_link_load (the R thrust
/// face closed at the same load), with [joints.contact] clearance_um and penalty_factor. Computed
/// once for each set of these inputs (a few contact solves per joint at the default meshes) and
/// kept in memory and in the superelement folder (pipeline/joint_matrix_cache.hpp); no
/// superelement. Throws what meshing throws, and casefile::CaseError naming the keys when the
/// contact does not carry the preload or gives no tangent.
[[nodiscard]] JointSolids case_contact_tangent_solids(const casefile::CaseFile& c);

/// The case's joints for a representation that uses joint matrices (mesh::uses_joint_matrices):
/// case_joint_solids or case_contact_tangent_solids.
[[nodiscard]] JointSolids case_joint_solids(const casefile::CaseFile& c, mesh::JointRepresentation representation);

/// The consistent model in the case's [analytic] convention fed with the joint solids: Ksp and
/// Krp their along-link values, and Kc in series with their compliance across the limb plane
/// (analytic::ConstraintJointCompliance: S and R along s2, the R joint's tilt about s2 x k and
/// its force-tilt coupling; the joint frames' x of S and y of R are s2, the R joint's x is
/// s2 x k). What the scalar model leaves out: the other couplings of the joint matrices.
/// Throws casefile::CaseError when [analytic] units is not si (the joint compliances are SI).
[[nodiscard]] analytic::ModelConstants consistent_with_joint_solids(const casefile::CaseFile& c,
                                                                    const JointSolids& joints);

/// The joint matrices of `representation` (one that uses joint matrices) from the case's [joints],
/// what a Monte Carlo sample of the joint solids' inputs needs: the contact tangents as
/// case_contact_tangent_solids gives them; the bonded joints condensed at level 0 for their 6 x 6
/// only, their superelements not kept (a sample's would fill the memory and the superelement
/// folder), the pair kept in memory and the folder (pipeline/joint_matrix_cache.hpp). A sample's
/// joints are formed once for all the poses that draw it. Throws what meshing and condensing
/// throw.
[[nodiscard]] JointMatrixPair sampled_joint_matrices(const casefile::CaseFile& c,
                                                     mesh::JointRepresentation representation);

/// The case with its joints given as the matrices `m` of `representation`, as a joint stiffness
/// file's [matrices] or [contact_tangents] give them ([fe] joint_matrices = "joint_stiffness_file"):
/// the leg takes them as they are, and does not differentiate its joint solids.
[[nodiscard]] casefile::CaseFile case_with_joint_matrices(casefile::CaseFile c,
                                                          mesh::JointRepresentation representation,
                                                          const JointMatrixPair& m);

/// Puts the case's joint matrices of `representation` into `props` (one that uses joint matrices).
void set_joint_solids(const casefile::CaseFile& c, mesh::JointRepresentation representation,
                      mesh::LegFeProperties& props);

}  // namespace pkm::pipeline
