#pragma once
// The report of a batch's results store (pkmfem report): its data (batch/report_data.hpp, the
// store's records reduced) written as report_data.json and as a self-contained HTML file plus
// PNG and SVG figures made by matplotlib (postproc/report_plots.py, run with Debian's
// /usr/bin/python3).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pkm::postproc {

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

/// The HTML of the report for `data` (batch::report_data), with `figures` (file paths, PNG
/// embedded as base64) placed by their names. Every number shown in a table carries its
/// exact value in a data-value attribute (%.17g), so that tests can compare it to the store.
[[nodiscard]] std::string report_html(const nlohmann::json& data, const std::vector<std::string>& figures,
                                      const std::string& figure_note, const ReportOptions& o);

/// `data` (batch::report_data) as report_data.json, the figures made from it and report_html,
/// written into o.out_dir (atomically per file). A missing or failing plotting tool leaves the
/// report without figures and says why.
ReportResult write_report(const nlohmann::json& data, const ReportOptions& o);

}  // namespace pkm::postproc
