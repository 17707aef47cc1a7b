#pragma once
// One pose of a case through the analytic model and the FE legs: the analytic K in the
// options' convention (reference point, homogenisation, a), then each FE leg condensed at that
// reference point and returned in the same convention, so that every stiffness of the pose can
// be compared with every other entry by entry. compare, convergence and the FE sensitivity of a
// case take their models from here; the assumption chain (in the paper model's convention) and
// the batch (in the convention its record states) call evaluate_fe with their convention.
#include <memory>
#include <ostream>
#include <vector>

#include "analytic/model_options.hpp"
#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"
#include "geometry/pose.hpp"
#include "pipeline/leg_evaluation.hpp"

namespace pkm::pipeline {

/// The models of a pose: one analytic model (its options set the convention) and the FE legs.
struct PoseModels {
  analytic::ModelOptions analytic;  ///< validated by evaluate_pose; SI when `fe` is not empty
  std::vector<casefile::FeSpec> fe;
};

struct PoseEvaluation {
  analytic::StiffnessResult analytic;             ///< K with the pose's convention, and the model's parts
  std::vector<std::unique_ptr<FeEvaluation>> fe;  ///< per PoseModels::fe; each `stiffness` in the pose's convention
  [[nodiscard]] const analytic::StiffnessMatrix& convention() const { return analytic.stiffness; }
};

/// The analytic model of `models.analytic` at `state` (casefile::evaluate_case_stiffness: a
/// singular model names the case's keys), then each FE leg (evaluate_case_fe, its stages on
/// `log`). Throws analytic::OptionsError for options that cannot be used, casefile::CaseError when
/// FE legs are asked for in a non-SI unit reading (they can only be compared in SI).
[[nodiscard]] PoseEvaluation evaluate_pose(const casefile::CaseFile& c, const geometry::LegState& state,
                                           const PoseModels& models, std::ostream* log = nullptr);

}  // namespace pkm::pipeline
