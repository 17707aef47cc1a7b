#pragma once
// The derivative of an FE leg's condensed stiffness with respect to the leg's architecture
// (a, l1, l, L, b), by the adjoint of the condensation with the constraints' derivative
// (docs/sensitivity.md, "FE beam model, the architecture"): the beam leg, and the reduced solid
// leg with its superelements moved and turned (the lengthening of their bodies is
// fe_solid_derivatives.hpp's).
//
// A change of the architecture moves the nodes, so it changes the element matrices K and the
// constraint elimination T (the rigid links' arms, the joints' frames along the link), but not
// the unit loads F at the reference node. With K_r = T^T K T, U_r = K_r^-1 T^T F, U = T U_r and
// the constraint forces R = F - K U (T^T R = 0), the compliance C = F^T U has
//   dC/dp = (dT U_r)^T R + R^T (dT U_r) - U^T (dK/dp) U,
// and dK_ref/dp = -K_ref (dC/dp) K_ref is summed from the fields of the six unit twists,
// W = U K_ref (W_r, and their constraint forces S = R K_ref):
//   dK_ref/dp = W^T (dK/dp) W - (dT W_r)^T S - S^T (dT W_r),
// each element's term of the size of its share of K_ref; formed as -K (dC) K instead, the
// rounding of dC would be multiplied by cond(K_ref)^2 (1e12 at the weakest poses). The six
// solutions are those already solved: no factorization and no solve. dK and dT are
// semi-analytic: central differences, element matrix by element matrix and coefficient by
// coefficient of T, between two models with the architecture at p -/+ h (`model_at`, built
// without Gmsh on the same topology). A superelement of the two models must have the same
// matrix in its body frame: its difference is that of its placement, R S R^T. Both are smooth in the node positions:
// the step h = 1e-6 |p| leaves a truncation of order (h/p)^2 and a rounding of order eps |p|/h relative to the
// derivative (checked against central differences of the whole model, rebuilt and solved, in the tests).
#include <functional>

#include "core/matrix6.hpp"
#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"

namespace pkm::sensitivity {

/// The relative step of the semi-analytic differences.
inline constexpr double kGeometricRelativeStep = 1e-6;

/// dK_ref/dp (physical, about the reference node, frame O) of the leg solved by `analysis`
/// (whose six unit-load solutions at the reference node are `unit_loads`, condensed to
/// `stiffness`), for an architecture input of value `p`: `model_at(s)` is the leg with that
/// input at p + s. Throws core::Error (internal) if a perturbed model does not share the
/// topology or the constraint structure.
[[nodiscard]] core::Matrix6 fe_leg_geometric_derivative(const fem::StaticAnalysis& analysis,
                                                        const fem::StaticSolution& unit_loads,
                                                        const core::Matrix6& stiffness, double p,
                                                        const std::function<mesh::LegFeModel(double)>& model_at);

}  // namespace pkm::sensitivity
