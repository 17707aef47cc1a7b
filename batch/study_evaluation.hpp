#pragma once
// One pose of a study through every model it asks for: the record that the results store
// keeps for that pose (format in docs/batch.md, "Records").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analytic/component_stiffness.hpp"
#include "analytic/stiffness_model.hpp"
#include "batch/pose_record.hpp"
#include "batch/record_sensitivity.hpp"
#include "batch/study_poses.hpp"
#include "casefile/case_file.hpp"
#include "sensitivity/responses.hpp"

namespace pkm::batch {

/// Evaluates study poses of one case. Construction resolves the analytic constants once and
/// validates the combination (throws casefile::CaseError: no [study], or an FE model with [analytic]
/// units other than SI). evaluate() is safe to call from several threads at once: the FE
/// step (Gmsh, which has process-global state and is not thread-safe) and the VTK output
/// are serialised by one process-wide mutex; everything else runs concurrently.
class StudyEvaluator {
 public:
  explicit StudyEvaluator(const casefile::CaseFile& c);

  /// The record of `pose`. Never throws for a bad pose or a failing model: an unreachable
  /// pose or (with [study] check_limits) a violated limit gives status "failed" with the error; a model that throws
  /// (singular stiffness, solver or mesh failure, fe_solid) is recorded in "errors" against
  /// that model and the others still run (status "partial"). `vtk_path` non-empty: the FE
  /// beam result is also written there as a leg .vtu (all six unit load cases), and the FE
  /// solid result (with stress and von Mises) beside it, as vtk_file_name(key, true).
  [[nodiscard]] PoseRecord evaluate(const StudyPose& pose, const std::string& vtk_path = {}) const;

  [[nodiscard]] const casefile::CaseFile& case_file() const noexcept { return case_; }

 private:
  /// The responses of `model` with their derivatives at the spread's centres, at the pose q
  /// solved there: the first order of the bands is taken there, as `pkmfem sensitivity` does.
  [[nodiscard]] std::vector<sensitivity::Response> centre_responses(casefile::StudyModel model,
                                                                    const geometry::PoseCoordinates& q) const;
  /// One model's block of the record at a solved pose, and its K in the record's convention
  /// (`convention`: the case's analytic model at the pose) into `k`. Each throws what the
  /// model throws; evaluate() records it against the model.
  [[nodiscard]] ModelResult analytic_block(casefile::StudyModel model, const geometry::LegState& state,
                                           analytic::StiffnessMatrix& k) const;
  /// [study] monte_carlo_samples draws of the uncertain inputs about their centres, the same at
  /// every pose ([sensitivity] seed), through the analytic `model` at the pose q solved
  /// again for each draw (the architecture may be uncertain). A draw at which q is unreachable
  /// or the model singular is skipped and counted. `at_centre`: the model's responses at the
  /// centres, whose principal ones are sampled.
  [[nodiscard]] MonteCarloRecord analytic_monte_carlo(casefile::StudyModel model, const geometry::PoseCoordinates& q,
                                                      const std::vector<sensitivity::Response>& at_centre) const;
  /// The same draws through an FE leg (`fe`: its options), each sample's leg built and solved:
  /// a beam leg meshed anew, a reduced solid leg placed from the superelements of the store
  /// (draws_monte_carlo says when). K in the convention of the sample's paper model at the pose,
  /// as the record's. A leg that condenses solids for every sample (condenses_per_sample) draws
  /// the first [sensitivity] solid_monte_carlo_samples of them, each sample's joints or link
  /// bodies condensed once for every pose (pipeline::sampled_joint_matrices,
  /// pipeline::sampled_link_superelement).
  [[nodiscard]] MonteCarloRecord fe_monte_carlo(casefile::StudyModel model, const casefile::FeSpec& fe,
                                                const geometry::PoseCoordinates& q,
                                                const std::vector<sensitivity::Response>& at_centre) const;
  [[nodiscard]] ModelResult extrapolated_block(const geometry::LegState& state,
                                               const analytic::StiffnessMatrix& convention,
                                               analytic::StiffnessMatrix& k) const;
  [[nodiscard]] ModelResult fe_block(casefile::StudyModel model, const StudyPose& pose, const geometry::LegState& state,
                                     const analytic::StiffnessMatrix& convention, const std::string& vtk_path,
                                     analytic::StiffnessMatrix& k) const;

  casefile::CaseFile case_;
  analytic::ModelOptions paper_options_;
  analytic::ModelOptions consistent_options_;
  analytic::ModelConstants paper_;
  analytic::ModelConstants consistent_;
  /// With [study] sensitivity and uncertain inputs: the case with them at their centres.
  std::optional<casefile::CaseFile> centre_;
  analytic::ModelConstants paper_centre_;
  analytic::ModelConstants consistent_centre_;
};

/// The [fe] options of an FE study model: the case's, with the model's discretisation (beam,
/// solid, reduced solid) and, for the *_joint_solids models, `bonded_solids` joints.
[[nodiscard]] casefile::FeSpec study_fe_spec(const casefile::CaseFile& c, casefile::StudyModel m);
/// Why model `m` of a study with [study] monte_carlo_samples, sensitivity and uncertain inputs
/// draws no sample, in words naming the keys; empty when it draws. The analytic models and the
/// beam legs draw; a leg that condenses solids for every sample (condenses_per_sample) draws
/// none without [sensitivity] solid_monte_carlo_samples and has the first order only; an FE leg
/// whose joints are joint solids draws none when the only uncertain inputs are Ksp and Krp,
/// which do not enter it (every sample would be the same leg); a model that records no
/// sensitivity draws none.
[[nodiscard]] std::string why_no_monte_carlo(const casefile::CaseFile& c, casefile::StudyModel m);
/// Whether model `m` of a study draws the Monte Carlo samples: [study] monte_carlo_samples with
/// sensitivity and uncertain inputs, and why_no_monte_carlo empty.
[[nodiscard]] bool draws_monte_carlo(const casefile::CaseFile& c, casefile::StudyModel m);
/// Whether a model's sensitivity record carries the joint solids' inputs ([study] sensitivity,
/// an FE model that records its sensitivity, with `bonded_solids` joints condensed from the
/// case's [joints]: pipeline::differentiates_joint_solids).
[[nodiscard]] bool records_joint_inputs(const casefile::CaseFile& c, casefile::StudyModel m);
/// Whether the spread changes model `m`'s joint solids: it records the joint solids' inputs and
/// one of them is uncertain. Its Monte Carlo samples each form their joints anew.
[[nodiscard]] bool forms_joints(const casefile::CaseFile& c, casefile::StudyModel m);
/// Whether the spread changes model `m`'s link bodies: a reduced solid leg and an uncertain
/// input that changes them (sensitivity::changes_link_bodies).
[[nodiscard]] bool forms_link_bodies(const casefile::CaseFile& c, casefile::StudyModel m);
/// forms_joints or forms_link_bodies: each Monte Carlo sample condenses solids anew.
[[nodiscard]] bool condenses_per_sample(const casefile::CaseFile& c, casefile::StudyModel m);

/// The .vtu of a pose's FE result in a store's vtk/ folder: "<key>.vtu" for the beam leg,
/// "<key>.solid.vtu" for the solid leg.
[[nodiscard]] std::string vtk_file_name(const std::string& key, std::string_view variant);
/// The variant of an FE study model's leg files: "" (beam), "solid", "solid_reduced" (drawn as
/// the full solid, its links' interiors recovered), "beam_joint_solids",
/// "solid_reduced_joint_solids". fe_solid_reduced_extrapolated (an extrapolation of three legs,
/// not a leg) writes no leg file.
[[nodiscard]] std::string_view vtk_variant(casefile::StudyModel m) noexcept;

}  // namespace pkm::batch
