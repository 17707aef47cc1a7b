#include "postproc/report_convergence.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include "core/error.hpp"
#include "core/text_escape.hpp"
#include "postproc/html_cell.hpp"

namespace pkm::postproc {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& why) {
  throw core::Error(core::ErrorKind::input, fmt::format("mesh convergence file {}: {}", source, why));
}

std::string number_cell(double v, const char* format = "{:.6e}") {
  return html_value_cell(v, format);
}

}  // namespace

ConvergenceDocument read_convergence_document(const std::string& path) {
  std::ifstream in(path);
  if (!in) refuse(path, "cannot be read");
  ConvergenceDocument d{path, {}};
  try {
    d.document = json::parse(in);
  } catch (const json::exception& e) {
    refuse(path, std::string("is not JSON: ") + e.what());
  }
  (void)convergence_summary(d);  // validates
  return d;
}

json convergence_summary(const ConvergenceDocument& d) {
  const json& j = d.document;
  if (!j.is_object() || j.value("program", "") != "pkmfem" || j.value("command", "") != "convergence" ||
      !j.contains("result")) {
    refuse(d.source, "is not the JSON of `pkmfem convergence` (program \"pkmfem\", command \"convergence\")");
  }
  const json& r = j["result"];
  if (!r.contains("levels") || !r["levels"].is_array() || r["levels"].size() < 2 || !r.contains("quantities")) {
    refuse(d.source, "has fewer than two levels or no quantities");
  }
  const std::size_t n = r["levels"].size();
  json s = {{"source", d.source},
            {"case", j.value("case", "")},
            {"convention", r.value("convention", "")},
            {"element", r.value("element", "")},
            {"ratio", r.value("ratio", 0.0)},
            {"levels", json::array()},
            {"quantities", json::array()}};
  for (const auto& lv : r["levels"]) {
    s["levels"].push_back(
        {{"element_size_m", lv.at("element_size_m")}, {"dofs", lv.at("dofs")}, {"seconds", lv.value("seconds", 0.0)}});
  }
  for (const auto& q : r["quantities"]) {
    if (!q.contains("values") || q["values"].size() != n) {
      refuse(d.source, fmt::format("quantity {} has no value per level (written by an older pkmfem: rerun "
                                   "pkmfem convergence)",
                                   q.value("name", "?")));
    }
    s["quantities"].push_back({{"name", q.at("name")},
                               {"values", q["values"]},
                               {"order", q.value("order", json(nullptr))},
                               {"extrapolated", q.at("extrapolated")},
                               {"beam_timoshenko", q.at("beam_timoshenko")},
                               {"relative_difference_to_beam", q.at("relative_difference_to_beam")}});
  }
  return s;
}

std::string convergence_html(const json& studies, const std::vector<std::string>& figures,
                             const std::function<std::string(const std::string&)>& embed) {
  std::string h;
  for (std::size_t n = 0; n < studies.size(); ++n) {
    const json& s = studies[n];
    h += fmt::format(
        "<h3>Study {}: {}</h3>\n<p>From <code>{}</code>: solid leg, {} elements, refinement ratio {}, {}. Observed "
        "order p = ln((f1 - f2)/(f2 - f3))/ln r and the Richardson value f3 + (f3 - f2)/(r^p - 1) over the last three "
        "levels (none when the sequence is not monotone), next to the Timoshenko beam model of the same leg.</p>\n",
        n + 1, core::html_escape(s["case"].get<std::string>()), core::html_escape(s["source"].get<std::string>()),
        core::html_escape(s["element"].get<std::string>()), s["ratio"].get<double>(),
        core::html_escape(s["convention"].get<std::string>()));
    h += fmt::format("<table data-convergence=\"{}\"><tr><th>quantity</th>", n);
    for (const auto& lv : s["levels"]) {
      h += fmt::format("<th>h = {:.3f} mm<br>{} DOFs</th>", lv["element_size_m"].get<double>() * 1e3,
                       lv["dofs"].get<long long>());
    }
    h += "<th>order</th><th>extrapolated</th><th>beam (Timoshenko)</th><th>extrapolated vs beam</th></tr>\n";
    for (const auto& q : s["quantities"]) {
      h += "<tr><th>" + core::html_escape(q["name"].get<std::string>()) + "</th>";
      for (const auto& v : q["values"]) h += number_cell(v.get<double>());
      h += q["order"].is_null() ? std::string("<td>–</td>") : number_cell(q["order"].get<double>(), "{:.2f}");
      h += number_cell(q["extrapolated"].get<double>()) + number_cell(q["beam_timoshenko"].get<double>()) +
           number_cell(q["relative_difference_to_beam"].get<double>(), "{:+.3e}") + "</tr>\n";
    }
    h += "</table>\n";
    const std::string name = fmt::format("convergence_{}.png", n + 1);
    for (const auto& f : figures) {
      if (fs::path(f).filename().string() == name) h += embed(f);
    }
  }
  return h;
}

}  // namespace pkm::postproc
