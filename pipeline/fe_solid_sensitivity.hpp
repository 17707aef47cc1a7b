#pragma once
// The reduced solid leg's derivatives for the physical inputs of a case, in the case's
// convention: the adjoint of its condensation with each superelement's material and (rigid
// faces) tube-section derivatives condensed once per body (sensitivity/fe_solid_derivatives.hpp).
// The architecture, and D and d with distributing faces, are not differentiated: NaN.
#include <string>

#include "analytic/stiffness_matrix.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace pkm::pipeline {

/// K and dK/dp of the reduced solid leg `ev`, which evaluate_fe built and solved for the case
/// `c` with the FE options `fe` at the reference point of `convention`, homogenised as
/// `convention` says.
[[nodiscard]] FeLegDerivatives fe_solid_reduced_case_derivatives(const casefile::CaseFile& c,
                                                                 const casefile::FeSpec& fe, const FeEvaluation& ev,
                                                                 const analytic::StiffnessMatrix& convention);

/// How the reduced solid leg's derivatives are obtained with link faces coupled by `faces`, in
/// words, naming what they leave out.
[[nodiscard]] std::string fe_solid_reduced_method(mesh::FaceCoupling faces);

}  // namespace pkm::pipeline
