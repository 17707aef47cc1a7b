#pragma once
// The report of a batch's results store (pkmfem report): the data it shows, reduced from the
// store's records, written as a self-contained HTML file plus PNG and SVG figures made by
// matplotlib (postproc/report_plots.py, run with Debian's /usr/bin/python3). The store is
// read by the caller (batch::ResultStore); this module sees plain JSON only.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "postproc/report_convergence.hpp"

namespace pkm::postproc {

/// study.json of the store and the records of its poses, by key.
struct ReportInput {
  nlohmann::json study;
  std::map<std::string, nlohmann::json> records;
  std::string manifest_case_hash;
  /// Poses the user asks to see in full, as "SET:INDEX" (pose set name, index in the set),
  /// shown after the automatic ones; report_data throws std::invalid_argument naming the
  /// value for a malformed one, an unknown set or an index out of range.
  std::vector<std::string> chosen_poses;
  /// Mesh-convergence studies to include (pkmfem convergence --out: convergence.json).
  std::vector<ConvergenceDocument> convergence;
  /// The joint stiffness file the batch used (or --joints), as JSON (apps/report_command:
  /// ksp, krp with the paper's values, per-direction levels); null when none.
  nlohmann::json joints;
};

struct ReportOptions {
  std::string out_dir;    ///< created; report.html, report_data.json, figures/
  std::string store_dir;  ///< named in the report
  bool figures = true;    ///< run the plotting script
  std::string program_version;
  std::string source_dir;                   ///< where postproc/report_plots.py is (PKMFEM_REPORT_SCRIPT overrides)
  std::string python = "/usr/bin/python3";  ///< PKMFEM_PYTHON overrides
};

struct ReportResult {
  std::string html_path;
  std::string data_path;
  std::vector<std::string> figures;  ///< PNG and SVG files written
  std::string figure_note;           ///< why figures are missing, if they are
  [[nodiscard]] nlohmann::json to_json() const;
};

/// The data of the report (also written as report_data.json; the plotting script reads it):
///  sets[]: per pose set its grid axes (q1, q2 in degrees; subworkspace sets), per model the
///          diagonal kx..kw over the grid (null where the record lacks it), per comparison
///          "fe:analytic" the relative difference (fe - an)/|an| of each diagonal entry, and
///          per comparison and entry the min, max and mean over the set's poses;
///  chosen[]: the poses shown in full (per set: the grid centre or first pose, the pose
///          of the largest max_relative_difference of the first comparison, and the
///          ReportInput::chosen_poses of that set), with every
///          model's 6x6 and the relative-difference 6x6 per comparison;
///  counts: ok / partial / failed / missing poses, and the errors seen (first 50).
/// Pure function of the input.
[[nodiscard]] nlohmann::json report_data(const ReportInput& in);

/// The HTML of the report for `data` (from report_data), with `figures` (file paths, PNG
/// embedded as base64) placed by their names. Every number shown in a table carries its
/// exact value in a data-value attribute (%.17g), so that tests can compare it to the store.
[[nodiscard]] std::string report_html(const nlohmann::json& data, const std::vector<std::string>& figures,
                                      const std::string& figure_note, const ReportOptions& o);

/// report_data, the figures and report_html, written into o.out_dir (atomically per file).
/// A missing or failing plotting tool leaves the report without figures and says why.
ReportResult write_report(const ReportInput& in, const ReportOptions& o);

}  // namespace pkm::postproc
