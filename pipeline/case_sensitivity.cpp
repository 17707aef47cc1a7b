#include "pipeline/case_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string>

#include "analytic/component_stiffness.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_stiffness.hpp"
#include "core/error.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "mesh/gmsh_session.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "pipeline/fe_joint_sensitivity.hpp"
#include "pipeline/fe_solid_sensitivity.hpp"
#include "pipeline/joint_solids.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/pose_evaluation.hpp"
#include "sensitivity/analytic_derivatives.hpp"
#include "sensitivity/fe_leg_geometric_derivative.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::pipeline {

namespace {

// The case's options for `kind`, in the convention of the case's own model.
analytic::ModelOptions options_for(const casefile::CaseFile& c, analytic::ModelKind kind) {
  if (kind == c.analytic.model) return c.analytic;
  if (kind == analytic::ModelKind::consistent) return analytic::consistent_counterpart(c.analytic);
  analytic::ModelOptions o = c.analytic;  // a consistent case: the paper's readings are the defaults
  o.model = analytic::ModelKind::paper;
  return o;
}

sensitivity::ModelSensitivity analytic_model(const casefile::CaseFile& c, const geometry::LegState& state,
                                             analytic::ModelKind kind, const sensitivity::InputValues& inputs,
                                             sensitivity::PoseHold hold) {
  sensitivity::ModelSensitivity m;
  m.model = analytic::to_string(kind);
  m.method =
      "exact: closed-form derivatives of the limb springs ka and Kc, and for the architecture (a, l1, l, L, b, D0) of "
      "the joint frames by the differentiated inverse kinematics at the fixed pose q (docs/sensitivity.md)";
  m.convention = options_for(c, kind);
  const auto constants = analytic::resolve_constants(c.physical, m.convention, c.mechanism.platform_side_m);
  (void)casefile::evaluate_case_stiffness(c, constants, state);  // names the case's keys if the model fails
  const auto d = sensitivity::analytic_stiffness_derivatives(constants, c.physical, state, hold);
  m.stiffness = d.result.stiffness;
  m.dk = d.dk;
  m.responses = sensitivity::stiffness_responses(m.stiffness, m.dk, inputs);
  return m;
}

// The FE models' derivatives are given in SI only.
void require_si(const casefile::CaseFile& c) {
  if (c.analytic.units != analytic::UnitReading::si) {
    throw casefile::CaseError(
        fmt::format("{}: [analytic] units = \"{}\" is not SI; the FE model's sensitivity can "
                    "only be given in SI",
                    c.path, analytic::to_string(c.analytic.units)));
  }
}

// What the method says of the joints when they are the joint solids' matrices.
std::string joint_matrices_method(const casefile::CaseFile& c, const casefile::FeSpec& fe) {
  if (!mesh::uses_joint_matrices(fe.joint_springs)) return "";
  std::string s =
      "; the joints are the joint solids' matrices, turned with the joint frames at the pose (Ksp and Krp do not "
      "enter)";
  if (!differentiates_joint_solids(c, fe)) {
    return s +
           "; their solids' dimensions and materials are held fixed (the joint stiffness file's matrices are not "
           "differentiated)";
  }
  if (fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids) {
    return s +
           "; the joint solids' own inputs: their parts' E and nu and their dimensions by the adjoint of each "
           "contact tangent on its frozen active set, d(C^-1) = C^-1 (U^T dK U) C^-1 from its unit-load fields, "
           "a dimension's dK the shape derivative along the bonded joint's design velocity (the solids', the "
           "penalty's with the pairing held, the loaded face's coupling), the penalty eps and the stabilising "
           "springs held (numerical parameters of the contact model), in the joint-solid table";
  }
  return s +
         "; the joint solids' own inputs (their parts' E and nu, their dimensions) by the same adjoint on each joint "
         "superelement's recovered fields, d K_j = Phi^T dK Phi, in the joint-solid table";
}

sensitivity::ModelSensitivity fe_beam_model(const casefile::CaseFile& c, const geometry::LegState& state,
                                            const sensitivity::InputValues& inputs, sensitivity::PoseHold hold,
                                            bool joint_inputs) {
  require_si(c);
  sensitivity::ModelSensitivity m;
  m.model = "fe_beam";
  m.convention = c.analytic;
  casefile::FeSpec fe = c.fe;
  fe.discretisation = casefile::FeDiscretisation::beam;
  const PoseEvaluation pose = evaluate_pose(c, state, {c.analytic, {fe}});
  const FeEvaluation* ev = pose.fe.front().get();
  m.method = fmt::format(
      "the adjoint of the condensation, dK = K (U^T dK_e U) K from the six unit-load solutions: exact element "
      "derivatives for the physical inputs; for the architecture (a, l1, l, L, b, D0) with the constraints' "
      "derivative, dK U and dT U_r by central differences (h = {:g} p) of the leg rebuilt on the same mesh; {}; in "
      "the {} model's convention",
      sensitivity::kGeometricRelativeStep, casefile::describe(fe), analytic::to_string(c.analytic.model));
  m.method += joint_matrices_method(c, fe);
  auto d = fe_beam_case_derivatives(c, fe, state, *ev, pose.convention(), hold);
  m.stiffness = d.stiffness;
  m.dk = d.dk;
  m.responses = sensitivity::stiffness_responses(m.stiffness, m.dk, inputs);
  if (joint_inputs) m.joint_inputs = fe_joint_input_sensitivities(c, fe, *ev, m.stiffness, m.responses);
  sensitivity::attach_joint_derivatives(m.responses, m.joint_inputs);
  return m;
}

// The reduced solid leg: its links' superelements from the store, the adjoint with each body's
// material and shape derivatives condensed once, the architecture on the leg rebuilt at p -/+ h.
sensitivity::ModelSensitivity fe_solid_reduced_model(const casefile::CaseFile& c, const geometry::LegState& state,
                                                     const sensitivity::InputValues& inputs, sensitivity::PoseHold hold,
                                                     bool joint_inputs) {
  require_si(c);
  sensitivity::ModelSensitivity m;
  m.model = "fe_solid_reduced";
  m.convention = c.analytic;
  casefile::FeSpec fe = c.fe;
  fe.discretisation = casefile::FeDiscretisation::solid_reduced;
  const PoseEvaluation pose = evaluate_pose(c, state, {c.analytic, {fe}});
  const FeEvaluation& ev = *pose.fe.front();
  m.method = fmt::format("{}; {}; in the {} model's convention", fe_solid_reduced_method(fe.solid.coupling),
                         casefile::describe(fe), analytic::to_string(c.analytic.model));
  m.method += joint_matrices_method(c, fe);
  const auto d = fe_solid_reduced_case_derivatives(c, fe, state, ev, pose.convention(), hold);
  m.stiffness = d.stiffness;
  m.dk = d.dk;
  m.responses = sensitivity::stiffness_responses(m.stiffness, m.dk, inputs);
  if (joint_inputs) m.joint_inputs = fe_joint_input_sensitivities(c, fe, ev, m.stiffness, m.responses);
  sensitivity::attach_joint_derivatives(m.responses, m.joint_inputs);
  return m;
}

// The reduced solid leg's responses at a sample whose spread changes its link bodies: the leg of
// the sample's bodies condensed for their stiffness only (pipeline/sampled_link_bodies.hpp), in
// the convention of the sample's own analytic model, without derivatives.
std::vector<sensitivity::Response> reduced_sample_responses(const casefile::CaseFile& sample,
                                                            const geometry::LegState& state) {
  casefile::FeSpec fe = sample.fe;
  fe.discretisation = casefile::FeDiscretisation::solid_reduced;
  const PoseEvaluation pose = evaluate_pose(sample, state, {sample.analytic, {}});
  const auto ev = evaluate_fe(sample, fe, state, pose.convention(), nullptr, LinkBodies::stiffness_only);
  std::array<core::Matrix6, sensitivity::kInputCount> none;
  for (auto& d : none) d.setZero();
  return sensitivity::stiffness_responses(ev->stiffness, none, case_inputs(sample));
}

}  // namespace

casefile::CaseFile case_with_inputs(casefile::CaseFile c, const sensitivity::InputValues& v) {
  c.physical = v.physical;
  c.fe.poisson_ratio = v.poisson_ratio;
  c.mechanism = v.mechanism;
  return c;
}

sensitivity::InputValues case_inputs(const casefile::CaseFile& c) {
  sensitivity::InputValues v;
  v.physical = c.physical;
  v.poisson_ratio = c.fe.poisson_ratio;
  v.mechanism = c.mechanism;
  return v;
}

casefile::CaseFile case_at_centres(const casefile::CaseFile& c, const sensitivity::UncertaintySpec& spec) {
  casefile::CaseFile x = case_with_inputs(c, sensitivity::centred(case_inputs(c), spec));
  for (const auto& u : spec.inputs) {
    if (u.is_joint())
      sensitivity::set_joint_solid_input(x.joints.spherical, x.joints.revolute, static_cast<std::size_t>(u.joint),
                                         u.centre());
  }
  return x;
}

bool is_sample_failure(const core::Error& e) {
  if (e.kind() == core::ErrorKind::numerical || e.kind() == core::ErrorKind::pose) return true;
  return e.kind() == core::ErrorKind::input && dynamic_cast<const mesh::GmshError*>(&e) != nullptr;
}

std::optional<casefile::CaseFile> case_of_sample(const casefile::CaseFile& c, const sensitivity::InputSample& v,
                                                 std::optional<mesh::JointRepresentation> joints) {
  casefile::CaseFile x = case_with_inputs(c, v.inputs);
  for (const auto& [index, value] : v.joint_values)
    sensitivity::set_joint_solid_input(x.joints.spherical, x.joints.revolute, index, value);
  if (!joints) return x;
  try {
    return case_with_joint_matrices(x, *joints, sampled_joint_matrices(x, *joints));
  } catch (const core::Error& e) {
    if (!is_sample_failure(e)) throw;
    return std::nullopt;
  }
}

std::vector<sensitivity::ModelSensitivity> case_sensitivity(const casefile::CaseFile& c,
                                                            const geometry::LegState& state,
                                                            const SensitivityModels& which) {
  const auto inputs = case_inputs(c);
  std::vector<sensitivity::ModelSensitivity> out;
  if (which.paper) out.push_back(analytic_model(c, state, analytic::ModelKind::paper, inputs, which.hold));
  if (which.consistent) out.push_back(analytic_model(c, state, analytic::ModelKind::consistent, inputs, which.hold));
  if (which.fe_beam) out.push_back(fe_beam_model(c, state, inputs, which.hold, which.joint_inputs));
  if (which.fe_solid_reduced) out.push_back(fe_solid_reduced_model(c, state, inputs, which.hold, which.joint_inputs));
  return out;
}

std::vector<sensitivity::ModelUncertainty> case_uncertainty(const casefile::CaseFile& c,
                                                            const geometry::LegState& state,
                                                            const SensitivityModels& which,
                                                            const sensitivity::UncertaintySpec& spec,
                                                            std::ostream* log) {
  const auto centre = sensitivity::centred(case_inputs(c), spec);
  const casefile::CaseFile at_centre = case_at_centres(c, spec);
  const bool joint_spread = sensitivity::spreads_joint_solids(spec);
  std::vector<sensitivity::ModelUncertainty> out;
  // The architecture may be uncertain: each set of inputs solves the pose again, at the same q
  // or at the same strokes (forward kinematics from q).
  const auto state_of = [&state, &which](const casefile::CaseFile& x) {
    if (which.hold == sensitivity::PoseHold::strokes) {
      return geometry::forward_kinematics(x.mechanism, state.coordinates.configuration, state.strokes_m(),
                                          state.coordinates)
          .state;
    }
    return geometry::inverse_kinematics(x.mechanism, state.coordinates);
  };
  for (const auto& m : case_sensitivity(at_centre, state_of(at_centre), which)) {
    sensitivity::ModelUncertainty u;
    u.model = m.model;
    u.bands = sensitivity::first_order_bands(m.responses, spec);
    // The reduced solid leg's samples reuse its superelements unless an uncertain input changes
    // its link bodies; a leg whose joints are the joint solids, under a spread of their inputs,
    // forms its joints anew for each sample. Such a leg condenses solids for every sample: it
    // draws the first spec.solid_monte_carlo_samples of the samples.
    const bool reduced = m.model == "fe_solid_reduced";
    const bool link_spread = reduced && sensitivity::spreads_link_bodies(spec);
    const bool forms_joints = joint_spread && !m.joint_inputs.empty();
    const bool condenses = link_spread || forms_joints;
    sensitivity::UncertaintySpec drawn = spec;
    if (condenses) drawn.monte_carlo_samples = std::min(spec.monte_carlo_samples, spec.solid_monte_carlo_samples);
    // And a model no uncertain input enters would draw the same model at every sample.
    if (drawn.monte_carlo_samples <= 0 || !sensitivity::spread_moves(m.responses, spec)) {
      out.push_back(std::move(u));
      continue;
    }
    const SensitivityModels only{
        m.model == "paper", m.model == "consistent", m.model == "fe_beam", which.hold, reduced, false};
    int done = 0;
    // A sample that condenses solids takes seconds: each is reported.
    const int tenth = condenses ? 1 : std::max(1, drawn.monte_carlo_samples / 10);
    const std::optional<mesh::JointRepresentation> sampled_joints =
        forms_joints ? std::optional(c.fe.joint_springs) : std::nullopt;
    const int failed = sensitivity::add_monte_carlo(u.bands, drawn, centre, [&](const sensitivity::InputSample& v) {
      const std::optional<casefile::CaseFile> sample = case_of_sample(at_centre, v, sampled_joints);
      std::vector<sensitivity::Response> r;
      try {
        if (sample && link_spread)
          r = reduced_sample_responses(*sample, state_of(*sample));
        else if (sample)
          r = case_sensitivity(*sample, state_of(*sample), only).at(0).responses;
      } catch (const core::Error& e) {
        if (!condenses || !is_sample_failure(e)) throw;  // a solid of the sample that cannot be formed
      }
      if (log != nullptr && (only.fe_beam || only.fe_solid_reduced) && ++done % tenth == 0) {
        *log << fmt::format("sensitivity: Monte Carlo of {}: {} of {} samples{}\n", m.model, done,
                            drawn.monte_carlo_samples,
                            link_spread    ? " (each condensing its link bodies anew)"
                            : forms_joints ? " (each forming its joints anew)"
                                           : "")
             << std::flush;
      }
      return r;
    });
    u.drawn_samples = drawn.monte_carlo_samples;
    u.failed_samples = failed;
    if (failed > 0 && log != nullptr) {
      *log << fmt::format("sensitivity: Monte Carlo of {}: {} of {} samples failed and are left out\n", m.model, failed,
                          drawn.monte_carlo_samples);
    }
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace pkm::pipeline
