#pragma once
// The reduced solid leg's derivatives for every input of a case, in the case's convention: the
// adjoint of its condensation with each superelement's material, section and length derivatives
// condensed once per body (sensitivity/fe_solid_derivatives.hpp), and for the architecture the
// superelements moved and turned with the leg rebuilt at p -/+ h
// (sensitivity/fe_leg_geometric_derivative.hpp).
#include <string>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace pkm::pipeline {

/// K and dK/dp of the reduced solid leg `ev`, which evaluate_fe built and solved for the case
/// `c` with the FE options `fe` at `state` (solved from c.mechanism), the wrench at the reference
/// point of `convention`; homogenised as `convention` says (with the derivative of the
/// homogenisation's a where a is the platform side); the architecture's at fixed q or at fixed
/// strokes (`hold`).
[[nodiscard]] FeLegDerivatives fe_solid_reduced_case_derivatives(
    const casefile::CaseFile& c, const casefile::FeSpec& fe, const geometry::LegState& state, const FeEvaluation& ev,
    const analytic::StiffnessMatrix& convention, sensitivity::PoseHold hold = sensitivity::PoseHold::coordinates);

/// How the reduced solid leg's derivatives are obtained with link faces coupled by `faces`, in
/// words.
[[nodiscard]] std::string fe_solid_reduced_method(mesh::FaceCoupling faces);

}  // namespace pkm::pipeline
