#pragma once
// Derivatives of the reduced solid leg's condensed stiffness with respect to the physical
// inputs, by the adjoint of the condensation (docs/sensitivity.md, "Solid legs"): the links as
// the superelements of their tet10 tubes (fe_solid_reduced).
//
// As for the beam leg (fe_beam_derivatives.hpp), dK_ref/dp = K_ref (U^T dK/dp U) K_ref from the
// six unit-load fields U. A superelement's stiffness is the Schur complement of its body's,
// S = K_bb - K_bi K_ii^-1 K_ib, whose derivative is dS = Phi^T dK Phi with Phi the body's
// static modes (the interior fields of unit boundary motions, recovered from what the
// superelement keeps). dS/dE and dS/d nu are condensed so once per body (and kept while the
// body lives), and each pose adds U_b^T dS U_b: the reduced leg's derivatives are the full
// solid leg's on the recovered fields, at the reduced leg's cost. Exact, no solve:
//   - E and nu: every link solid's (fem::solid_material_derivatives); the links are made of
//     the case's E and nu (checked);
//   - Ksp, Krp and the drive (Ksm, mu_c, ds, p): the springs, as for the beam leg;
//   - A and Iz (printed, not used by an FE leg): exactly zero.
// Not differentiated (NaN): the tube's D and d and the architecture (a, l1, l, L, b, D0), which
// move the solid's mesh (a shape derivative, not implemented).
#include <array>

#include "fem/static_analysis.hpp"
#include "mesh/leg_beam_model.hpp"
#include "sensitivity/fe_beam_derivatives.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::sensitivity {

/// Whether the reduced solid leg's adjoint differentiates `input` (see above).
[[nodiscard]] bool solid_leg_differentiates(Input input) noexcept;
/// solid_leg_differentiates for every input, in input order.
[[nodiscard]] std::array<bool, kInputCount> solid_leg_differentiated() noexcept;

/// The derivatives of `condensed` (the stiffness at leg.reference_node, from `unit_loads`, the
/// six unit wrenches there solved on `leg`, whose links are superelements). Throws core::Error
/// (internal) for a beam or a solid element, a spring of no known part, or a superelement body
/// whose material is not the inputs' E and nu.
[[nodiscard]] FeStiffnessDerivatives fe_solid_reduced_stiffness_derivatives(const mesh::LegFeModel& leg,
                                                                            const fem::StaticSolution& unit_loads,
                                                                            const fem::Condensation& condensed,
                                                                            const InputValues& inputs);

}  // namespace pkm::sensitivity
