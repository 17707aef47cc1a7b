#pragma once
// Exact derivatives of the analytic stiffness (paper and consistent models) with respect to
// every input, derived by hand (docs/sensitivity.md, "Analytic models"); the architecture's
// through analytic_geometric_derivative.hpp.
//
// At a fixed pose q, K = H (sum_i ka_i r_i^2 wa_i wa_i^T + kc_i wc_i wc_i^T) H, and the physical
// inputs enter only the limb springs ka_i and kc_i: the unit wrenches w, the row scales r and
// H are geometry. So dK/dp = sum_i (d ln ka_i/dp) A_i + (d ln kc_i/dp) C_i, with A_i and C_i
// the limb's actuation and constraint parts of K, and the spring log-derivatives in closed form:
//   series (Eq. 43a and the consistent k_a): ka = 1/T, T = s C + Cl + 1/Ksp + 1/Krp,
//     d ln ka/dp = -ka dT/dp, with s = k.s1 (paper, signed), |k.s1| (absolute), 0 (omitted),
//     (k.s1)^2 (consistent); C = mu_c ds p / (2 Ksm); Cl = l/(A E);
//   parallel: ka = 1/(s C) + 1/Cl + Ksp + Krp (the drive term absent when s C = 0);
//   Kc = 3 E Iz / l^3: d ln Kc = d ln E + d ln Iz;
//   exact tube: A = pi (D^2 - d^2)/4, Iz = pi (D^4 - d^4)/64; table2_rounded: A, Iz are inputs.
// The architecture (a, l1, l, L, b, D0) moves the joint frames instead; its derivatives are those
// of analytic_geometric_derivative.hpp. Inputs a model does not use (nu always; D, d with the
// rounded section; A, Iz with the exact tube; the other configuration's PR(P)S link length; b
// unless K is about the end-link tip; D0, which at a pose given by q moves only the stroke
// reading) have derivatives that are exactly zero. Derivatives are per SI unit of the input, in
// K's own convention (reference point, homogenisation) and frame O.
#include <array>

#include "analytic/stiffness_model.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

struct StiffnessDerivatives {
  analytic::StiffnessResult result;           ///< K at the pose, with its per-limb parts
  std::array<core::Matrix6, kInputCount> dk;  ///< dK/dp for each input, index(Input)
};

/// K and dK/dp at the pose `s`, for constants resolved from `physical` (resolve_constants); the
/// architecture's at fixed q or at fixed strokes (`hold`). Throws what evaluate_stiffness throws.
[[nodiscard]] StiffnessDerivatives analytic_stiffness_derivatives(const analytic::ModelConstants& c,
                                                                  const analytic::PhysicalParameters& physical,
                                                                  const geometry::LegState& s,
                                                                  PoseHold hold = PoseHold::coordinates);

}  // namespace pkm::sensitivity
