#include "pipeline/pose_evaluation.hpp"

#include "casefile/case_error.hpp"
#include "casefile/case_stiffness.hpp"

namespace pkm::pipeline {

PoseEvaluation evaluate_pose(const casefile::CaseFile& c, const geometry::LegState& state, const PoseModels& models,
                             std::ostream* log) {
  analytic::validate(models.analytic);
  if (!models.fe.empty() && models.analytic.units != analytic::UnitReading::si) {
    throw casefile::CaseError(c.path + ": [analytic] units = \"" + analytic::to_string(models.analytic.units) +
                              "\" is not SI; the FE model can only be compared in SI");
  }
  PoseEvaluation out;
  out.analytic = casefile::evaluate_case_stiffness(
      c, analytic::resolve_constants(c.physical, models.analytic, c.mechanism.platform_side_m), state);
  for (const auto& fe : models.fe) out.fe.push_back(evaluate_case_fe(c, fe, state, out.analytic.stiffness, log));
  return out;
}

}  // namespace pkm::pipeline
