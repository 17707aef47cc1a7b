#include "pipeline/fe_beam_sensitivity.hpp"

#include <fmt/format.h>

#include "analytic/jacobians.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/fe_architecture_derivatives.hpp"
#include "sensitivity/fe_beam_derivatives.hpp"
#include "sensitivity/fe_leg_geometric_derivative.hpp"

namespace pkm::pipeline {

namespace {

// The position of each link node along its link, t = (x - B).k / l in [0, 1].
std::array<std::vector<double>, 3> link_node_parameters(const mesh::LegFeModel& leg, const geometry::LegState& s) {
  std::array<std::vector<double>, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = s.limbs[i];
    for (const fem::NodeId n : leg.limbs[i].link_nodes) {
      out[i].push_back((leg.model.node(n).position - f.r_joint_centre).dot(f.link_axis) / f.link_length_m);
    }
  }
  return out;
}

}  // namespace

FeLegDerivatives fe_beam_case_derivatives(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                          const geometry::LegState& state, const FeEvaluation& ev,
                                          const analytic::StiffnessMatrix& convention, sensitivity::PoseHold hold) {
  const sensitivity::InputValues inputs = case_inputs(c);
  auto d = sensitivity::fe_beam_stiffness_derivatives(ev.leg, ev.unit_loads, ev.condensation, inputs);
  // The leg's properties as evaluated: the joint solids' matrices (cached since the evaluation)
  // turn with the joint frames at the moved pose as they do in the evaluated leg.
  const mesh::LegFeProperties props = leg_properties(c, fe);
  const auto along = link_node_parameters(ev.leg, state);
  differentiate_architecture(
      inputs, state, convention.reference, hold,
      [&](const ArchitectureChange& change) {
        // The leg with the input at p + s (and q at q + s dq), meshed as the evaluated one: each
        // link node keeps its place t along the link.
        const auto model_at = [&](double s) {
          const auto moved = moved_state(inputs, state, change, s);
          mesh::LinkNodes nodes;
          for (std::size_t i = 0; i < 3; ++i) {
            const auto& f = moved.limbs[i];
            for (const double t : along[i])
              nodes[i].push_back(f.r_joint_centre + t * (f.s_joint_centre - f.r_joint_centre));
          }
          const auto reference = analytic::reference_point_position(moved, convention.reference);
          return mesh::assemble_leg_beam_model(moved, props, beam_options(fe, reference), nodes);
        };
        return sensitivity::fe_leg_geometric_derivative(*ev.analysis, ev.unit_loads, ev.condensation.stiffness,
                                                        change.p, model_at);
      },
      d.dk);
  return in_case_convention(c, ev.stiffness, d.dk, convention);
}

}  // namespace pkm::pipeline
