#pragma once
// One pose of a case through the analytic model and the FE legs: the analytic K in the
// options' convention (reference point, homogenisation, a), then each FE leg condensed at that
// reference point and returned in the same convention, so that every stiffness of the pose can
// be compared with every other entry by entry. compare, convergence, the FE sensitivity of a case
// and the assumption chain (its FE steps in the paper model's convention) take their models from
// here. The batch calls evaluate_fe itself, one model at a time in the convention its record
// states (the paper model, or the consistent one where the paper model is singular), so that a
// model that fails is recorded while the others still run, each leg is released before the next
// is built, and its derivatives and VTK are taken from the leg as it is solved.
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
