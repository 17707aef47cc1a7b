#pragma once
// The case's joint solids for the leg's `bonded_solids` joints: the [joints] S and R solids
// (level 0: the [joints.mesh] sizes) condensed into joint superelements once per process and
// folder (pipeline/superelement_store.hpp), and their stiffness in the constrained directions
// (mesh/joint_superelement.hpp).
#include <memory>

#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/superelement.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::pipeline {

struct JointSolids {
  std::shared_ptr<const fem::Superelement> s_joint, r_joint;
  core::Matrix6 s_matrix = core::Matrix6::Zero();  ///< S joint frame: stud axis z
  core::Matrix6 r_matrix = core::Matrix6::Zero();  ///< R joint frame: pin y, link z
};

/// Builds (or reads from the cache) the case's two joint superelements. Throws what meshing and
/// condensing throw.
[[nodiscard]] JointSolids case_joint_solids(const casefile::CaseFile& c);

/// Puts the case's joint matrices into `props` (for JointRepresentation::bonded_solids).
void set_joint_solids(const casefile::CaseFile& c, mesh::LegFeProperties& props);

}  // namespace pkm::pipeline
