#pragma once
// The FE beam leg's derivatives for every input of a case, in the case's convention: the
// physical inputs by the adjoint of the condensation (sensitivity/fe_beam_derivatives.hpp), the
// architecture by the adjoint with the constraints' derivative on models rebuilt at p -/+ h on
// the same mesh topology (sensitivity/fe_leg_geometric_derivative.hpp).
#include <array>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "sensitivity/inputs.hpp"

namespace pkm::pipeline {

/// An FE leg's K in a convention with its derivatives for every input (NaN: an input its method
/// does not differentiate).
struct FeLegDerivatives {
  analytic::StiffnessMatrix stiffness;                     ///< K, homogenised as the convention says
  std::array<core::Matrix6, sensitivity::kInputCount> dk;  ///< dK/dp in the same convention
};

/// K and dK/dp for every input of the beam leg `ev`, which evaluate_fe built and solved for the
/// case `c` with `fe` at `state` (solved from c.mechanism), the wrench at the reference point of
/// `convention`; homogenised as `convention` says, with the derivative of the homogenisation's
/// a where a is the platform side (c.analytic.characteristic_length_m = 0); the architecture's
/// at fixed q or at fixed strokes (`hold`).
[[nodiscard]] FeLegDerivatives fe_beam_case_derivatives(
    const casefile::CaseFile& c, const casefile::FeSpec& fe, const geometry::LegState& state, const FeEvaluation& ev,
    const analytic::StiffnessMatrix& convention, sensitivity::PoseHold hold = sensitivity::PoseHold::coordinates);

}  // namespace pkm::pipeline
