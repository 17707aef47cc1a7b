#pragma once
// The exact derivative of the analytic stiffness (paper and consistent models) with respect to
// the leg's architecture at a fixed pose q (docs/sensitivity.md, "Geometric inputs").
//
// K = sum_i ca_i va_i va_i^T + kc_i vc_i vc_i^T, with va = H [k; r x k], vc = H [s2; r x s2],
// r = ls (S - P), ca = ka rs^2 (rs the row scale 1/(k.s1) of Eq. 36 or 1), and H = diag(I, h I).
// A change of the architecture moves S, k, l and the reference point P (geometry's
// inverse_kinematics_tangent), and through them:
//   dva = H [dk; dr x k + r x dk] + dH [0; r x k],  dvc = H [0; dr x s2] + dH [0; r x s2];
//   k.s1 (the drive term s C and the row scale): d(k.s1) = dk.s1;
//   Cl = ls l/(A E): dCl = Cl dl/l;  Kc = 3 E Iz/(ls l)^3: dKc = -3 Kc dl/l;
//   ka = 1/T (series, consistent: T = (k.s1)^2 C + Cl + J): dka = -ka^2 dT; parallel Eq. 43a:
//   dka = -d(sC)/(sC)^2 - dCl/Cl^2;  d(rs^2) = -2 d(k.s1)/(k.s1)^3;
//   h = 1/(ls a) (divide) or ls a (multiply): dh = -/+ h da/a when a is the platform side.
// The derivative is infinite at an actuation singularity (k.s1 = 0), where the slider's own
// derivative dD/dp diverges.
#include "analytic/stiffness_model.hpp"
#include "geometry/leg_parameters.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

/// dK/dp along the architecture change `dp` (see geometry::inverse_kinematics_tangent), for
/// the model `c` whose evaluation at `state` is `result`, at fixed q or at fixed strokes (then
/// the pose moves by geometry::fixed_stroke_pose_change).
[[nodiscard]] core::Matrix6 analytic_geometric_derivative(const analytic::ModelConstants& c,
                                                          const analytic::StiffnessResult& result,
                                                          const geometry::LegState& state,
                                                          const geometry::LegParameters& dp, PoseHold hold);

}  // namespace pkm::sensitivity
