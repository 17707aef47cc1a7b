// The HTML of `pkmfem report` (postproc/report_builder.hpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/text_escape.hpp"
#include "postproc/html_cell.hpp"
#include "postproc/report_builder.hpp"
#include "postproc/report_convergence.hpp"
#include "postproc/report_extrapolation_html.hpp"

namespace pkm::postproc {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::array<const char*, 6> kEntry{"kx", "ky", "kz", "ku", "kv", "kw"};

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += t[(v >> 18) & 63], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

// A table cell with the exact value in data-value and a short rendering.
std::string cell(const json& v, const char* fmt_short = "{:.4g}") {
  if (!v.is_number()) return "<td>&ndash;</td>";
  return html_value_cell(v.get<double>(), fmt_short);
}

std::string percent(double x) {
  return fmt::format("{:.3g} %", 100.0 * x);
}

std::string figure(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  const std::string name = fs::path(path).filename().string();
  return fmt::format(
      "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0} (also .svg in "
      "figures/)</figcaption></figure>\n",
      core::html_escape(name), base64(b.str()));
}

// Plain words for one comparison over one set, from the per-entry statistics.
std::string verdict(const std::string& comp, const json& st, double tolerance) {
  const auto colon = comp.find(':');
  const std::string fe = comp.substr(0, colon), an = comp.substr(colon + 1);
  std::string words;
  std::vector<std::string> holds, rough, fails;
  for (std::size_t d = 0; d < 6; ++d) {
    const json& e = st["diagonal"][d];
    if (e.value("n", 0) == 0) continue;
    const double m = e["max_abs"].get<double>();
    const std::string item = fmt::format("{} (max |difference| {})", kEntry[d], percent(m));
    if (m <= 0.05) {
      holds.push_back(item);
    } else if (m <= 0.20) {
      rough.push_back(item);
    } else {
      fails.push_back(item);
    }
  }
  if (st.value("poses", 0) == 0) return "<p>No pose of this set has both models; nothing to compare.</p>";
  words += fmt::format("<p><b>{}</b> against <b>{}</b> over {} poses: ", core::html_escape(an), core::html_escape(fe),
                       st["poses"].get<int>());
  if (st["max_relative_difference"].get<double>() <= tolerance) {
    words += fmt::format(
        "every significant entry of the 6&times;6 agrees within the tolerance {:.3g} at every pose "
        "(the two models rest on the same assumptions here). ",
        tolerance);
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
  };
  if (!holds.empty()) words += "The " + core::html_escape(an) + " model holds (within 5 %) for " + list(holds) + ". ";
  if (!rough.empty()) words += "It holds only roughly (5&ndash;20 %) for " + list(rough) + ". ";
  if (!fails.empty()) words += "It does not hold (more than 20 % off) for " + list(fails) + ". ";
  words += fmt::format(
      "Over all significant entries, off-diagonal ones included, the largest relative difference is "
      "{}; {} of {} poses have entries outside the tolerance {:.3g}.</p>\n",
      percent(st["max_relative_difference"].get<double>()), st["poses_with_disagreeing_entries"].get<int>(),
      st["poses"].get<int>(), tolerance);
  return words;
}

std::string matrix_table(const std::string& title, const json& k, const char* short_fmt) {
  std::string h = fmt::format("<table class=\"m\"><caption>{}</caption><tr><th></th>", core::html_escape(title));
  for (const char* a : {"x", "y", "z", "u", "v", "w"}) h += fmt::format("<th>{}</th>", a);
  h += "</tr>\n";
  for (std::size_t i = 0; i < 6; ++i) {
    h += fmt::format("<tr><th>{}</th>", std::string("xyzuvw").substr(i, 1));
    for (std::size_t j = 0; j < 6; ++j) h += cell(k[i][j], short_fmt);
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

std::string head(const json& data) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pkmfem batch report: " +
       core::html_escape(data.value("case_name", "")) +
       "</title>\n<style>body{font-family:sans-serif;max-width:1300px;margin:auto;"
       "padding:1em}table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
       "text-align:right}caption{font-weight:bold;text-align:left}img{max-width:100%}figure{margin:1em 0}"
       "code{background:#f3f3f3}</style></head><body>\n";
  h += "<h1>pkmfem batch report: " + core::html_escape(data.value("case_name", "")) + "</h1>\n";
  h += "<p>" + core::html_escape(data.value("description", "")) + "</p>\n";
  return h;
}

std::string store_section(const json& data, const ReportOptions& o) {
  const auto& counts = data["counts"];
  std::string h = "<h2>Store</h2><table id=\"summary\">";
  h += fmt::format("<tr><th>results folder</th><td>{}</td></tr>", core::html_escape(o.store_dir));
  h += fmt::format("<tr><th>case</th><td>{} (hash {})</td></tr>", core::html_escape(data.value("case_path", "")),
                   core::html_escape(data.value("case_hash", "")));
  for (const char* k : {"ok", "partial", "failed", "missing"}) {
    h += fmt::format("<tr><th>poses {}</th><td data-value=\"{}\">{}</td></tr>", k, counts[k].get<int>(),
                     counts[k].get<int>());
  }
  h += fmt::format("<tr><th>models</th><td>{}</td></tr>", core::html_escape(data["models"].dump()));
  h +=
      fmt::format("<tr><th>mean time per pose</th><td>FE {:.3g} ms, analytic {:.3g} ms</td></tr>",
                  1e3 * data["mean_seconds"]["fe"].get<double>(), 1e3 * data["mean_seconds"]["analytic"].get<double>());
  h += "</table>\n";
  return h;
}

// "figures by ... with matplotlib x, numpy y, Python z", from the versions.json beside the figures.
std::string figures_by(const std::vector<std::string>& figures) {
  std::string plot_versions;  // empty: no figures were made
  for (const auto& f : figures) {
    const fs::path v = fs::path(f).parent_path() / "versions.json";
    std::ifstream in(v);
    if (!in) continue;
    try {
      const json j = json::parse(in);
      plot_versions = fmt::format("matplotlib {}, numpy {}, Python {}", j.value("matplotlib", "?"),
                                  j.value("numpy", "?"), j.value("python", "?"));
    } catch (const json::exception&) {
    }
    break;
  }
  return figures.empty()         ? std::string("no figures made")
         : plot_versions.empty() ? std::string("figures by postproc/report_plots.py")
                                 : "figures by postproc/report_plots.py with " + plot_versions;
}

std::string conventions_section(const json& data, const std::vector<std::string>& figures, const ReportOptions& o) {
  std::string h = "<h2>Conventions and versions</h2><ul>";
  if (data["convention"].is_object()) {
    const auto& c = data["convention"];
    h += fmt::format(
        "<li>Every 6&times;6: wrench [F; M] = K [dp; d&theta;] about the {} at ({}) m, frame {}, order {}; "
        "homogenisation {} with a = {} m (divide: every entry in N/m, Eq. 37).</li>",
        core::html_escape(c.value("reference", "")), core::html_escape(c["reference_point_m"].dump()),
        core::html_escape(c.value("frame", "")), core::html_escape(c.value("order", "")),
        core::html_escape(c.value("homogenisation", "")), c.value("characteristic_length_m", 0.0));
  }
  h += "<li>Relative difference of an entry: (FE &minus; analytic) / |analytic|; entries below 1e-6 of the largest are "
       "near zero and reported as 0.</li>";
  h += "<li>Analytic options: " + core::html_escape(data["analytic_options"].dump()) + "</li>";
  h += "<li>FE beam options: " + core::html_escape(data["fe_options"].dump()) + "</li>";
  h += fmt::format("<li>Batch written by pkmfem {}; report by pkmfem {}; {}.</li></ul>\n",
                   core::html_escape(data.value("batch_version", "?")), core::html_escape(o.program_version),
                   core::html_escape(figures_by(figures)));
  return h;
}

// The verdict and the diagonal's statistics of every FE:analytic comparison of a set.
std::string comparison_tables(const json& s, double tol) {
  std::string h;
  for (const auto& [comp, st] : s["statistics"].items()) {
    h += verdict(comp, st, tol);
    h += fmt::format(
        "<table class=\"stats\" data-set=\"{}\" data-comparison=\"{}\"><caption>relative difference "
        "(FE &minus; analytic)/|analytic| of the diagonal, {}</caption><tr><th></th><th>min</th>"
        "<th>max</th><th>mean</th><th>max |.|</th></tr>\n",
        core::html_escape(s["name"].get<std::string>()), core::html_escape(comp), core::html_escape(comp));
    for (std::size_t d = 0; d < 6; ++d) {
      const auto& e = st["diagonal"][d];
      h += fmt::format("<tr><th>{}</th>{}{}{}{}</tr>\n", kEntry[d], cell(e.value("min", json()), "{:.3e}"),
                       cell(e.value("max", json()), "{:.3e}"), cell(e.value("mean", json()), "{:.3e}"),
                       cell(e.value("max_abs", json()), "{:.3e}"));
    }
    h += "</table>\n";
  }
  return h;
}

// Which assumption moves the entries: when the consistent model agrees with an FE model
// (every diagonal entry within 5 %) and the paper's model does not, the difference is the
// paper's own reading of its equations, not the FE modelling.
std::string assumption_notes(const json& s) {
  std::string h;
  for (const auto& [comp, st] : s["statistics"].items()) {
    const auto colon = comp.find(':');
    if (comp.substr(colon + 1) != "analytic_consistent") continue;
    const std::string paper = comp.substr(0, colon) + ":analytic_paper";
    if (!s["statistics"].contains(paper)) continue;
    auto worst = [](const json& x) {
      double m = 0.0;
      for (const auto& e : x["diagonal"]) m = std::max(m, e.value("max_abs", 0.0));
      return m;
    };
    const double wc = worst(st), wp = worst(s["statistics"][paper]);
    if (wc <= 0.05 && wp > 0.05) {
      h += fmt::format(
          "<p>The self-consistent analytic model stays within {} of {} on the diagonal while the "
          "paper's model is up to {} off: over this set the gap between the paper's model and FE comes "
          "from the paper's own equations (the 1/(k&middot;s1) row scaling of Ja in Eq. 36, which "
          "weights the actuation by Ka/(k&middot;s1)&sup2;; docs/analytic.md, \"The self-consistent "
          "variant\"), not from the FE "
          "modelling (Timoshenko shear, joint-spring directions), which moves the entries by at most "
          "{}.</p>\n",
          percent(wc), core::html_escape(comp.substr(0, colon)), percent(wp), percent(wc));
    }
  }
  return h;
}

// The eigenvalue change table of one FE pair of a set ("" when the set has none).
std::string fe_pair_eigenvalues(const json& s, const std::string& pair, const std::string& a, const std::string& b) {
  if (!s.contains("fe_eigenvalue_change") || !s["fe_eigenvalue_change"].contains(pair)) return {};
  std::string erows;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& e = s["fe_eigenvalue_change"][pair][i];
    if (e.value("n", 0) == 0) continue;
    erows += fmt::format("<tr><th>&lambda;{}</th>{}{}{}</tr>\n", i + 1, cell(e["min"], "{:+.3e}"),
                         cell(e["mean"], "{:+.3e}"), cell(e["max"], "{:+.3e}"));
  }
  if (erows.empty()) return {};
  return fmt::format(
      "<table class=\"stats\" data-set=\"{}\" data-fe-pair-eigenvalues=\"{}\"><caption>eigenvalues of {} "
      "vs {}, weakest first: (&lambda;<sub>i</sub>({}) &minus; "
      "&lambda;<sub>i</sub>({}))/|&lambda;<sub>i</sub>({})|"
      "</caption><tr><th></th><th>min</th><th>mean</th><th>max</th></tr>\n{}</table>\n",
      core::html_escape(s["name"].get<std::string>()), core::html_escape(pair), core::html_escape(a),
      core::html_escape(b), core::html_escape(a), core::html_escape(b), core::html_escape(b), erows);
}

// FE vs FE: how far one FE leg is from another (the solid leg from the beam leg), per entry.
std::string fe_pair_tables(const json& s) {
  std::string h;
  for (const auto& [pair, per] : s["fe_statistics"].items()) {
    const auto colon = pair.find(':');
    const std::string a = pair.substr(0, colon), b = pair.substr(colon + 1);
    const auto& names = s["coordinate_names"];
    std::string worst_entry;
    double worst = -1.0;
    std::string rows;
    for (std::size_t d = 0; d < 6; ++d) {
      const auto& e = per[d];
      if (e.value("n", 0) == 0) continue;
      const double m = e["max_abs"].get<double>();
      const auto& q = e["where_q_display"];
      rows += fmt::format("<tr><th>{}</th>{}{}<td>{} = {:.4g}&deg;, {} = {:.4g}&deg;, {} = {:.4g} mm</td></tr>\n",
                          kEntry[d], cell(e["max_abs"], "{:.3e}"), cell(e["mean_abs"], "{:.3e}"),
                          core::html_escape(names[0].get<std::string>()), q[0].get<double>(),
                          core::html_escape(names[1].get<std::string>()), q[1].get<double>(),
                          core::html_escape(names[2].get<std::string>()), q[2].get<double>());
      if (m > worst) {
        worst = m;
        worst_entry = kEntry[d];
      }
    }
    if (rows.empty()) continue;
    h += fmt::format(
        "<p data-fe-pair=\"{}\">Over this set {} differs from {} by at most {} on the diagonal (entry {}); "
        "the table gives per entry the largest and the mean |({} &minus; {})/{}| and the pose of the "
        "largest.</p>\n",
        core::html_escape(pair), core::html_escape(a), core::html_escape(b), percent(worst), worst_entry,
        core::html_escape(a), core::html_escape(b), core::html_escape(b));
    h += fmt::format(
        "<table class=\"stats\" data-set=\"{}\" data-fe-pair=\"{}\"><caption>{} vs {}</caption><tr><th></th>"
        "<th>max |.|</th><th>mean |.|</th><th>where the largest is</th></tr>\n{}</table>\n",
        core::html_escape(s["name"].get<std::string>()), core::html_escape(pair), core::html_escape(a),
        core::html_escape(b), rows);
    h += fe_pair_eigenvalues(s, pair, a, b);
  }
  return h;
}

// Sensitivity: which input dominates each diagonal entry over the set, and how often.
std::string sensitivity_notes(const json& s) {
  if (!s.contains("sensitivity")) return {};
  std::string h;
  for (const auto& [model, sens] : s["sensitivity"].items()) {
    std::string parts;
    for (std::size_t d = 0; d < 6; ++d) {
      std::string best;
      double share = 0.0;
      for (const auto& [sym, v] : sens["dominant_share"][d].items()) {
        if (v.get<double>() > share) share = v.get<double>(), best = sym;
      }
      if (!best.empty()) {
        parts += fmt::format("{}{}: {} ({:.0f} % of the poses)", parts.empty() ? "" : "; ", kEntry[d],
                             core::html_escape(best), 100.0 * share);
      }
    }
    h += fmt::format(
        "<p data-sensitivity=\"{}\">Sensitivity of {} (elasticities (p/K) dK/dp, the pose held): the input "
        "with the largest |elasticity| is, per diagonal entry, {}.{}</p>\n",
        core::html_escape(model), core::html_escape(model), parts,
        sens.contains("spread") ? " The band figure gives the first-order sd(K)/K under " +
                                      core::html_escape(sens["spread"].get<std::string>()) + "."
                                : std::string());
  }
  return h;
}

std::string set_section(const json& s, const std::vector<std::string>& figures, double tol) {
  std::string h =
      fmt::format("<h3>{} ({}, configuration {}, {} poses)</h3>\n", core::html_escape(s["name"].get<std::string>()),
                  core::html_escape(s["kind"].get<std::string>()),
                  core::html_escape(s["configuration"].get<std::string>()), s["poses"].get<int>());
  h += comparison_tables(s, tol);
  h += assumption_notes(s);
  h += fe_pair_tables(s);
  if (s.contains("extrapolation")) h += extrapolation_html(s["name"].get<std::string>(), s["extrapolation"]);
  h += sensitivity_notes(s);
  const std::string prefix = s["name"].get<std::string>() + "_";
  for (const auto& f : figures) {
    const std::string name = fs::path(f).filename().string();
    if (name.rfind(prefix, 0) == 0 && fs::path(f).extension() == ".png") h += figure(f);
  }
  return h;
}

std::string chosen_poses_section(const json& data, const std::vector<std::string>& figures) {
  std::string h = "<h2>The 6&times;6 at chosen poses</h2>\n";
  for (const auto& c : data["chosen"]) {
    const auto& q = c["q_display"];
    const auto& n = c["coordinate_names"];
    h += fmt::format("<h3 id=\"pose-{}-{}\">{} pose {} ({}): {} = {:.6g}&deg;, {} = {:.6g}&deg;, {} = {:.6g} mm</h3>\n",
                     core::html_escape(c["set"].get<std::string>()), c["index"].get<int>(),
                     core::html_escape(c["set"].get<std::string>()), c["index"].get<int>(),
                     core::html_escape(c["why"].get<std::string>()), core::html_escape(n[0].get<std::string>()),
                     q[0].get<double>(), core::html_escape(n[1].get<std::string>()), q[1].get<double>(),
                     core::html_escape(n[2].get<std::string>()), q[2].get<double>());
    h += fmt::format("<div class=\"pose\" data-key=\"{}\">\n", core::html_escape(c["key"].get<std::string>()));
    for (const auto& [m, k] : c["models"].items()) {
      h += "<div data-model=\"" + core::html_escape(m) + "\">" +
           matrix_table(m + " (N/m when homogenised)", k, "{:.4e}") + "</div>";
    }
    for (const auto& [comp, cr] : c["comparisons"].items()) {
      h += "<div data-comparison=\"" + core::html_escape(comp) + "\">" +
           matrix_table("relative difference " + comp, cr["relative_difference"], "{:.2e}") + "</div>";
    }
    h += "</div>\n";
    const std::string fname = fmt::format("pose_{}_{}.png", c["set"].get<std::string>(), c["index"].get<int>());
    for (const auto& f : figures) {
      if (fs::path(f).filename().string() == fname) h += figure(f);
    }
  }
  return h;
}

std::string failures_section(const json& data) {
  std::string h = "<h2>Failures</h2>\n";
  if (data["errors"].empty()) {
    h += "<p>No pose and no model failed.</p>\n";
  } else {
    h += "<table id=\"errors\"><tr><th>set</th><th>index</th><th>model</th><th>error</th></tr>\n";
    for (const auto& e : data["errors"]) {
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td style=\"text-align:left\">{}: {}</td></tr>\n",
                       core::html_escape(e["set"].get<std::string>()), e["index"].get<int>(),
                       core::html_escape(e["error"]["model"].get<std::string>()),
                       core::html_escape(e["error"]["type"].get<std::string>()),
                       core::html_escape(e["error"]["message"].get<std::string>()));
    }
    h += "</table><p>(at most 50 listed; results.csv has every one)</p>\n";
  }
  return h;
}

std::string joint_extraction_section(const json& data) {
  std::string h = "<h2>Joint extraction</h2>\n";
  const json& used = data["joint_stiffnesses_n_per_m"];
  if (!used.is_null()) {
    h += fmt::format(
        "<p>The batch's models used Ksp = <span data-value=\"{:.17g}\">{:.4e}</span> N/m and Krp = "
        "<span data-value=\"{:.17g}\">{:.4e}</span> N/m ({}).</p>\n",
        used["ksp"].get<double>(), used["ksp"].get<double>(), used["krp"].get<double>(), used["krp"].get<double>(),
        data["joint_stiffness_file"].get<std::string>().empty()
            ? std::string("from the case's [physical] section")
            : "from the joint stiffness file " + core::html_escape(data["joint_stiffness_file"].get<std::string>()));
  }
  const json& jx = data["joint_extraction"];
  if (jx.is_null()) {
    h +=
        "<p>No joint-stiffness extraction given: <code>pkmfem joints CASE --out FILE</code> writes one, which a case's "
        "<code>[physical] joint_stiffness_file</code> then uses (and the report shows), or pass <code>--joints "
        "FILE</code>.</p>\n";
  } else {
    h += fmt::format("<p>From <code>{}</code>: {} interface, {}; {} refinement levels, ratio {}.</p>\n",
                     core::html_escape(jx["source"].get<std::string>()),
                     core::html_escape(jx["interface"].get<std::string>()),
                     core::html_escape(jx["loading"].get<std::string>()), jx["levels"].get<int>(),
                     jx["refinement_ratio"].get<double>());
    h += "<table id=\"joint_values\"><tr><th></th><th>extracted (N/m)</th><th>joint, direction</th><th>value</th>"
         "<th>paper (N/m)</th><th>extracted / paper</th></tr>\n";
    for (const char* key : {"ksp", "krp"}) {
      const json& v = jx[key];
      h += fmt::format(
          "<tr><th>{}</th><td data-value=\"{:.17g}\">{:.4e}</td><td>{}, {}</td><td>{}</td>"
          "<td data-value=\"{:.17g}\">{:.3e}</td><td data-value=\"{:.17g}\">{:.3f}</td></tr>\n",
          key == std::string("ksp") ? "Ksp" : "Krp", v["value_n_per_m"].get<double>(), v["value_n_per_m"].get<double>(),
          core::html_escape(v["joint"].get<std::string>()), core::html_escape(v["direction"].get<std::string>()),
          core::html_escape(v["value_source"].get<std::string>()), v["paper_n_per_m"].get<double>(),
          v["paper_n_per_m"].get<double>(), v["ratio_to_paper"].get<double>(), v["ratio_to_paper"].get<double>());
    }
    h += "</table>\n<table id=\"joint_levels\"><tr><th>joint</th><th>direction</th><th>k per level, coarse to fine "
         "(N/m)</th><th>DOFs (finest)</th><th>order</th><th>value used (N/m)</th></tr>\n";
    for (const auto& d : jx["directions"]) {
      std::string ks;
      for (const auto& k : d["k_n_per_m"])
        ks += fmt::format("<span data-value=\"{:.17g}\">{:.4e}</span> ", k.get<double>(), k.get<double>());
      h += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td data-value=\"{:.17g}\">{:.4e} "
          "({})</td></tr>\n",
          core::html_escape(d["joint"].get<std::string>()), core::html_escape(d["direction"].get<std::string>()), ks,
          d["dofs"].empty() ? 0LL : d["dofs"].back().get<long long>(),
          d["observed_order"].is_null() ? std::string("–") : fmt::format("{:.2f}", d["observed_order"].get<double>()),
          d["value_n_per_m"].get<double>(), d["value_n_per_m"].get<double>(),
          core::html_escape(d["value_source"].get<std::string>()));
    }
    h += "</table>\n";
  }
  return h;
}

}  // namespace

std::string report_html(const json& data, const std::vector<std::string>& figures, const std::string& figure_note,
                        const ReportOptions& o) {
  std::string h = head(data);
  h += store_section(data, o);
  h += conventions_section(data, figures, o);
  const double tol = data.value("compare_tolerance", 1e-6);
  h += "<h2>Where the paper's model holds</h2>\n";
  for (const auto& s : data["sets"]) h += set_section(s, figures, tol);
  if (!figure_note.empty()) h += "<p><b>Figures:</b> " + core::html_escape(figure_note) + "</p>\n";
  h += chosen_poses_section(data, figures);
  h += failures_section(data);
  h += "<h2>Mesh convergence</h2>\n";
  if (data["mesh_convergence"].empty()) {
    h += "<p>No mesh-convergence study given: <code>pkmfem convergence CASE --out " + core::html_escape(o.store_dir) +
         "/convergence</code> writes one that the report then shows (or pass <code>--convergence FILE</code>).</p>\n";
  } else {
    h += convergence_html(data["mesh_convergence"], figures, figure);
  }
  h += joint_extraction_section(data);
  h += "<h2>ParaView</h2>\n<p>With <code>[study.outputs] vtk = true</code> the batch writes <code>vtk/&lt;set&gt;.pvd"
       "</code> over the poses of each set; <code>pvpython postproc/paraview/open_results.py " +
       core::html_escape(o.store_dir) + "</code> opens them warped by the displacement of a unit load case.</p>\n";
  h += "</body></html>\n";
  return h;
}

}  // namespace pkm::postproc
