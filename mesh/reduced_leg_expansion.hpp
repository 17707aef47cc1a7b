#pragma once
// The reduced solid leg (mesh/leg_reduced_model.hpp) drawn as the full solid leg: every
// superelement's body (its solids and nodes, kept with the superelement) placed where its
// instance is, its boundary nodes identified with the instance's nodes, and the interior
// displacements recovered from the boundary ones (fem::recover_interior, rotated into and out of
// the body frame). For post-processing (VTK with stress and von Mises); the expanded model is
// drawn, not solved.
#include <Eigen/Core>

#include "fem/model.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::mesh {

struct ExpandedLeg {
  LegFeModel leg;                 ///< the reduced leg plus every body's nodes and solids
  Eigen::MatrixXd displacements;  ///< its full DOFs x load cases
};

/// `displacements`: full DOFs (of `dofs`, the reduced leg's map) x load cases. The reduced
/// leg's nodes keep their ids and DOFs; each body's other nodes and its solids are appended
/// (solid part = the link's part). Throws fem::InputError if a superelement carries no
/// interior model or the sizes disagree.
[[nodiscard]] ExpandedLeg expand_reduced_leg(const LegFeModel& reduced, const fem::DofMap& dofs,
                                             const Eigen::MatrixXd& displacements);

}  // namespace pkm::mesh
