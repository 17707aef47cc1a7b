#pragma once
// The report of a batch's results store (pkmfem report): its data (batch/report_data.hpp, the
// store's records reduced) written as report_data.json, PNG and SVG figures made by matplotlib
// (postproc/report_plots.py, run with Debian's /usr/bin/python3), and one document
// (postproc/document.hpp) rendered as a self-contained report.html (the PNG figures embedded)
// and as report.md (the same text and tables, the figures linked from figures/).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "postproc/document.hpp"

namespace pkm::postproc {

struct ReportOptions {
  std::string out_dir;    ///< created; report.html, report.md, report_data.json, figures/
  std::string store_dir;  ///< named in the report
  bool figures = true;    ///< run the plotting script
  std::string program_version;
  std::string source_dir;                   ///< where postproc/report_plots.py is (PKMFEM_REPORT_SCRIPT overrides)
  std::string python = "/usr/bin/python3";  ///< PKMFEM_PYTHON overrides
};

struct ReportResult {
  std::string html_path;
  std::string markdown_path;
  std::string data_path;
  std::vector<std::string> figures;  ///< PNG and SVG files written
  std::string figure_note;           ///< why figures are missing, if they are
  [[nodiscard]] nlohmann::json to_json() const;
};

/// The report of `data` (batch::report_data), with the PNG files among `figures` placed by
/// their names. Every measured number in a table (a stiffness, a difference, an order) carries
/// its exact value (the HTML's data-value, 17 significant digits), so that tests compare it to
/// the store; counts and indices are text. The tables a program reads are named by an id
/// (summary, errors, joint_used, joint_values, joint_levels) or by data-* attributes: data-set
/// with data-comparison, data-fe-pair, data-fe-pair-eigenvalues or data-extrapolation-table;
/// data-pose with data-model or data-comparison; data-convergence. A chosen pose's heading has
/// the id pose-<set>-<index> (lower-cased, other characters as '-').
[[nodiscard]] Document report_document(const nlohmann::json& data, const std::vector<std::string>& figures,
                                       const std::string& figure_note, const ReportOptions& o);

/// `data` (batch::report_data) as report_data.json, the figures made from it and the report
/// document as report.html and report.md, written into o.out_dir (atomically per file). A missing or failing plotting
/// tool leaves the report without figures and says why.
ReportResult write_report(const nlohmann::json& data, const ReportOptions& o);

}  // namespace pkm::postproc
