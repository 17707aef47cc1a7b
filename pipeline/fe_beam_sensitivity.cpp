#include "pipeline/fe_beam_sensitivity.hpp"

#include <fmt/format.h>

#include "analytic/jacobians.hpp"
#include "core/assert.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/inverse_kinematics_tangent.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "sensitivity/fe_beam_derivatives.hpp"
#include "sensitivity/fe_beam_geometric_derivative.hpp"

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

// Whether the architecture change moves anything the FE leg holds: a joint, a link length, the
// reference point. D0, the other configuration's link and (about o1 or O) b move nothing.
bool moves_the_leg(const geometry::LegStateTangent& t, analytic::ReferencePoint reference) {
  for (const auto& df : t.limbs) {
    if (!df.s_joint_centre.isZero(0.0) || df.link_length_m != 0.0) return true;
  }
  switch (reference) {
    case analytic::ReferencePoint::origin:
      return false;
    case analytic::ReferencePoint::platform_centre:
      return !t.platform_centre.isZero(0.0);
    case analytic::ReferencePoint::end_link_tip:
      return !t.end_link_tip.isZero(0.0);
  }
  return true;
}

// d/da of H K H (H = diag(I, s I)) for a change of a alone: (ds/s) (E K + K E), E = diag(0, I).
core::Matrix6 homogenisation_derivative(const core::Matrix6& k_homogenised, analytic::Homogenisation h, double a) {
  const double rate = h == analytic::Homogenisation::divide     ? -1.0 / a
                      : h == analytic::Homogenisation::multiply ? 1.0 / a
                                                                : 0.0;
  core::Matrix6 e = core::Matrix6::Zero();
  e.bottomRightCorner<3, 3>().setIdentity();
  return rate * (e * k_homogenised + k_homogenised * e);
}

}  // namespace

FeLegDerivatives fe_beam_case_derivatives(const casefile::CaseFile& c, const casefile::FeSpec& fe,
                                          const geometry::LegState& state, const FeEvaluation& ev,
                                          const analytic::StiffnessMatrix& convention, sensitivity::PoseHold hold) {
  using sensitivity::Input;
  const sensitivity::InputValues inputs = case_inputs(c);
  auto d = sensitivity::fe_beam_stiffness_derivatives(ev.leg, ev.unit_loads, ev.condensation, inputs);
  // The leg's properties as evaluated: the joint solids' matrices (cached since the evaluation)
  // turn with the joint frames at the moved pose as they do in the evaluated leg.
  const mesh::LegFeProperties props = leg_properties(c, fe);
  const auto along = link_node_parameters(ev.leg, state);
  for (int k = sensitivity::index(sensitivity::kFirstGeometricInput); k < sensitivity::kInputCount; ++k) {
    const auto input = static_cast<Input>(k);
    auto& dk = d.dk[static_cast<std::size_t>(k)];
    const auto dp = sensitivity::geometric_direction(input);
    const std::array<double, 3> dq = hold == sensitivity::PoseHold::strokes
                                         ? geometry::fixed_stroke_pose_change(state, dp)
                                         : std::array<double, 3>{};
    const auto tangent = geometry::inverse_kinematics_tangent(state, dp, dq);
    if (!moves_the_leg(tangent, convention.reference)) {
      dk.setZero();
      continue;
    }
    const double p = sensitivity::value(inputs, input);
    // The leg with the input at p + s (and q at q + s dq), meshed as the evaluated one: each
    // link node keeps its place t along the link.
    const auto model_at = [&](double s) {
      sensitivity::InputValues v = inputs;
      sensitivity::set_value(v, input, p + s);
      geometry::PoseCoordinates q = state.coordinates;
      for (std::size_t j = 0; j < 3; ++j) q.q[j] += s * dq[j];
      const auto moved = geometry::inverse_kinematics(v.mechanism, q);
      mesh::LinkNodes nodes;
      for (std::size_t i = 0; i < 3; ++i) {
        const auto& f = moved.limbs[i];
        for (const double t : along[i])
          nodes[i].push_back(f.r_joint_centre + t * (f.s_joint_centre - f.r_joint_centre));
      }
      const auto reference = analytic::reference_point_position(moved, convention.reference);
      return mesh::assemble_leg_beam_model(moved, props, beam_options(fe, reference), nodes);
    };
    dk = sensitivity::fe_beam_geometric_derivative(*ev.analysis, ev.unit_loads, ev.condensation.stiffness, p, model_at);
  }
  FeLegDerivatives out;
  const double a = convention.characteristic_length_m;
  PKM_ASSERT(analytic::same_convention(ev.stiffness, convention), "the FE leg was evaluated in another convention");
  out.stiffness = ev.stiffness;
  for (std::size_t k = 0; k < out.dk.size(); ++k) {
    out.dk[k] = analytic::homogenise(d.dk[k], convention.homogenisation, a);
  }
  if (!(c.analytic.characteristic_length_m > 0.0)) {
    out.dk[static_cast<std::size_t>(sensitivity::index(Input::platform_side))] +=
        homogenisation_derivative(out.stiffness.k, convention.homogenisation, a);
  }
  return out;
}

}  // namespace pkm::pipeline
