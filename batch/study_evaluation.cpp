#include "batch/study_evaluation.hpp"

#include "batch/record_extrapolation.hpp"
#include "batch/record_sensitivity.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/extrapolated_solid.hpp"
#include "pipeline/fe_beam_sensitivity.hpp"
#include "pipeline/fe_joint_sensitivity.hpp"
#include "pipeline/fe_solid_sensitivity.hpp"
#include "pipeline/joint_solids.hpp"
#include "sensitivity/analytic_derivatives.hpp"
#include "sensitivity/fe_solid_derivatives.hpp"
#include "sensitivity/inputs.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <optional>

#include "analytic/errors.hpp"
#include "analytic/indices.hpp"
#include "analytic/stiffness_model.hpp"
#include "casefile/case_error.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "fem/error.hpp"
#include "geometry/errors.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"
#include "mesh/gmsh_session.hpp"
#include "mesh/reduced_leg_expansion.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "postproc/leg_vtk.hpp"
#include "postproc/stiffness_comparison.hpp"

namespace pkm::batch {

namespace {

using Clock = std::chrono::steady_clock;

using core::seconds_since;

// The kind (core::ErrorKind), type and message of the exception being handled (call inside
// catch (...)). An exception that is not a core::Error is of kind internal.
RecordedError current_error(const std::string& model) {
  std::string type = "unknown";
  std::string message = "non-standard exception";
  core::ErrorKind kind = core::ErrorKind::internal;
  try {
    throw;
  } catch (const core::Error& e) {
    kind = e.kind(), message = e.what();
    if (dynamic_cast<const geometry::PoseError*>(&e) != nullptr)
      type = "PoseError";
    else if (dynamic_cast<const geometry::ParameterError*>(&e) != nullptr)
      type = "ParameterError";
    else if (dynamic_cast<const analytic::StiffnessError*>(&e) != nullptr)
      type = "StiffnessError";
    else if (dynamic_cast<const analytic::OptionsError*>(&e) != nullptr)
      type = "OptionsError";
    else if (dynamic_cast<const casefile::CaseError*>(&e) != nullptr)
      type = "CaseError";
    else if (dynamic_cast<const fem::SolverError*>(&e) != nullptr)
      type = "SolverError";
    else if (dynamic_cast<const fem::FemError*>(&e) != nullptr)
      type = "FemError";
    else if (dynamic_cast<const mesh::GmshError*>(&e) != nullptr)
      type = "GmshError";
    else
      type = "Error";
  } catch (const std::exception& e) {
    type = "std::exception", message = e.what();
  } catch (...) {
  }
  return {model, kind, type, message};
}

// The convention of every matrix of a record: the case's [analytic] one at the pose, as the
// paper model states it, or the consistent model where the paper model is singular (it has no
// actuation singularity, and the same reference point and homogenisation).
analytic::StiffnessMatrix convention_at(const analytic::ModelConstants& paper,
                                        const analytic::ModelConstants& consistent, const geometry::LegState& state) {
  try {
    return analytic::evaluate_stiffness(paper, state).stiffness;
  } catch (const analytic::StiffnessError&) {
    return analytic::evaluate_stiffness(consistent, state).stiffness;
  }
}

bool is_reduced(casefile::StudyModel m) noexcept {
  return m == casefile::StudyModel::fe_solid_reduced || m == casefile::StudyModel::fe_solid_reduced_joint_solids;
}

// The derivatives of an FE model that records them (casefile::records_sensitivity): the
// reduced solid leg's physical inputs, or the beam leg's (each with its joints as `fe` has them).
pipeline::FeLegDerivatives fe_derivatives(casefile::StudyModel model, const casefile::CaseFile& c,
                                          const casefile::FeSpec& fe, const geometry::LegState& state,
                                          const pipeline::FeEvaluation& ev,
                                          const analytic::StiffnessMatrix& convention) {
  if (is_reduced(model)) return pipeline::fe_solid_reduced_case_derivatives(c, fe, state, ev, convention);
  return pipeline::fe_beam_case_derivatives(c, fe, state, ev, convention);
}

// A stiffness that is not finite cannot be stored (JSON has no inf or NaN: it would become a
// null that the store then refuses): it is the model's numerical error at this pose.
void require_finite(const core::Matrix6& k, const std::string& model) {
  if (!k.allFinite()) {
    throw core::Error(
        core::ErrorKind::numerical,
        fmt::format("{}: the stiffness at this pose is not finite (an overflow or a singular model)", model));
  }
}

// The Monte Carlo samples model `m` draws: [study] monte_carlo_samples, the first [sensitivity]
// solid_monte_carlo_samples of them for a leg that condenses solids for every sample.
int monte_carlo_count(const casefile::CaseFile& c, casefile::StudyModel m) {
  const auto samples = static_cast<int>(c.study->monte_carlo_samples);
  return condenses_per_sample(c, m) ? std::min(samples, c.uncertainty->solid_monte_carlo_samples) : samples;
}

}  // namespace

StudyEvaluator::StudyEvaluator(const casefile::CaseFile& c) : case_(c) {
  if (!c.study)
    throw casefile::CaseError(fmt::format("{}: no [study] section: a batch needs one (docs/batch.md)", c.path));
  analytic::ModelOptions po = c.analytic;
  po.model = analytic::ModelKind::paper;
  analytic::validate(po);
  const auto co = analytic::consistent_counterpart(c.analytic);
  analytic::validate(co);
  paper_options_ = po;
  consistent_options_ = co;
  paper_ = analytic::resolve_constants(c.physical, po, c.mechanism.platform_side_m);
  consistent_ = analytic::resolve_constants(c.physical, co, c.mechanism.platform_side_m);
  if (c.study->sensitivity && c.uncertainty && !c.uncertainty->inputs.empty()) {
    centre_ = pipeline::case_at_centres(c, *c.uncertainty);
    paper_centre_ = analytic::resolve_constants(centre_->physical, po, centre_->mechanism.platform_side_m);
    consistent_centre_ = analytic::resolve_constants(centre_->physical, co, centre_->mechanism.platform_side_m);
  }
  bool joint_solids = c.fe.joint_springs == mesh::JointRepresentation::bonded_solids;
  const bool contact_tangents = c.fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids;
  for (const auto m : c.study->models) {
    if (casefile::is_fe(m) && c.analytic.units != analytic::UnitReading::si) {
      throw casefile::CaseError(
          fmt::format("{}: [analytic] units = \"{}\" is not SI; the FE model ({}) can only be compared in SI", c.path,
                      analytic::to_string(c.analytic.units), to_string(m)));
    }
    if (m == casefile::StudyModel::fe_solid_reduced_extrapolated) {
      std::vector<geometry::Configuration> configurations;
      for (const auto& set : c.study->pose_sets) {
        if (std::find(configurations.begin(), configurations.end(), set.configuration) == configurations.end())
          configurations.push_back(set.configuration);
      }
      pipeline::prepare_extrapolation_levels(c, c.fe, c.study->extrapolation_ratio, configurations);
    }
    joint_solids = joint_solids || m == casefile::StudyModel::fe_beam_joint_solids ||
                   m == casefile::StudyModel::fe_solid_reduced_joint_solids;
  }
  if (c.study->monte_carlo_samples > 0 &&
      std::none_of(c.study->models.begin(), c.study->models.end(), [&c](auto m) { return draws_monte_carlo(c, m); })) {
    std::vector<std::string> reasons;
    for (const auto m : c.study->models)
      reasons.push_back(fmt::format("{}: {}", to_string(m), why_no_monte_carlo(c, m)));
    throw casefile::CaseError(
        fmt::format("{}: [study] monte_carlo_samples = {} would draw no sample ({}); drop the key, or add a model that "
                    "the spread enters and can sample (an analytic model, or a beam leg with its joints as springs, "
                    "for a spread of the case's inputs)",
                    c.path, c.study->monte_carlo_samples, fmt::join(reasons, "; ")));
  }
  // The joint superelements are built (or read) here, once: a joint that cannot be built is the
  // case's error, before any pose, not a failure recorded at every pose.
  if (joint_solids) (void)pipeline::case_joint_solids(c);
  if (contact_tangents) (void)pipeline::case_contact_tangent_solids(c);
  // The joints of the Monte Carlo's samples that form them: formed here, each once for every
  // pose (a few seconds a sample at the default joint meshes), with a line per sample. A sample
  // whose joints cannot be formed is said here and skipped and counted at every pose.
  for (const auto m : c.study->models) {
    if (!draws_monte_carlo(c, m) || !forms_joints(c, m)) continue;
    sensitivity::UncertaintySpec spec = *c.uncertainty;
    spec.monte_carlo_samples = monte_carlo_count(c, m);
    const mesh::JointRepresentation joints = study_fe_spec(c, m).joint_springs;
    int i = 0;
    sensitivity::for_each_sample(spec, pipeline::case_inputs(*centre_), [&](const sensitivity::InputSample& s) {
      const bool formed = pipeline::case_of_sample(c, s, joints).has_value();
      std::cerr << fmt::format("batch: {}: the joints of Monte Carlo sample {} of {}{}\n", to_string(m), ++i,
                               spec.monte_carlo_samples, formed ? "" : ": cannot be formed, the sample is skipped")
                << std::flush;
    });
  }
}

casefile::FeSpec study_fe_spec(const casefile::CaseFile& c, casefile::StudyModel m) {
  casefile::FeSpec fe = c.fe;
  fe.discretisation = m == casefile::StudyModel::fe_solid ? casefile::FeDiscretisation::solid
                      : is_reduced(m)                     ? casefile::FeDiscretisation::solid_reduced
                                                          : casefile::FeDiscretisation::beam;
  if (m == casefile::StudyModel::fe_beam_joint_solids || m == casefile::StudyModel::fe_solid_reduced_joint_solids)
    fe.joint_springs = mesh::JointRepresentation::bonded_solids;
  return fe;
}

std::string why_no_monte_carlo(const casefile::CaseFile& c, casefile::StudyModel m) {
  if (!casefile::records_sensitivity(m)) return "it records no sensitivity";
  if (!c.uncertainty) return {};
  const auto& inputs = c.uncertainty->inputs;
  const auto keys_where = [&inputs](auto pred) {
    std::vector<std::string> keys;
    for (const auto& in : inputs)
      if (!in.is_joint() && pred(in.input)) keys.emplace_back(sensitivity::info(in.input).key);
    return keys;
  };
  // A spread of the joint solids' inputs alone does not enter a model without joint solids.
  if (!inputs.empty() && !records_joint_inputs(c, m) &&
      std::all_of(inputs.begin(), inputs.end(), [](const auto& in) { return in.is_joint(); })) {
    std::vector<std::string> joint_keys;
    for (const auto& in : inputs) joint_keys.emplace_back(in.key());
    return fmt::format(
        "the uncertain inputs {} enter only the FE legs whose joints are the joint solids (every sample would be "
        "the same model)",
        fmt::join(joint_keys, ", "));
  }
  // A leg that condenses solids for every sample (its joint solids, its link bodies) draws the
  // samples [sensitivity] solid_monte_carlo_samples gives it.
  if (condenses_per_sample(c, m) && c.uncertainty->solid_monte_carlo_samples <= 0) {
    std::vector<std::string> keys;
    for (const auto& in : inputs) {
      if (in.is_joint() ? forms_joints(c, m) : is_reduced(m) && sensitivity::changes_link_bodies(in.input))
        keys.emplace_back(in.key());
    }
    return fmt::format(
        "the uncertain inputs {} change its {}, and [sensitivity] solid_monte_carlo_samples = 0: it gives the "
        "first-order bands only (solid_monte_carlo_samples = N draws the first N samples, each condensing them anew)",
        fmt::join(keys, ", "),
        forms_joints(c, m) && forms_link_bodies(c, m) ? "joint solids and link bodies"
        : forms_joints(c, m)                          ? "joint solids"
                                                      : "link bodies");
  }
  // A leg whose joints are joint matrices (bonded or contact-tangent joint solids, whether the
  // model names them or the case's [fe] joint_springs does): Ksp and Krp do not enter it.
  const bool joint_solids = casefile::is_fe(m) && mesh::uses_joint_matrices(study_fe_spec(c, m).joint_springs);
  const auto is_joint_spring = [](sensitivity::Input i) {
    return i == sensitivity::Input::s_joint_stiffness || i == sensitivity::Input::r_joint_stiffness;
  };
  if (joint_solids && !inputs.empty() && std::all_of(inputs.begin(), inputs.end(), [&](const auto& in) {
        return !in.is_joint() && is_joint_spring(in.input);
      })) {
    return fmt::format(
        "its joints are joint solids, which the uncertain inputs {} do not enter (every sample would be the same leg)",
        fmt::join(keys_where(is_joint_spring), ", "));
  }
  return {};
}

bool draws_monte_carlo(const casefile::CaseFile& c, casefile::StudyModel m) {
  if (!c.study || !c.study->sensitivity || c.study->monte_carlo_samples <= 0 || !c.uncertainty ||
      c.uncertainty->inputs.empty())
    return false;
  return why_no_monte_carlo(c, m).empty();
}

bool records_joint_inputs(const casefile::CaseFile& c, casefile::StudyModel m) {
  return c.study && c.study->sensitivity && casefile::is_fe(m) && casefile::records_sensitivity(m) &&
         pipeline::differentiates_joint_solids(c, study_fe_spec(c, m));
}

bool forms_joints(const casefile::CaseFile& c, casefile::StudyModel m) {
  return c.uncertainty && records_joint_inputs(c, m) && sensitivity::spreads_joint_solids(*c.uncertainty);
}

bool forms_link_bodies(const casefile::CaseFile& c, casefile::StudyModel m) {
  return c.uncertainty && is_reduced(m) && casefile::records_sensitivity(m) &&
         sensitivity::spreads_link_bodies(*c.uncertainty);
}

bool condenses_per_sample(const casefile::CaseFile& c, casefile::StudyModel m) {
  return forms_joints(c, m) || forms_link_bodies(c, m);
}

std::vector<sensitivity::Response> StudyEvaluator::centre_responses(casefile::StudyModel model,
                                                                    const geometry::PoseCoordinates& q) const {
  const casefile::CaseFile& c = *centre_;
  const auto state = geometry::inverse_kinematics(c.mechanism, q);
  const auto inputs = pipeline::case_inputs(c);
  if (!casefile::is_fe(model)) {
    const auto& constants = model == casefile::StudyModel::analytic_paper ? paper_centre_ : consistent_centre_;
    const auto d = sensitivity::analytic_stiffness_derivatives(constants, c.physical, state);
    return sensitivity::stiffness_responses(d.result.stiffness, d.dk, inputs);
  }
  const analytic::StiffnessMatrix convention = convention_at(paper_centre_, consistent_centre_, state);
  const casefile::FeSpec fe = study_fe_spec(c, model);
  const auto ev = pipeline::evaluate_fe(c, fe, state, convention);
  const auto d = fe_derivatives(model, c, fe, state, *ev, convention);
  auto responses = sensitivity::stiffness_responses(d.stiffness, d.dk, inputs);
  // A spread of the joint solids' inputs reaches the legs that differentiate them.
  if (forms_joints(c, model)) {
    sensitivity::attach_joint_derivatives(responses,
                                          pipeline::fe_joint_input_sensitivities(c, fe, *ev, d.stiffness, responses));
  }
  return responses;
}

std::string vtk_file_name(const std::string& key, std::string_view variant) {
  return variant.empty() ? key + ".vtu" : fmt::format("{}.{}.vtu", key, variant);
}

std::string_view vtk_variant(casefile::StudyModel m) noexcept {
  if (m == casefile::StudyModel::fe_solid) return "solid";
  if (m == casefile::StudyModel::fe_solid_reduced) return "solid_reduced";
  if (m == casefile::StudyModel::fe_beam_joint_solids) return "beam_joint_solids";
  if (m == casefile::StudyModel::fe_solid_reduced_joint_solids) return "solid_reduced_joint_solids";
  return "";
}

namespace {

PoseRecord record_header(const StudyPose& pose, std::uint64_t case_hash) {
  PoseRecord r;
  r.key = pose.key;
  r.case_hash = hex64(case_hash);
  r.configuration = pose.pose.configuration;
  r.q = pose.pose.q;
  const auto names = geometry::coordinate_names(pose.pose.configuration);
  r.coordinate_names = {names[0], names[1], names[2]};
  return r;
}

// The leg of an FE model at a pose as .vtu: the beam leg at `vtk_path`, the other variants
// beside it (vtk_file_name), a reduced solid leg drawn as the full solid with its links'
// interiors recovered from their ends.
void write_fe_vtk(const std::string& vtk_path, const StudyPose& pose, casefile::StudyModel model, bool reduced,
                  const pipeline::FeEvaluation& ev) {
  const std::string_view variant = vtk_variant(model);
  const std::string path =
      variant.empty() ? vtk_path
                      : (std::filesystem::path(vtk_path).parent_path() / vtk_file_name(pose.key, variant)).string();
  const std::vector<std::string> cases(postproc::kUnitLoadNames.begin(), postproc::kUnitLoadNames.end());
  const std::string conv = "unit loads of 1 N and 1 N m at the reference node, frame O";
  if (reduced) {
    const auto drawn = mesh::expand_reduced_leg(ev.leg, ev.analysis->dofs(), ev.unit_loads.displacements);
    postproc::write_leg_vtu(path, drawn.leg, fem::DofMap(drawn.leg.model), drawn.displacements, cases, conv);
  } else {
    postproc::write_leg_vtu(path, ev.leg, *ev.analysis, ev.unit_loads, cases, conv);
  }
}

// Every FE model against every analytic model: the relative difference entry by entry.
// Each pair in one convention, or the comparison refuses it (postproc::compare_stiffness).
std::map<std::string, ComparisonResult> comparisons(
    const std::vector<std::pair<std::string, analytic::StiffnessMatrix>>& fe_results,
    const std::vector<std::pair<std::string, analytic::StiffnessMatrix>>& analytic_results, double tolerance) {
  std::map<std::string, ComparisonResult> out;
  postproc::ComparisonOptions co;
  co.relative_tolerance = tolerance;
  for (const auto& [fe_name, fe_k] : fe_results) {
    for (const auto& [an_name, an_k] : analytic_results) {
      const auto cmp = postproc::compare_stiffness(fe_k, an_k, co);
      ComparisonResult c{fe_name, an_name, co.relative_tolerance};
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
          c.relative_difference(i, j) =
              cmp.entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].relative_difference;
        }
      }
      c.significant_entries = cmp.significant_entries;
      c.disagreeing_entries = cmp.disagreeing_entries;
      c.max_relative_difference = cmp.max_relative_difference;
      c.all_agree = cmp.all_agree();
      out.emplace(fe_name + ":" + an_name, std::move(c));
    }
  }
  return out;
}

// K and its indices, once K is known to be finite.
ModelResult model_result(const core::Matrix6& k, const std::string& model) {
  require_finite(k, model);
  ModelResult m;
  m.k = k;
  m.indices = analytic::stiffness_indices(k);
  return m;
}

}  // namespace

namespace {

// The Monte Carlo block of the principal responses of `at_centre` under the case's spread, with
// `samples` draws about `centre`: each sample's K from `stiffness_of`, which gives none for a
// sample that failed (skipped and counted).
MonteCarloRecord sampled_monte_carlo(
    const casefile::CaseFile& c, int samples, const sensitivity::InputValues& centre,
    const std::vector<sensitivity::Response>& at_centre,
    const std::function<std::optional<analytic::StiffnessMatrix>(const sensitivity::InputSample&)>& stiffness_of) {
  sensitivity::UncertaintySpec spec = *c.uncertainty;
  spec.monte_carlo_samples = samples;
  std::vector<sensitivity::Response> principal = at_centre;
  std::erase_if(principal, [](const sensitivity::Response& r) { return !sensitivity::is_principal(r); });
  auto bands = sensitivity::first_order_bands(principal, spec);
  std::array<core::Matrix6, sensitivity::kInputCount> no_derivatives;
  for (auto& d : no_derivatives) d.setZero();
  const int failed = sensitivity::add_monte_carlo(bands, spec, centre, [&](const sensitivity::InputSample& v) {
    const auto k = stiffness_of(v);
    if (!k) return std::vector<sensitivity::Response>{};
    auto r = sensitivity::stiffness_responses(*k, no_derivatives, v.inputs);
    std::erase_if(r, [](const sensitivity::Response& x) { return !sensitivity::is_principal(x); });
    return r;
  });
  return monte_carlo_record(bands, spec.monte_carlo_samples, failed, spec.seed);
}

}  // namespace

MonteCarloRecord StudyEvaluator::analytic_monte_carlo(casefile::StudyModel model, const geometry::PoseCoordinates& q,
                                                      const std::vector<sensitivity::Response>& at_centre) const {
  const analytic::ModelOptions& options =
      model == casefile::StudyModel::analytic_paper ? paper_options_ : consistent_options_;
  return sampled_monte_carlo(
      case_, monte_carlo_count(case_, model), pipeline::case_inputs(*centre_), at_centre,
      [&](const sensitivity::InputSample& s) -> std::optional<analytic::StiffnessMatrix> {
        const sensitivity::InputValues& v = s.inputs;
        try {
          const auto constants = analytic::resolve_constants(v.physical, options, v.mechanism.platform_side_m);
          return analytic::evaluate_stiffness(constants, geometry::inverse_kinematics(v.mechanism, q)).stiffness;
        } catch (const geometry::PoseError&) {
          return std::nullopt;
        } catch (const analytic::StiffnessError&) {
          return std::nullopt;
        }
      });
}

MonteCarloRecord StudyEvaluator::fe_monte_carlo(casefile::StudyModel model, const casefile::FeSpec& fe,
                                                const geometry::PoseCoordinates& q,
                                                const std::vector<sensitivity::Response>& at_centre) const {
  const std::optional<mesh::JointRepresentation> sampled_joints =
      forms_joints(case_, model) ? std::optional(fe.joint_springs) : std::nullopt;
  const pipeline::LinkBodies links =
      forms_link_bodies(case_, model) ? pipeline::LinkBodies::stiffness_only : pipeline::LinkBodies::store;
  return sampled_monte_carlo(case_, monte_carlo_count(case_, model), pipeline::case_inputs(*centre_), at_centre,
                             [&](const sensitivity::InputSample& v) -> std::optional<analytic::StiffnessMatrix> {
                               try {
                                 const auto sample = pipeline::case_of_sample(case_, v, sampled_joints);
                                 if (!sample)
                                   return std::nullopt;  // a joint that cannot be meshed at the sample's dimensions
                                 const auto state = geometry::inverse_kinematics(sample->mechanism, q);
                                 const auto paper = analytic::resolve_constants(sample->physical, paper_options_,
                                                                                sample->mechanism.platform_side_m);
                                 const auto consistent = analytic::resolve_constants(
                                     sample->physical, consistent_options_, sample->mechanism.platform_side_m);
                                 // The leg's nu is [fe] poisson_ratio: the sample's, not the case's.
                                 casefile::FeSpec sample_fe = fe;
                                 sample_fe.poisson_ratio = sample->fe.poisson_ratio;
                                 return pipeline::evaluate_fe(*sample, sample_fe, state,
                                                              convention_at(paper, consistent, state), nullptr, links)
                                     ->stiffness;
                               } catch (const core::Error& e) {
                                 // A sample whose pose is unreachable, whose leg is singular or whose solids cannot be
                                 // formed at its drawn values is skipped and counted; another input or internal error
                                 // is not the sample's.
                                 if (!pipeline::is_sample_failure(e)) throw;
                                 return std::nullopt;
                               }
                             });
}

ModelResult StudyEvaluator::analytic_block(casefile::StudyModel model, const geometry::LegState& state,
                                           analytic::StiffnessMatrix& k) const {
  const auto& constants = model == casefile::StudyModel::analytic_paper ? paper_ : consistent_;
  // With the sensitivity, K comes with its derivatives from one evaluation.
  std::optional<sensitivity::StiffnessDerivatives> d;
  if (case_.study->sensitivity) d = sensitivity::analytic_stiffness_derivatives(constants, case_.physical, state);
  k = d ? d->result.stiffness : analytic::evaluate_stiffness(constants, state).stiffness;
  ModelResult m = model_result(k.k, to_string(model));
  if (d) {
    const auto inputs = pipeline::case_inputs(case_);
    const auto at_centre = centre_ ? centre_responses(model, state.coordinates) : std::vector<sensitivity::Response>{};
    m.sensitivity = sensitivity_record(sensitivity::stiffness_responses(d->result.stiffness, d->dk, inputs), inputs,
                                       case_.uncertainty, at_centre);
    if (centre_ && draws_monte_carlo(case_, model))
      m.sensitivity->monte_carlo = analytic_monte_carlo(model, state.coordinates, at_centre);
  }
  return m;
}

ModelResult StudyEvaluator::extrapolated_block(const geometry::LegState& state,
                                               const analytic::StiffnessMatrix& convention,
                                               analytic::StiffnessMatrix& k) const {
  // Three reduced legs, no leg file: the recorded K is the extrapolation of theirs.
  const auto& orders = case_.study->extrapolation_orders;
  const auto x = pipeline::evaluate_extrapolated_solid_reduced(
      case_, case_.fe, state, convention, case_.study->extrapolation_ratio, {orders[0], orders[1]});
  k = convention;  // the levels were condensed and homogenised in it
  k.k = x.stiffness.stiffness;
  ModelResult m = model_result(k.k, to_string(casefile::StudyModel::fe_solid_reduced_extrapolated));
  m.figures = ExtrapolatedFigures{x.dofs[2], case_.fe.joint_springs, extrapolation_record(x)};
  return m;
}

ModelResult StudyEvaluator::fe_block(casefile::StudyModel model, const StudyPose& pose, const geometry::LegState& state,
                                     const analytic::StiffnessMatrix& convention, const std::string& vtk_path,
                                     analytic::StiffnessMatrix& k) const {
  const casefile::FeSpec fe = study_fe_spec(case_, model);
  const bool reduced = is_reduced(model);
  std::optional<SensitivityRecord> sensitivity;
  FeLegFigures figures;
  {
    // Gmsh is process-global and not thread-safe: mesh::GmshSession serialises the
    // meshing step inside evaluate_fe; assembly and solve run concurrently.
    const auto ev = pipeline::evaluate_fe(case_, fe, state, convention);
    k = ev->stiffness;
    if (case_.study->sensitivity && casefile::records_sensitivity(model)) {
      const auto inputs = pipeline::case_inputs(case_);
      const auto d = fe_derivatives(model, case_, fe, state, *ev, convention);
      const auto responses = sensitivity::stiffness_responses(d.stiffness, d.dk, inputs);
      const auto at_centre =
          centre_ ? centre_responses(model, state.coordinates) : std::vector<sensitivity::Response>{};
      sensitivity = sensitivity_record(responses, inputs, case_.uncertainty, at_centre);
      // The beam leg's samples are meshed and solved anew; the reduced solid leg's reuse its
      // superelements when the spread leaves its link bodies unchanged, and take each sample's
      // bodies condensed for their stiffness when it does not. A leg that no uncertain
      // input enters would draw the same leg every time: why_no_monte_carlo names the joint
      // solids' case, sensitivity::spread_moves catches any other (the printed A or Iz alone, which no
      // FE leg uses).
      if (centre_ && draws_monte_carlo(case_, model) && sensitivity::spread_moves(at_centre, *case_.uncertainty))
        sensitivity->monte_carlo = fe_monte_carlo(model, fe, state.coordinates, at_centre);
      // The joint solids' own inputs at the case's values (the spread holds them fixed).
      if (records_joint_inputs(case_, model)) {
        sensitivity->joint_inputs = joint_inputs_record(
            responses, pipeline::fe_joint_input_sensitivities(case_, fe, *ev, d.stiffness, responses));
      }
    }
    figures = {static_cast<std::int64_t>(ev->analysis->dofs().size()),
               ev->condensation.symmetry_error,
               ev->condensation.max_relative_residual,
               fe.beam_theory,
               fe.elements_per_link,
               fe.joint_springs};
    const std::int64_t stride = case_.study->outputs.solid_reduced_vtk_stride;
    const bool drawn_here = !reduced || (stride > 0 && static_cast<std::int64_t>(pose.index) % stride == 0);
    if (!vtk_path.empty() && drawn_here) write_fe_vtk(vtk_path, pose, model, reduced, *ev);
  }
  ModelResult m = model_result(k.k, to_string(model));
  m.figures = figures;
  m.sensitivity = std::move(sensitivity);
  return m;
}

PoseRecord StudyEvaluator::evaluate(const StudyPose& pose, const std::string& vtk_path) const {
  const auto t0 = Clock::now();
  PoseRecord r = record_header(pose, case_.study->content_hash);
  std::map<std::string, double> timings;

  geometry::LegState state;
  try {
    state = geometry::inverse_kinematics(case_.mechanism, pose.pose);
    if (case_.study->check_limits) geometry::require_within_limits(case_.mechanism, state);
  } catch (...) {
    r.errors.push_back(current_error("pose"));
    r.status = PoseStatus::failed;
    timings["total"] = seconds_since(t0);
    r.timings = timings;
    return r;
  }

  const analytic::StiffnessMatrix convention = convention_at(paper_, consistent_, state);
  r.convention = record_convention(convention);

  std::vector<std::pair<std::string, analytic::StiffnessMatrix>> analytic_results;
  std::vector<std::pair<std::string, analytic::StiffnessMatrix>> fe_results;
  std::size_t attempted = 0, failed = 0;
  for (const auto model : case_.study->models) {
    const std::string name = to_string(model);
    ++attempted;
    auto tm = Clock::now();
    try {
      analytic::StiffnessMatrix k;
      if (!casefile::is_fe(model)) {
        r.models[name] = analytic_block(model, state, k);
        analytic_results.emplace_back(name, k);
      } else {
        r.models[name] = model == casefile::StudyModel::fe_solid_reduced_extrapolated
                             ? extrapolated_block(state, convention, k)
                             : fe_block(model, pose, state, convention, vtk_path, k);
        fe_results.emplace_back(name, k);
      }
    } catch (...) {
      ++failed;
      r.errors.push_back(current_error(name));
    }
    timings[name] = seconds_since(tm);
  }
  try {
    r.comparisons = comparisons(fe_results, analytic_results, case_.study->compare_tolerance);
  } catch (...) {  // two models in different conventions (a defect of pkmfem's): recorded, not lost
    ++attempted;
    ++failed;
    r.errors.push_back(current_error("comparisons"));
  }
  r.status = failed == 0 ? PoseStatus::ok : failed == attempted ? PoseStatus::failed : PoseStatus::partial;
  timings["total"] = seconds_since(t0);
  r.timings = timings;
  return r;
}

}  // namespace pkm::batch
