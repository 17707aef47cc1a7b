#pragma once
// The data of a batch's report (pkmfem report): the store's study and records reduced to the
// document that postproc/report_builder.hpp writes, draws and renders as HTML.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/pose_record.hpp"
#include "postproc/report_convergence.hpp"

namespace pkm::batch {

/// study.json of the store and the records of its poses, by key.
struct ReportInput {
  nlohmann::json study;
  std::map<std::string, PoseRecord> records;
  /// Poses the user asks to see in full, as "SET:INDEX" (pose set name, index in the set),
  /// shown after the automatic ones; report_data throws a core::Error of kind input naming the
  /// value for a malformed one, an unknown set or an index out of range.
  std::vector<std::string> chosen_poses;
  /// Mesh-convergence studies to include (pkmfem convergence --out: convergence.json).
  std::vector<postproc::ConvergenceDocument> convergence;
  /// The joint stiffness file the batch used (or --joints), as JSON (apps/report_command:
  /// ksp, krp with the paper's values, per-direction levels); null when none.
  nlohmann::json joints;
};

/// The data of the report (written as report_data.json; the plotting script and
/// postproc::report_document read it):
///  sets[]: per pose set its grid axes (q1, q2 in degrees; subworkspace sets), per model the
///          diagonal kx..kw over the grid (null where the record lacks it), per comparison
///          "fe:analytic" the relative difference of each diagonal entry as the record holds it
///          ((fe - an)/max(|an|, 1e-6 max|K_an|), 0 for near-zero entries: postproc::compare_stiffness), and
///          per comparison and entry the min, max and mean over the set's poses;
///  chosen[]: the poses shown in full (per set: the grid centre or first pose, the pose
///          of the largest max_relative_difference of the first comparison, and the
///          ReportInput::chosen_poses of that set), with every
///          model's 6x6 and the relative-difference 6x6 per comparison;
///  counts: ok / partial / failed / missing poses, and the errors seen (first 50).
/// Pure function of the input.
[[nodiscard]] nlohmann::json report_data(const ReportInput& in);

}  // namespace pkm::batch
