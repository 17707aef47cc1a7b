// The sensitivity report as one document (postproc/document.hpp): sensitivity.md,
// sensitivity.html (with the tornado charts) and the terminal's text.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

// A horizontal bar chart of elasticities (labels[k], values[k]) of the response `name`, the
// largest |value| on top; zeros and NaN left out.
std::string tornado_svg(const std::string& name, const std::vector<std::string>& labels,
                        const std::vector<double>& values) {
  std::vector<std::size_t> shown;
  double emax = 0.0;
  for (std::size_t u = 0; u < values.size(); ++u) {
    if (values[u] == 0.0 || std::isnan(values[u])) continue;
    shown.push_back(u);
    emax = std::max(emax, std::abs(values[u]));
  }
  std::stable_sort(shown.begin(), shown.end(),
                   [&](std::size_t a, std::size_t b) { return std::abs(values[a]) > std::abs(values[b]); });
  const int row = 18, label = 80, half = 180, pad = 70;
  const int width = label + 2 * half + pad, height = row * static_cast<int>(shown.size()) + 30;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"elasticities of {}\">\n",
      width, height, core::html_escape(name));
  const int axis = label + half;
  s += fmt::format("<line x1=\"{0}\" y1=\"4\" x2=\"{0}\" y2=\"{1}\" stroke=\"#444\"/>\n", axis, height - 20);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const auto u = shown[k];
    const double e = values[u];
    const double w = emax > 0.0 ? std::abs(e) / emax * half : 0.0;
    const int y = 6 + row * static_cast<int>(k);
    const double x = e < 0.0 ? axis - w : axis;
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"end\">{}</text>\n", label - 4, y + 12,
                     core::html_escape(labels[u]));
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

// The tornado of one response over the case's inputs.
std::string tornado_svg(const Response& r) {
  std::vector<std::string> labels;
  std::vector<double> values;
  for (const auto& i : input_table()) {
    labels.emplace_back(i.symbol);
    values.push_back(r.elasticity[static_cast<std::size_t>(sensitivity::index(i.input))]);
  }
  return tornado_svg(r.name, labels, values);
}

// The joint solids' inputs of an FE leg with bonded joint solids: one row per input, the
// elasticities of the principal responses; and the tornado of the weakest eigenvalue.
void add_joint_inputs(Document& d, const sensitivity::ModelSensitivity& m) {
  if (m.joint_inputs.empty()) return;
  d.heading(3, "Joint-solid inputs (" + m.model + ")");
  d.paragraph({plain(
      "The joint solids' own inputs: the parts' E and nu and the dimensions of the [joints] solids, "
      "by the adjoint on the bonded joint superelements' recovered fields, or on the contact tangents' "
      "unit-load fields on their frozen active sets with the pairing and the penalty held (the model's method says "
      "which). "
      "Elasticities (p/R) dR/dp; — for a dimension not differentiated (with the housing tilted or its top at or "
      "below the ball's centre: the S ball and neck diameters and the housing top, which have no design "
      "velocity).")});
  DocTable t{{{"symbol", "", false}, {"case key", "", false}, {"value", "", true}, {"SI unit", "", false}}, {}, {}};
  std::vector<std::size_t> shown;
  for (std::size_t r = 0; r < m.responses.size(); ++r) {
    if (!sensitivity::is_principal(m.responses[r])) continue;
    shown.push_back(r);
    t.columns.push_back({m.responses[r].name, "", true});
  }
  for (const auto& j : m.joint_inputs) {
    std::vector<std::string> row{j.input.symbol, j.input.key, fmt::format("{:.6g}", j.input.value_si), j.input.si_unit};
    for (const std::size_t r : shown) {
      const double e = r < j.elasticity.size() ? j.elasticity[r] : std::nan("");
      row.push_back(!m.responses[r].differentiable ? "n/a"
                    : std::isnan(e)                ? "—"
                    : e == 0.0                     ? "0"
                                                   : fmt::format("{:+.3g}", e));
    }
    t.rows.push_back(std::move(row));
  }
  d.table(std::move(t));
  for (std::size_t r = 0; r < m.responses.size(); ++r) {
    if (m.responses[r].name != "lambda1" || !m.responses[r].differentiable) continue;
    std::vector<std::string> labels;
    std::vector<double> values;
    for (const auto& j : m.joint_inputs) {
      labels.push_back(j.input.symbol);
      values.push_back(r < j.elasticity.size() ? j.elasticity[r] : std::nan(""));
    }
    d.figure(tornado_svg("lambda1", labels, values),
             fmt::format("{}: lambda1 = {} {}, elasticities to the joint solids' inputs", m.model,
                         number(m.responses[r].value), m.responses[r].unit));
  }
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
  add_joint_inputs(d, m);
}

void add_bands(Document& d, const sensitivity::ModelUncertainty& m) {
  d.heading(3, "Model " + m.model);
  if (m.drawn_samples == 0)
    d.paragraph({plain("No Monte Carlo: the first order only.")});
  else if (m.failed_samples == 0)
    d.paragraph({plain(fmt::format("Monte Carlo: {} samples.", m.drawn_samples))});
  else
    d.paragraph({plain(fmt::format("Monte Carlo: {} samples drawn, {} of them failed and are left out.",
                                   m.drawn_samples, m.failed_samples))});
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
