#pragma once
// Derivatives of the FE beam leg's condensed stiffness with respect to the physical inputs,
// by the adjoint of the condensation (docs/sensitivity.md, "FE beam model").
//
// The condensed compliance at the reference node is C = U_R, with U (full DOFs x 6) the
// displacements under the six unit wrenches there, K_r U_r = T^T F and U = T U_r (T the
// constraint elimination, independent of the inputs). Differentiating K_r U_r = T^T F and
// using the symmetry of K_r:
//   dC/dp = -U^T (dK/dp) U,   dK_ref/dp = -K_ref (dC/dp) K_ref = K_ref (U^T dK/dp U) K_ref,
// summed element by element (U_e^T dK_e/dp U_e): no factorization and no solve beyond the six
// unit loads already solved. The element derivatives are exact: the springs are linear in their
// stiffness (Ksp at S, Krp at R, the drive 1/C with C = mu_c ds p / (2 Ksm); joints given as the
// joint solids' matrices, bonded_solids and contact_tangent_solids, depend on none of these inputs; their
// solids' own inputs: sensitivity/joint_solid_derivatives.hpp); the beams through
// fem::beam_local_stiffness_derivative with E, G = E / (2 (1 + nu)) and the tube section
// (fem::circular_tube_derivative: A, I, J and Cowper's shear area). Printed A and Iz are not
// used by the FE model: their derivatives are exactly zero. The architecture (a, l1, l, L, b, D0)
// moves the nodes and the constraints, which this function leaves to
// fe_leg_geometric_derivative.hpp: its entries here are NaN.
#include <array>

#include "core/matrix6.hpp"
#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

struct FeStiffnessDerivatives {
  core::Matrix6 k;                            ///< physical, about the reference node, frame O
  std::array<core::Matrix6, kInputCount> dk;  ///< dK/dp, the same convention, per SI unit of p (NaN: the architecture)
};

/// The derivatives of `condensed` (the stiffness at leg.reference_node, from `unit_loads`,
/// the six unit wrenches there solved on the model `leg`) for a leg built from `inputs`.
/// Throws core::Error (internal) for a model part it cannot differentiate (a solid or
/// superelement, or a spring of no known part).
[[nodiscard]] FeStiffnessDerivatives fe_beam_stiffness_derivatives(const mesh::LegFeModel& leg,
                                                                   const fem::StaticSolution& unit_loads,
                                                                   const fem::Condensation& condensed,
                                                                   const InputValues& inputs);

}  // namespace pkm::sensitivity
