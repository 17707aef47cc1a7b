#include "postproc/report_convergence.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include "core/error.hpp"
#include "postproc/detail/report_sections.hpp"

namespace pkm::postproc {

using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& why) {
  throw core::Error(core::ErrorKind::input, fmt::format("mesh convergence file {}: {}", source, why));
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

namespace detail {

void append_convergence(Document& d, const json& studies, const std::vector<std::string>& figures) {
  for (std::size_t n = 0; n < studies.size(); ++n) {
    const json& s = studies[n];
    d.heading(3, fmt::format("Study {}: {}", n + 1, s["case"].get<std::string>()));
    d.paragraph({plain("From "), code(s["source"].get<std::string>()),
                 plain(fmt::format(": solid leg, {} elements, refinement ratio {}, {}. Observed order p = ln((f1 - "
                                   "f2)/(f2 - f3))/ln r and the Richardson value f3 + (f3 - f2)/(r^p - 1) over the "
                                   "last three levels (none when the sequence is not monotone), next to the "
                                   "Timoshenko beam model of the same leg.",
                                   s["element"].get<std::string>(), s["ratio"].get<double>(),
                                   s["convention"].get<std::string>()))});
    DocTable t{{{"quantity", "", false}}, {}, {}};
    t.row_headers = true;
    t.attributes = {{"data-convergence", fmt::format("{}", n)}};
    for (const auto& lv : s["levels"]) {
      t.columns.push_back(
          {fmt::format("h = {:.3f} mm, {} DOFs", lv["element_size_m"].get<double>() * 1e3, lv["dofs"].get<long long>()),
           "", true});
    }
    for (const char* c : {"order", "extrapolated", "beam (Timoshenko)", "extrapolated vs beam"})
      t.columns.push_back({c, "", true});
    for (const auto& q : s["quantities"]) {
      ValueRow row;
      row.text(q["name"].get<std::string>());
      // A value the study could not give (null in its JSON: NaN) shows as "–".
      for (const auto& v : q["values"]) row.number(v, "{:.6e}");
      row.number(q["order"], "{:.2f}")
          .number(q["extrapolated"], "{:.6e}")
          .number(q["beam_timoshenko"], "{:.6e}")
          .number(q["relative_difference_to_beam"], "{:+.3e}");
      add_row(t, std::move(row));
    }
    d.table(std::move(t));
    const std::string name = fmt::format("convergence_{}.png", n + 1);
    append_png_figures(d, figures, [&](const std::string& file) { return file == name; });
  }
}

}  // namespace detail

}  // namespace pkm::postproc
