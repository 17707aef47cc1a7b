#include "postproc/report_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.hpp"

namespace pkm::postproc {

namespace fs = std::filesystem;
using nlohmann::json;

json ReportResult::to_json() const {
  return {{"html", html_path},
          {"markdown", markdown_path},
          {"data", data_path},
          {"figures", figures},
          {"figure_note", figure_note}};
}

ReportResult write_report(const json& data, const ReportOptions& o) {
  ReportResult result;
  const fs::path out(o.out_dir);
  core::create_folders((out / "figures").string());
  result.data_path = (out / "report_data.json").string();
  core::write_file_atomically(result.data_path, [&](std::ostream& s) { s << data.dump(1) << '\n'; });

  if (o.figures) {
    std::string script = (fs::path(o.source_dir) / "postproc" / "report_plots.py").string();
    if (const char* e = std::getenv("PKMFEM_REPORT_SCRIPT")) script = e;
    std::string python = o.python;
    if (const char* e = std::getenv("PKMFEM_PYTHON")) python = e;
    const std::string log = (out / "figures.log").string();
    if (!fs::exists(script)) {
      result.figure_note = "plotting script " + script + " not found (set PKMFEM_REPORT_SCRIPT)";
    } else if (!fs::exists(python)) {
      result.figure_note = python + " not found (install python3-matplotlib, scripts/install-deps.sh)";
    } else {
      auto quote = [](const std::string& s) {
        std::string q = "'";
        for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
        return q + "'";
      };
      const std::string cmd = "MPLBACKEND=Agg " + quote(python) + " " + quote(script) + " " + quote(result.data_path) +
                              " " + quote((out / "figures").string()) + " > " + quote(log) + " 2>&1";
      const int rc = std::system(cmd.c_str());
      if (rc != 0) result.figure_note = fmt::format("the plotting script failed (exit status {}); see {}", rc, log);
    }
    if (fs::exists(out / "figures")) {
      for (const auto& e : fs::directory_iterator(out / "figures")) {
        const auto ext = e.path().extension();
        if (ext == ".png" || ext == ".svg") result.figures.push_back(e.path().string());
      }
      std::sort(result.figures.begin(), result.figures.end());
    }
  } else {
    result.figure_note = "figures not made (--no-figures)";
  }
  const Document report = report_document(data, result.figures, result.figure_note, o);
  result.html_path = (out / "report.html").string();
  core::write_file_atomically(result.html_path, [&](std::ostream& s) { s << to_html(report); });
  result.markdown_path = (out / "report.md").string();
  core::write_file_atomically(result.markdown_path, [&](std::ostream& s) { s << to_markdown(report); });
  return result;
}

}  // namespace pkm::postproc
