// The sensitivity report as one document (postproc/document.hpp): sensitivity.md,
// sensitivity.html (with the tornado charts) and the terminal's text.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/text_escape.hpp"
#include "postproc/sensitivity_report.hpp"
#include "postproc/stiffness_report.hpp"

namespace pkm::postproc {

namespace {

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
  if (std::isnan(e)) return "—";  // an input the model's method does not differentiate
  if (e == 0.0) return "0";
  return fmt::format("{:+.3g}", e);
}

// "Ksp (+0.41), E (+0.33)": the inputs with the largest |elasticity|, up to `count`.
std::string dominant_text(const Response& r, int count) {
  if (!r.differentiable) return "no derivative (repeated eigenvalue)";
  std::string out;
  const auto order = sensitivity::ranked_inputs(r);
  for (int k = 0; k < count; ++k) {
    const auto u = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
    if (r.elasticity[u] == 0.0 || std::isnan(r.elasticity[u])) break;
    out += fmt::format("{}{} ({:+.3g})", out.empty() ? "" : ", ", input_table()[u].symbol, r.elasticity[u]);
  }
  return out.empty() ? "none (no input moves it)" : out;
}

// A horizontal bar chart of one response's non-zero elasticities, largest on top.
std::string tornado_svg(const Response& r) {
  const auto order = sensitivity::ranked_inputs(r);
  std::vector<std::size_t> shown;
  double emax = 0.0;
  for (Input i : order) {
    const auto u = static_cast<std::size_t>(i);
    if (r.elasticity[u] == 0.0 || std::isnan(r.elasticity[u])) continue;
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

void add_inputs(Document& d, const SensitivityReport& r) {
  d.heading(2, "Inputs");
  DocTable t{{{"symbol", "", false}, {"case key", "", false}, {"value", "", true}, {"SI unit", "", false}}, {}, {}};
  for (const auto& i : input_table())
    t.rows.push_back({i.symbol, i.key, fmt::format("{:.6g}", sensitivity::value(r.inputs, i.input)), i.si_unit});
  d.table(std::move(t));
}

void add_model(Document& d, const sensitivity::ModelSensitivity& m) {
  d.heading(2, "Model " + m.model);
  d.paragraph({plain(m.method)});
  d.preformatted(stiffness_convention_text(m.stiffness, m.convention));
  DocTable t{{{"response", "", false}, {"value", "", true}, {"unit", "", false}}, {}, {}};
  for (const auto& i : input_table()) t.columns.push_back({i.symbol, "", true});
  t.columns.push_back({"dominant (largest |e| first)", "", false});
  for (const auto& resp : m.responses) {
    std::vector<std::string> row{resp.name, number(resp.value), resp.unit};
    for (std::size_t u = 0; u < kInputCount; ++u) row.push_back(elasticity_cell(resp, u));
    row.push_back(dominant_text(resp, 3));
    t.rows.push_back(std::move(row));
  }
  d.table(std::move(t));
  for (const auto& resp : m.responses) {
    if (resp.differentiable && sensitivity::is_principal(resp))
      d.figure(tornado_svg(resp), fmt::format("{} = {} {}", resp.name, number(resp.value), resp.unit));
  }
}

void add_bands(Document& d, const sensitivity::ModelUncertainty& m) {
  d.heading(3, "Model " + m.model);
  DocTable t{{{"response", "", false},
              {"at centre", "", true},
              {"1st-order sd", "", true},
              {"1st-order linear range", "", true},
              {"MC mean", "", true},
              {"MC sd", "", true},
              {"MC 95 % range", "", true},
              {"unit", "", false}},
             {},
             {}};
  for (const auto& b : m.bands) {
    const bool mc = b.samples > 0;
    t.rows.push_back({b.name, number(b.centre), number(b.first_order_sd),
                      fmt::format("[{}, {}]", number(b.linear_low), number(b.linear_high)),
                      mc ? number(b.mc_mean) : "-", mc ? number(b.mc_sd) : "-",
                      mc ? fmt::format("[{}, {}]", number(b.mc_p025), number(b.mc_p975)) : "-", b.unit});
  }
  d.table(std::move(t));
}

}  // namespace

Document sensitivity_document(const SensitivityReport& r) {
  Document d;
  d.title = "Sensitivity: " + r.case_name;
  d.heading(1, "Sensitivity of the stiffness: case " + r.case_name);
  d.paragraph({code(r.case_path), plain(", " + r.pose)});
  d.preformatted(sensitivity_conventions_text(r.hold));
  add_inputs(d, r);
  for (const auto& m : r.models) add_model(d, m);
  if (!r.bands.empty()) {
    d.heading(2, "Uncertainty");
    d.preformatted(uncertainty_conventions_text(r.uncertainty));
  }
  for (const auto& m : r.bands) add_bands(d, m);
  return d;
}

}  // namespace pkm::postproc
