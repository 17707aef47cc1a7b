#include "postproc/sensitivity_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/text_escape.hpp"
#include "postproc/stiffness_report.hpp"

namespace pkm::postproc {

namespace {

using sensitivity::info;
using sensitivity::Input;
using sensitivity::input_table;
using sensitivity::kInputCount;
using sensitivity::Response;

std::string number(double v) {
  if (std::isnan(v)) return "n/a";
  return fmt::format("{:.4g}", v);
}

// "n/a": no derivative (a repeated eigenvalue; det and trace(K^-1) of a singular or indefinite K).
std::string elasticity_cell(const Response& r, std::size_t u) {
  if (!r.differentiable) return "n/a";
  const double e = r.elasticity[u];
  if (e == 0.0) return "0";
  return fmt::format("{:+.3g}", e);
}

// "Ksp (e = -0.41), E (+0.33)": the inputs with the largest |elasticity|, up to `count`.
std::string dominant_text(const Response& r, int count) {
  if (!r.differentiable) return "no derivative (repeated eigenvalue)";
  std::string out;
  const auto order = sensitivity::ranked_inputs(r);
  for (int k = 0; k < count; ++k) {
    const auto u = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
    if (r.elasticity[u] == 0.0) break;
    out += fmt::format("{}{} ({:+.3g})", out.empty() ? "" : ", ", input_table()[u].symbol, r.elasticity[u]);
  }
  return out.empty() ? "none (no input moves it)" : out;
}

std::string convention_text(const sensitivity::ModelSensitivity& m) {
  return stiffness_convention_text(m.stiffness, m.convention);
}

bool charted(const Response& r) {
  const std::string& n = r.name;
  const bool diagonal = n.size() == 3 && n[0] == 'K' && n[1] == n[2];
  return r.differentiable && (diagonal || n.rfind("lambda", 0) == 0 || n == "trace_compliance" || n == "ksi");
}

// A horizontal bar chart of one response's non-zero elasticities, largest on top.
std::string tornado_svg(const Response& r) {
  const auto order = sensitivity::ranked_inputs(r);
  std::vector<std::size_t> shown;
  double emax = 0.0;
  for (Input i : order) {
    const auto u = static_cast<std::size_t>(i);
    if (r.elasticity[u] == 0.0) continue;
    shown.push_back(u);
    emax = std::max(emax, std::abs(r.elasticity[u]));
  }
  const int row = 18, label = 60, half = 180, pad = 70;
  const int width = label + 2 * half + pad, height = row * static_cast<int>(shown.size()) + 30;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"elasticities of {}\">\n",
      width, height, core::html_escape(r.name));
  const int axis = label + half;
  s += fmt::format("<line x1=\"{0}\" y1=\"4\" x2=\"{0}\" y2=\"{1}\" stroke=\"#444\"/>\n", axis, height - 20);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const auto u = shown[k];
    const double e = r.elasticity[u];
    const double w = emax > 0.0 ? std::abs(e) / emax * half : 0.0;
    const int y = 6 + row * static_cast<int>(k);
    const double x = e < 0.0 ? axis - w : axis;
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"end\">{}</text>\n", label - 4, y + 12,
                     core::html_escape(input_table()[u].symbol));
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"/>\n", x, y,
                     std::max(w, 0.5), row - 4, e < 0.0 ? "#c0504d" : "#4f81bd");
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">{:+.3g}</text>\n", label + 2 * half + 6, y + 12, e);
  }
  s += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">elasticity (p/R) dR/dp; |max| = "
      "{:.3g}</text>\n",
      axis, height - 6, emax);
  return s + "</svg>\n";
}

std::string distribution_text(const sensitivity::UncertainInput& u) {
  const auto& i = info(u.input);
  if (u.distribution == sensitivity::Distribution::interval) {
    return fmt::format("{} uniform on [{:.6g}, {:.6g}] {}", i.symbol, u.a, u.b, i.si_unit);
  }
  return fmt::format("{} normal, mean {:.6g}, sd {:.6g} {}", i.symbol, u.a, u.b, i.si_unit);
}

std::string uncertainty_conventions(const sensitivity::UncertaintySpec& spec) {
  std::string s = "uncertain inputs (independent; the others at the case's values):\n";
  for (const auto& u : spec.inputs) s += "  " + distribution_text(u) + "\n";
  s += "first order: about the centres (interval midpoints, normal means), sd = sqrt(sum (dR/dp)^2 var p); linear\n"
       "             range R(c) -/+ sum |dR/dp| h (h: interval half-width, 3 sd for a normal)\n";
  s += fmt::format("Monte Carlo: {} seeded samples (seed {}), the model evaluated at each; percentiles 2.5 and 97.5\n",
                   spec.monte_carlo_samples, spec.seed);
  return s;
}

// Rows of the band table: name, centre, first-order sd, linear range, MC mean, sd, 95 % range.
std::vector<std::array<std::string, 8>> band_rows(const sensitivity::ModelUncertainty& m) {
  std::vector<std::array<std::string, 8>> rows;
  for (const auto& b : m.bands) {
    const bool mc = b.samples > 0;
    rows.push_back({b.name, number(b.centre), number(b.first_order_sd),
                    fmt::format("[{}, {}]", number(b.linear_low), number(b.linear_high)), mc ? number(b.mc_mean) : "-",
                    mc ? number(b.mc_sd) : "-",
                    mc ? fmt::format("[{}, {}]", number(b.mc_p025), number(b.mc_p975)) : "-", b.unit});
  }
  return rows;
}

constexpr std::array<const char*, 8> kBandHeader{"response", "at centre", "1st-order sd",  "1st-order linear range",
                                                 "MC mean",  "MC sd",     "MC 95 % range", "unit"};

}  // namespace

std::string sensitivity_conventions_text(sensitivity::PoseHold hold) {
  const std::string held =
      hold == sensitivity::PoseHold::strokes
          ? "held fixed: the three actuator strokes (--hold strokes) and every other input; the\n"
            "            architecture (a, l1, l, L, b, D0) moves the pose q with it (dq = -J^-1 ds/dp, the\n"
            "            forward kinematics differentiated) and the joint frames\n"
          : "held fixed: the pose coordinates q (the platform's independent coordinates; --hold q) and\n"
            "            every other input; the architecture (a, l1, l, L, b, D0) moves the joint frames at\n"
            "            that q (the inverse kinematics differentiated; a pose given by strokes or as the home\n"
            "            is held at its q)\n";
  return held +
         "n/a:        no derivative (a repeated eigenvalue; det, trace(K^-1) of a singular K)\n"
         "derivative: dR/dp per SI unit of the input p (the unit column of the inputs table)\n"
         "elasticity: e = (p/R) dR/dp, the relative change of R per relative change of p (0.1 = 1 % per 10 %)\n"
         "responses:  significant entries of K (|K_ij| >= 1e-6 max|K|, i <= j), eigenvalues of (K + K^T)/2\n"
         "            ascending, det K, trace(K^-1), KSI = lambda_min/lambda_max\n";
}

std::string sensitivity_text(const SensitivityReport& r) {
  std::string s = fmt::format("case {} ({}), {}\n", r.case_name, r.case_path, r.pose);
  s += sensitivity_conventions_text(r.hold);
  s += "\ninputs\n";
  for (const auto& i : input_table()) {
    s +=
        fmt::format("  {:<7} {:<48} {:>12.6g} {}\n", i.symbol, i.key, sensitivity::value(r.inputs, i.input), i.si_unit);
  }
  for (const auto& m : r.models) {
    s += fmt::format("\nmodel {}: {}\n{}", m.model, m.method, convention_text(m));
    s += fmt::format("elasticities\n  {:<17} {:>11} {:<9}", "response", "value", "unit");
    for (const auto& i : input_table()) s += fmt::format(" {:>8}", i.symbol);
    s += "\n";
    for (const auto& resp : m.responses) {
      s += fmt::format("  {:<17} {:>11} {:<9}", resp.name, number(resp.value),
                       resp.unit.size() > 9 ? resp.unit.substr(0, 9) : resp.unit);
      for (std::size_t u = 0; u < kInputCount; ++u) s += fmt::format(" {:>8}", elasticity_cell(resp, u));
      s += "\n";
    }
    s += "dominant inputs (largest |elasticity| first)\n";
    for (const auto& resp : m.responses) s += fmt::format("  {:<17} {}\n", resp.name, dominant_text(resp, 3));
  }
  if (!r.bands.empty()) s += "\nuncertainty\n" + uncertainty_conventions(r.uncertainty);
  for (const auto& m : r.bands) {
    s += fmt::format("model {}\n", m.model);
    s += fmt::format("  {:<17} {:>11} {:>12} {:>25} {:>11} {:>11} {:>25} {}\n", kBandHeader[0], kBandHeader[1],
                     kBandHeader[2], kBandHeader[3], kBandHeader[4], kBandHeader[5], kBandHeader[6], kBandHeader[7]);
    for (const auto& row : band_rows(m)) {
      s += fmt::format("  {:<17} {:>11} {:>12} {:>25} {:>11} {:>11} {:>25} {}\n", row[0], row[1], row[2], row[3],
                       row[4], row[5], row[6], row[7]);
    }
  }
  return s;
}

nlohmann::json sensitivity_json(const SensitivityReport& r) {
  nlohmann::json j;
  j["case"] = r.case_name;
  j["case_path"] = r.case_path;
  j["pose"] = r.pose;
  j["conventions"] = sensitivity_conventions_text(r.hold);
  j["hold"] = sensitivity::to_string(r.hold);
  j["inputs"] = nlohmann::json::array();
  for (const auto& i : input_table()) {
    j["inputs"].push_back({{"key", i.key},
                           {"symbol", i.symbol},
                           {"si_unit", i.si_unit},
                           {"value", sensitivity::value(r.inputs, i.input)}});
  }
  j["models"] = nlohmann::json::array();
  for (const auto& m : r.models) {
    nlohmann::json jm{{"model", m.model}, {"method", m.method}, {"convention", convention_text(m)}};
    jm["responses"] = nlohmann::json::array();
    for (const auto& resp : m.responses) {
      nlohmann::json d = nlohmann::json::object(), e = nlohmann::json::object();
      for (std::size_t u = 0; u < kInputCount; ++u) {
        const char* key = input_table()[u].key;
        d[key] = resp.differentiable ? nlohmann::json(resp.derivative[u]) : nlohmann::json(nullptr);
        e[key] = resp.differentiable ? nlohmann::json(resp.elasticity[u]) : nlohmann::json(nullptr);
      }
      nlohmann::json ranking = nlohmann::json::array();
      for (Input i : sensitivity::ranked_inputs(resp)) ranking.push_back(info(i).key);
      jm["responses"].push_back({{"name", resp.name},
                                 {"unit", resp.unit},
                                 {"value", std::isfinite(resp.value) ? nlohmann::json(resp.value) : nullptr},
                                 {"differentiable", resp.differentiable},
                                 {"derivative", d},
                                 {"elasticity", e},
                                 {"ranking", ranking}});
    }
    j["models"].push_back(jm);
  }
  if (!r.bands.empty()) {
    nlohmann::json u = nlohmann::json::array();
    for (const auto& in : r.uncertainty.inputs) {
      u.push_back({{"key", info(in.input).key},
                   {"distribution", in.distribution == sensitivity::Distribution::interval ? "interval" : "normal"},
                   {"a_si", in.a},
                   {"b_si", in.b}});
    }
    j["uncertainty"] = {{"inputs", u},
                        {"monte_carlo_samples", r.uncertainty.monte_carlo_samples},
                        {"seed", r.uncertainty.seed},
                        {"conventions", uncertainty_conventions(r.uncertainty)},
                        {"models", nlohmann::json::array()}};
    for (const auto& m : r.bands) {
      nlohmann::json jb = nlohmann::json::array();
      for (const auto& b : m.bands) {
        jb.push_back({{"name", b.name},
                      {"unit", b.unit},
                      {"centre", b.centre},
                      {"first_order_sd", b.first_order_sd},
                      {"linear_low", b.linear_low},
                      {"linear_high", b.linear_high},
                      {"samples", b.samples},
                      {"mc_mean", b.mc_mean},
                      {"mc_sd", b.mc_sd},
                      {"mc_p025", b.mc_p025},
                      {"mc_p975", b.mc_p975},
                      {"mc_min", b.mc_min},
                      {"mc_max", b.mc_max}});
      }
      j["uncertainty"]["models"].push_back({{"model", m.model}, {"bands", jb}});
    }
  }
  return j;
}

std::string sensitivity_markdown(const SensitivityReport& r) {
  std::string s = fmt::format("# Sensitivity of the stiffness: case {}\n\n`{}`, {}\n\n```\n{}```\n\n## Inputs\n\n",
                              r.case_name, r.case_path, r.pose, sensitivity_conventions_text(r.hold));
  s += "| symbol | case key | value | SI unit |\n|---|---|---|---|\n";
  for (const auto& i : input_table()) {
    s +=
        fmt::format("| {} | `{}` | {:.6g} | {} |\n", i.symbol, i.key, sensitivity::value(r.inputs, i.input), i.si_unit);
  }
  for (const auto& m : r.models) {
    s += fmt::format("\n## Model {}\n\n{}\n\n```\n{}```\n\n| response | value | unit |", m.model, m.method,
                     convention_text(m));
    for (const auto& i : input_table()) s += fmt::format(" {} |", i.symbol);
    s += " dominant |\n|---|---|---|";
    for (std::size_t u = 0; u < kInputCount; ++u) s += "---|";
    s += "---|\n";
    for (const auto& resp : m.responses) {
      s += fmt::format("| {} | {} | {} |", resp.name, number(resp.value), resp.unit);
      for (std::size_t u = 0; u < kInputCount; ++u) s += fmt::format(" {} |", elasticity_cell(resp, u));
      s += fmt::format(" {} |\n", dominant_text(resp, 2));
    }
  }
  if (!r.bands.empty()) s += "\n## Uncertainty\n\n```\n" + uncertainty_conventions(r.uncertainty) + "```\n";
  for (const auto& m : r.bands) {
    s += fmt::format("\n### Model {}\n\n|", m.model);
    for (const char* h : kBandHeader) s += fmt::format(" {} |", h);
    s += "\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : band_rows(m)) {
      s += "|";
      for (const auto& cell : row) s += fmt::format(" {} |", cell);
      s += "\n";
    }
  }
  return s;
}

std::string sensitivity_html(const SensitivityReport& r) {
  std::string s = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Sensitivity: {}</title>\n"
      "<style>body{{font-family:sans-serif;max-width:70em;margin:1em auto}}table{{border-collapse:collapse}}"
      "td,th{{border:1px solid #bbb;padding:2px 6px;text-align:right}}figure{{display:inline-block;margin:0.5em}}"
      "pre{{background:#f4f4f4;padding:0.5em}}</style></head><body>\n"
      "<h1>Sensitivity of the stiffness: case {}</h1>\n<p><code>{}</code>, {}</p>\n<pre>{}</pre>\n",
      core::html_escape(r.case_name), core::html_escape(r.case_name), core::html_escape(r.case_path),
      core::html_escape(r.pose), core::html_escape(sensitivity_conventions_text(r.hold)));
  s += "<h2>Inputs</h2>\n<table><tr><th>symbol</th><th>case key</th><th>value</th><th>SI unit</th></tr>\n";
  for (const auto& i : input_table()) {
    s += fmt::format("<tr><td>{}</td><td><code>{}</code></td><td>{:.6g}</td><td>{}</td></tr>\n",
                     core::html_escape(i.symbol), core::html_escape(i.key), sensitivity::value(r.inputs, i.input),
                     core::html_escape(i.si_unit));
  }
  s += "</table>\n";
  for (const auto& m : r.models) {
    s += fmt::format(
        "<h2>Model {}</h2>\n<p>{}</p>\n<pre>{}</pre>\n<table><tr><th>response</th><th>value</th>"
        "<th>unit</th>",
        core::html_escape(m.model), core::html_escape(m.method), core::html_escape(convention_text(m)));
    for (const auto& i : input_table()) s += fmt::format("<th>{}</th>", core::html_escape(i.symbol));
    s += "</tr>\n";
    for (const auto& resp : m.responses) {
      s += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td>", core::html_escape(resp.name), number(resp.value),
                       core::html_escape(resp.unit));
      for (std::size_t u = 0; u < kInputCount; ++u) s += fmt::format("<td>{}</td>", elasticity_cell(resp, u));
      s += "</tr>\n";
    }
    s += "</table>\n<h3>Tornado charts of the elasticities</h3>\n";
    for (const auto& resp : m.responses) {
      if (!charted(resp)) continue;
      s += fmt::format("<figure>{}<figcaption>{} = {} {}</figcaption></figure>\n", tornado_svg(resp),
                       core::html_escape(resp.name), number(resp.value), core::html_escape(resp.unit));
    }
  }
  if (!r.bands.empty()) {
    s +=
        fmt::format("<h2>Uncertainty</h2>\n<pre>{}</pre>\n", core::html_escape(uncertainty_conventions(r.uncertainty)));
  }
  for (const auto& m : r.bands) {
    s += fmt::format("<h3>Model {}</h3>\n<table><tr>", core::html_escape(m.model));
    for (const char* h : kBandHeader) s += fmt::format("<th>{}</th>", core::html_escape(h));
    s += "</tr>\n";
    for (const auto& row : band_rows(m)) {
      s += "<tr>";
      for (const auto& cell : row) s += fmt::format("<td>{}</td>", core::html_escape(cell));
      s += "</tr>\n";
    }
    s += "</table>\n";
  }
  return s + "</body></html>\n";
}

}  // namespace pkm::postproc
