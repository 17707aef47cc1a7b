#include "pipeline/fe_solid_sensitivity.hpp"

#include <fmt/format.h>

#include "core/assert.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"

namespace pkm::pipeline {

FeLegDerivatives fe_solid_reduced_case_derivatives(const casefile::CaseFile& c, const FeEvaluation& ev,
                                                   const analytic::StiffnessMatrix& convention) {
  PKM_ASSERT(analytic::same_convention(ev.stiffness, convention), "the FE leg was evaluated in another convention");
  const auto d =
      sensitivity::fe_solid_reduced_stiffness_derivatives(ev.leg, ev.unit_loads, ev.condensation, case_inputs(c));
  FeLegDerivatives out;
  out.stiffness = ev.stiffness;
  for (std::size_t k = 0; k < out.dk.size(); ++k)
    out.dk[k] = analytic::homogenise(d.dk[k], convention.homogenisation, convention.characteristic_length_m);
  return out;
}

std::string fe_solid_reduced_method() {
  std::string skipped;
  for (const auto& i : sensitivity::input_table()) {
    if (!sensitivity::solid_leg_differentiates(i.input))
      skipped += (skipped.empty() ? "" : ", ") + std::string(i.symbol);
  }
  return fmt::format(
      "the adjoint of the condensation, dK = K (U^T dK_e U) K from the six unit-load solutions: the springs' exact "
      "derivatives, and each superelement's dS/dE and dS/dnu (Phi^T dK Phi on its static modes, condensed once per "
      "body); not differentiated (they move the mesh: a shape derivative): {}",
      skipped);
}

}  // namespace pkm::pipeline
