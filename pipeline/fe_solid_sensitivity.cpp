#include "pipeline/fe_solid_sensitivity.hpp"

#include <fmt/format.h>

#include <memory>

#include "analytic/jacobians.hpp"
#include "core/error.hpp"
#include "mesh/leg_reduced_model.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/fe_architecture_derivatives.hpp"
#include "sensitivity/fe_leg_geometric_derivative.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"

namespace pkm::pipeline {

namespace {

// The evaluated leg's body for a limb as the moved leg places it: the same matrix in its body
// frame, its far end where the link's new length puts it. The rest of the change of S with the
// length is the lengthening term's (sensitivity::FeSolidReducedDerivatives), so the difference of two such placements
// is that of the placement alone. Only what placing and assembling need is kept.
std::shared_ptr<const fem::Superelement> placed_as(const fem::Superelement& body, double length_m) {
  auto s = std::make_shared<fem::Superelement>();
  s->name = body.name;
  s->boundary_positions = {fem::Vec3::Zero(), fem::Vec3(length_m, 0.0, 0.0)};
  s->boundary_num_dofs = body.boundary_num_dofs;
  s->stiffness = body.stiffness;
  s->free = body.free;
  return s;
}

}  // namespace

FeLegDerivatives fe_solid_reduced_case_derivatives(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                                   const geometry::LegState& state, const FeEvaluation& ev,
                                                   const analytic::StiffnessMatrix& convention,
                                                   sensitivity::PoseHold hold) {
  const sensitivity::InputValues inputs = case_inputs(c);
  const mesh::FaceCoupling faces = fe.solid.coupling;
  auto d = sensitivity::fe_solid_reduced_stiffness_derivatives(ev.leg, ev.unit_loads, ev.condensation, inputs, faces);
  const mesh::LegFeProperties props = leg_properties(c, fe);
  const auto& bodies = ev.leg.model.superelements();
  if (bodies.size() != ev.leg.limbs.size() || d.lengthening.size() != bodies.size()) {
    throw core::Error(core::ErrorKind::internal,
                      fmt::format("FE sensitivity: a reduced solid leg of {} superelements for {} limbs", bodies.size(),
                                  ev.leg.limbs.size()));
  }
  differentiate_architecture(
      inputs, state, convention.reference, hold,
      [&](const ArchitectureChange& change) {
        // The leg at p + s with the evaluated bodies (limb i's is superelement i) placed at the
        // moved joints.
        const auto model_at = [&](double s) {
          const auto moved = moved_state(inputs, state, change, s);
          const auto reference = analytic::reference_point_position(moved, convention.reference);
          return mesh::build_leg_reduced_model(moved, props, solid_options(fe, reference),
                                               [&](std::size_t limb, const mesh::LinkBody& body) {
                                                 return placed_as(*bodies.at(limb).body, body.length_m);
                                               });
        };
        core::Matrix6 dk = sensitivity::fe_leg_geometric_derivative(*ev.analysis, ev.unit_loads,
                                                                    ev.condensation.stiffness, change.p, model_at);
        for (std::size_t i = 0; i < bodies.size(); ++i) dk += change.tangent.limbs[i].link_length_m * d.lengthening[i];
        return dk;
      },
      d.dk);
  return in_case_convention(c, ev.stiffness, d.dk, convention);
}

std::string fe_solid_reduced_method(mesh::FaceCoupling faces) {
  return fmt::format(
      "the adjoint of the condensation, dK = K (U^T dK_e U) K from the six unit-load solutions: the springs' exact "
      "derivatives, and each superelement's dS/dE, dS/dnu (Phi^T dK Phi on its static modes), dS/dD and dS/dd (the "
      "shape derivative along the radial map of its mesh onto the new tube, with the {}) and dS/dL (the shape "
      "derivative along the axial map of its mesh), condensed once per body; the architecture with the superelements, "
      "joints and springs moved on the leg rebuilt at p -/+ h (central differences of the element matrices and the "
      "constraints)",
      faces == mesh::FaceCoupling::rigid ? "rigid faces' coupling forces"
                                         : "distributing faces' lever arms and polar tensor moving with the section");
}

}  // namespace pkm::pipeline
