#include "pipeline/fe_solid_sensitivity.hpp"

#include <fmt/format.h>

#include "core/assert.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"

namespace pkm::pipeline {

FeLegDerivatives fe_solid_reduced_case_derivatives(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                                   const FeEvaluation& ev,
                                                   const analytic::StiffnessMatrix& convention) {
  PKM_ASSERT(analytic::same_convention(ev.stiffness, convention), "the FE leg was evaluated in another convention");
  const auto d = sensitivity::fe_solid_reduced_stiffness_derivatives(ev.leg, ev.unit_loads, ev.condensation,
                                                                     case_inputs(c), fe.solid.coupling);
  FeLegDerivatives out;
  out.stiffness = ev.stiffness;
  for (std::size_t k = 0; k < out.dk.size(); ++k)
    out.dk[k] = analytic::homogenise(d.dk[k], convention.homogenisation, convention.characteristic_length_m);
  return out;
}

std::string fe_solid_reduced_method(mesh::FaceCoupling faces) {
  std::string skipped;
  for (const auto& i : sensitivity::input_table()) {
    if (!sensitivity::solid_leg_differentiates(i.input, faces))
      skipped += (skipped.empty() ? "" : ", ") + std::string(i.symbol);
  }
  return fmt::format(
      "the adjoint of the condensation, dK = K (U^T dK_e U) K from the six unit-load solutions: the springs' exact "
      "derivatives, and each superelement's dS/dE and dS/dnu (Phi^T dK Phi on its static modes){}, condensed once per "
      "body; not differentiated ({}): {}",
      faces == mesh::FaceCoupling::rigid
          ? " and dS/dD, dS/dd (the shape derivative along the radial map of its mesh onto the new tube, with the "
            "rigid faces' coupling forces)"
          : "",
      faces == mesh::FaceCoupling::rigid ? "they move and lengthen the links"
                                         : "they move the links, or the distributing faces' weights",
      skipped);
}

}  // namespace pkm::pipeline
