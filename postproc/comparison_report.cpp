#include "postproc/comparison_report.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/text_escape.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::postproc {

namespace {

std::string entry_name(int i, int j) {
  return fmt::format("K{}{}", i + 1, j + 1);
}

std::string entry_verdict(const EntryComparison& e) {
  if (e.near_zero) return e.agrees ? "near zero, agrees" : "near zero, DIFFERS";
  return e.agrees ? "agrees" : "DIFFERS";
}

// Rows of the entry table (upper triangle: the matrices are symmetric).
template <class Row>
void for_each_upper_entry(const StiffnessComparison& c, Row&& row) {
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) row(i, j, c.entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
}

// "" for a step measured from the step before, else " (from BASE)".
std::string from_note(const StepEffect& e) {
  return e.from_previous ? std::string() : " (from " + e.relative_to + ")";
}

std::string why_paragraph(const std::vector<StepEffect>& effects) {
  std::string s;
  for (const auto& e : effects) {
    s += fmt::format("- **{}**{}: {}. ", e.label, e.from_previous ? "" : " (from **" + e.relative_to + "**)",
                     e.assumption);
    if (e.moved.empty()) {
      s += "No entry moves by more than 0.1 %.\n";
    } else {
      s += fmt::format("Largest relative change {:.3g} %; moved: {}.\n", 100.0 * e.max_relative_change,
                       fmt::join(e.moved, ", "));
    }
  }
  return s;
}

}  // namespace

std::vector<StepEffect> chain_effects(const std::vector<ChainEntry>& chain, double threshold) {
  std::vector<StepEffect> out;
  auto ascending_eigenvalues = [](const Matrix6& k) {
    const Eigen::Matrix<double, 6, 1> v = symmetric_eigenvalues(k);
    std::array<double, 6> a{};
    for (int i = 0; i < 6; ++i) a[static_cast<std::size_t>(i)] = v[i];
    return a;
  };
  for (std::size_t s = 1; s < chain.size(); ++s) {
    std::size_t base = s - 1;
    if (!chain[s].relative_to.empty()) {
      while (base > 0 && chain[base].label != chain[s].relative_to) --base;
      if (chain[base].label != chain[s].relative_to) {
        throw core::Error(core::ErrorKind::internal, fmt::format("assumption chain: step {} names base {}, which is "
                                                                 "not an earlier step",
                                                                 chain[s].label, chain[s].relative_to));
      }
    }
    const Matrix6& prev = chain[base].stiffness;
    const Matrix6& cur = chain[s].stiffness;
    const double big = std::max(prev.cwiseAbs().maxCoeff(), cur.cwiseAbs().maxCoeff());
    StepEffect e{chain[s].label, chain[s].assumption, chain[base].label, base == s - 1, 0.0, {}};
    std::vector<std::pair<double, std::string>> moved;
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) {
        const double a = prev(i, j), b = cur(i, j);
        if (std::max(std::abs(a), std::abs(b)) < 1e-6 * big) continue;
        const double rel = std::abs(a) > 0 ? (b - a) / std::abs(a) : std::numeric_limits<double>::infinity();
        e.max_relative_change = std::max(e.max_relative_change, std::abs(rel));
        if (std::abs(rel) > threshold)
          moved.emplace_back(std::abs(rel), fmt::format("{} {:+.3g}%", entry_name(i, j), 100.0 * rel));
      }
    }
    std::sort(moved.begin(), moved.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (std::size_t k = 0; k < std::min<std::size_t>(moved.size(), 8); ++k) e.moved.push_back(moved[k].second);
    const std::array<double, 6> before = ascending_eigenvalues(prev);
    e.eigenvalues = ascending_eigenvalues(cur);
    for (std::size_t k = 0; k < 6; ++k) e.eigenvalue_change[k] = (e.eigenvalues[k] - before[k]) / std::abs(before[k]);
    out.push_back(std::move(e));
  }
  return out;
}

nlohmann::json comparison_json(const ComparisonContext& ctx, const StiffnessComparison& c) {
  using nlohmann::json;
  json j;
  j["case"] = {{"name", ctx.case_name}, {"path", ctx.case_path}};
  j["pose"] = ctx.pose;
  j["fe_model"] = ctx.fe_model;
  j["analytic_model"] = ctx.analytic_model;
  j["convention"] = ctx.convention;
  j["units"] = ctx.units;
  j["order"] = "x, y, z, u, v, w: forces then moments, translations then rotations";
  j["tolerance"] = {{"relative", c.options.relative_tolerance}, {"significance", c.options.significance}};
  j["fe"] = {{"stiffness", matrix_json(c.fe)},
             {"dofs", ctx.fe_dofs},
             {"seconds", ctx.fe_seconds},
             {"symmetry_error", c.fe_symmetry_error},
             {"condensation_symmetry_error", ctx.fe_symmetry_error},
             {"equilibrium_residual", ctx.fe_equilibrium_residual},
             {"min_eigenvalue", c.fe_min_eigenvalue},
             {"positive_definite", c.fe_min_eigenvalue > 0}};
  j["analytic"] = {{"stiffness", matrix_json(c.analytic)}};
  json entries = json::array();
  for_each_upper_entry(c, [&](int r, int col, const EntryComparison& e) {
    entries.push_back({{"entry", entry_name(r, col)},
                       {"fe", e.fe},
                       {"analytic", e.analytic},
                       {"absolute_difference", e.absolute_difference},
                       {"relative_difference", e.relative_difference},
                       {"near_zero", e.near_zero},
                       {"agrees", e.agrees}});
  });
  j["entries"] = entries;
  j["summary"] = {{"significant_entries", c.significant_entries},
                  {"disagreeing_entries", c.disagreeing_entries},
                  {"max_relative_difference", c.max_relative_difference},
                  {"all_agree", c.all_agree()}};
  json eig = json::array();
  for (int k = 0; k < 6; ++k) {
    const int p = c.eigen.paired[static_cast<std::size_t>(k)];
    eig.push_back({{"fe_value", c.eigen.fe_values[k]},
                   {"fe_vector",
                    {c.eigen.fe_vectors(0, k), c.eigen.fe_vectors(1, k), c.eigen.fe_vectors(2, k),
                     c.eigen.fe_vectors(3, k), c.eigen.fe_vectors(4, k), c.eigen.fe_vectors(5, k)}},
                   {"paired_analytic_value", c.eigen.analytic_values[p]},
                   {"alignment", c.eigen.alignment[k]}});
  }
  j["eigen"] = eig;
  json chain = json::array();
  for (const auto& s : ctx.chain)
    chain.push_back({{"label", s.label}, {"assumption", s.assumption}, {"stiffness", matrix_json(s.stiffness)}});
  j["assumption_chain"] = chain;
  json effects = json::array();
  for (const auto& e : chain_effects(ctx.chain)) {
    effects.push_back({{"label", e.label},
                       {"relative_to", e.relative_to},
                       {"max_relative_change", e.max_relative_change},
                       {"moved", e.moved},
                       {"eigenvalues", e.eigenvalues},
                       {"eigenvalue_relative_change", e.eigenvalue_change}});
  }
  j["chain_effects"] = effects;
  j["files"] = ctx.files;
  return j;
}

std::string comparison_text(const ComparisonContext& ctx, const StiffnessComparison& c) {
  std::string s = fmt::format(
      "FE vs analytic stiffness — case {} ({})\npose: {}\nFE: {} ({} DOFs, {:.3f} ms, symmetry {:.1e}, equilibrium "
      "residual {:.1e}, min eigenvalue {:.4g})\nanalytic: {}\nconvention: {}\nunits: {}\n\n",
      ctx.case_name, ctx.case_path, ctx.pose, ctx.fe_model, ctx.fe_dofs, ctx.fe_seconds * 1e3, c.fe_symmetry_error,
      ctx.fe_equilibrium_residual, c.fe_min_eigenvalue, ctx.analytic_model, ctx.convention, ctx.units);
  s += fmt::format("{:<5} {:>15} {:>15} {:>13} {:>11}  {}\n", "entry", "FE", "analytic", "FE-analytic", "relative",
                   "verdict");
  for_each_upper_entry(c, [&](int i, int j, const EntryComparison& e) {
    s += fmt::format("{:<5} {:>15.6e} {:>15.6e} {:>13.3e} {:>11}  {}\n", entry_name(i, j), e.fe, e.analytic,
                     e.absolute_difference, e.near_zero ? "-" : fmt::format("{:+.3e}", e.relative_difference),
                     entry_verdict(e));
  });
  s += fmt::format("\n{} of {} significant entries agree within {:.1e} (largest relative difference {:.3e})\n",
                   c.significant_entries - (c.disagreeing_entries), c.significant_entries, c.options.relative_tolerance,
                   c.max_relative_difference);
  s += "\neigenvalues (ascending)   FE            analytic(paired)  alignment |v_fe . v_an|\n";
  for (int k = 0; k < 6; ++k) {
    s += fmt::format("  {}                     {:>12.5e}  {:>12.5e}      {:.6f}\n", k + 1, c.eigen.fe_values[k],
                     c.eigen.analytic_values[c.eigen.paired[static_cast<std::size_t>(k)]], c.eigen.alignment[k]);
  }
  if (!ctx.chain.empty()) {
    s += "\nwhere they differ and why (each step changes one assumption):\n";
    for (const auto& e : chain_effects(ctx.chain)) {
      s += fmt::format("  {:<40} max change {:>9.3g} %  {}{}\n", e.label, 100.0 * e.max_relative_change,
                       fmt::join(e.moved, ", "), from_note(e));
    }
    s += "\neigenvalues of each step (ascending; change from the step before or the one named, weakest paired with "
         "weakest):\n";
    for (const auto& e : chain_effects(ctx.chain)) {
      s += fmt::format("  {:<40}", e.label);
      for (std::size_t k = 0; k < 6; ++k)
        s += fmt::format(" {:>10.4e} ({:+8.3f}%)", e.eigenvalues[k], 100.0 * e.eigenvalue_change[k]);
      s += from_note(e) + "\n";
    }
  }
  for (const auto& f : ctx.files) s += fmt::format("wrote {}\n", f);
  return s;
}

std::string comparison_markdown(const ComparisonContext& ctx, const StiffnessComparison& c) {
  std::string s = fmt::format("# FE vs analytic stiffness: {}\n\n", ctx.case_name);
  s += fmt::format(
      "- case: `{}`\n- pose: {}\n- FE model: {} ({} DOFs, {:.3f} ms)\n- analytic model: {}\n"
      "- convention: {}\n- units: {}\n- order: x, y, z, u, v, w (forces then moments)\n"
      "- FE checks: symmetry {:.1e}, equilibrium residual {:.1e}, smallest eigenvalue {:.4g} ({})\n"
      "- tolerance: an entry agrees when |FE − analytic| ≤ {:.1e} |analytic|; entries below {:.0e} of "
      "the largest are near zero\n\n",
      ctx.case_path, ctx.pose, ctx.fe_model, ctx.fe_dofs, ctx.fe_seconds * 1e3, ctx.analytic_model, ctx.convention,
      ctx.units, c.fe_symmetry_error, ctx.fe_equilibrium_residual, c.fe_min_eigenvalue,
      c.fe_min_eigenvalue > 0 ? "positive definite" : "NOT positive definite", c.options.relative_tolerance,
      c.options.significance);
  s += fmt::format("**{} of {} significant entries agree** (largest relative difference {:.3e}).\n\n",
                   c.significant_entries - c.disagreeing_entries, c.significant_entries, c.max_relative_difference);
  s += "| entry | FE | analytic | FE − analytic | relative | verdict |\n|---|---:|---:|---:|---:|---|\n";
  for_each_upper_entry(c, [&](int i, int j, const EntryComparison& e) {
    s += fmt::format("| {} | {:.6e} | {:.6e} | {:.3e} | {} | {} |\n", entry_name(i, j), e.fe, e.analytic,
                     e.absolute_difference, e.near_zero ? "–" : fmt::format("{:+.3e}", e.relative_difference),
                     entry_verdict(e));
  });
  s += "\n## Eigenvalues and eigenvectors\n\n| # | FE eigenvalue | paired analytic eigenvalue | alignment "
       "\\|v_FE·v_an\\| | FE eigenvector (x y z u v w) |\n|---|---:|---:|---:|---|\n";
  for (int k = 0; k < 6; ++k) {
    const auto v = c.eigen.fe_vectors.col(k);
    s += fmt::format("| {} | {:.5e} | {:.5e} | {:.6f} | {:+.3f} {:+.3f} {:+.3f} {:+.3f} {:+.3f} {:+.3f} |\n", k + 1,
                     c.eigen.fe_values[k], c.eigen.analytic_values[c.eigen.paired[static_cast<std::size_t>(k)]],
                     c.eigen.alignment[k], v[0], v[1], v[2], v[3], v[4], v[5]);
  }
  if (!ctx.chain.empty()) {
    s += "\n## Where they differ and why\n\nFrom the paper's model to the physical FE beam model, one assumption at a "
         "time (all in the convention above):\n\n";
    s += why_paragraph(chain_effects(ctx.chain));
    s += "\n| entry |";
    for (const auto& st : ctx.chain) s += fmt::format(" {} |", st.label);
    s += "\n|---|";
    for (std::size_t k = 0; k < ctx.chain.size(); ++k) s += "---:|";
    s += "\n";
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) {
        s += fmt::format("| {} |", entry_name(i, j));
        for (const auto& st : ctx.chain) s += fmt::format(" {:.5e} |", st.stiffness(i, j));
        s += "\n";
      }
    }
    s += "\nEigenvalues of each step, ascending (of the symmetric part), with the change from the step before or the "
         "one named "
         "(the weakest paired with the weakest):\n\n| step | λ1 | λ2 | λ3 | λ4 | λ5 | λ6 "
         "|\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& e : chain_effects(ctx.chain)) {
      s += fmt::format("| {}{} |", e.label, from_note(e));
      for (std::size_t k = 0; k < 6; ++k)
        s += fmt::format(" {:.4e} ({:+.3f} %) |", e.eigenvalues[k], 100.0 * e.eigenvalue_change[k]);
      s += "\n";
    }
  }
  if (!ctx.files.empty()) {
    s += "\n## Files\n\n";
    for (const auto& f : ctx.files) s += fmt::format("- `{}`\n", f);
  }
  return s;
}

std::string comparison_html(const ComparisonContext& ctx, const StiffnessComparison& c) {
  auto esc = [](const std::string& in) { return core::html_escape(in); };
  std::string s =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>pkmfem comparison " + esc(ctx.case_name) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}table{border-collapse:"
      "collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}td:first-child{text-align:left}"
      ".bad{background:#fdd}.ok{background:#dfd}</style></head><body>\n";
  s += "<h1>FE vs analytic stiffness: " + esc(ctx.case_name) + "</h1>\n<ul>";
  for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{{"case", ctx.case_path},
                                                                             {"pose", ctx.pose},
                                                                             {"FE model", ctx.fe_model},
                                                                             {"analytic model", ctx.analytic_model},
                                                                             {"convention", ctx.convention},
                                                                             {"units", ctx.units}}) {
    s += "<li><b>" + k + "</b>: " + esc(v) + "</li>";
  }
  s += fmt::format(
      "<li><b>FE checks</b>: symmetry {:.1e}, equilibrium residual {:.1e}, smallest eigenvalue {:.4g}</li>"
      "</ul>\n<p><b>{} of {} significant entries agree</b> within {:.1e} (largest relative difference "
      "{:.3e}).</p>\n",
      c.fe_symmetry_error, ctx.fe_equilibrium_residual, c.fe_min_eigenvalue,
      c.significant_entries - c.disagreeing_entries, c.significant_entries, c.options.relative_tolerance,
      c.max_relative_difference);
  s += "<table><tr><th>entry</th><th>FE</th><th>analytic</th><th>FE − "
       "analytic</th><th>relative</th><th>verdict</th></tr>\n";
  for_each_upper_entry(c, [&](int i, int j, const EntryComparison& e) {
    s += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{:.6e}</td><td>{:.6e}</td><td>{:.3e}</td><td>{}</td><td>{}</td></tr>\n",
        e.agrees ? "ok" : "bad", entry_name(i, j), e.fe, e.analytic, e.absolute_difference,
        e.near_zero ? "–" : fmt::format("{:+.3e}", e.relative_difference), entry_verdict(e));
  });
  s += "</table>\n<h2>Eigenvalues</h2>\n<table><tr><th>#</th><th>FE</th><th>analytic "
       "(paired)</th><th>alignment</th></tr>\n";
  for (int k = 0; k < 6; ++k) {
    s += fmt::format("<tr><td>{}</td><td>{:.5e}</td><td>{:.5e}</td><td>{:.6f}</td></tr>\n", k + 1, c.eigen.fe_values[k],
                     c.eigen.analytic_values[c.eigen.paired[static_cast<std::size_t>(k)]], c.eigen.alignment[k]);
  }
  s += "</table>\n";
  if (!ctx.chain.empty()) {
    s += "<h2>Where they differ and why</h2>\n<ul>\n";
    for (const auto& e : chain_effects(ctx.chain)) {
      std::vector<std::string> eig;
      for (std::size_t k = 0; k < 6; ++k) eig.push_back(fmt::format("{:+.3g} %", 100.0 * e.eigenvalue_change[k]));
      s += fmt::format("<li><b>{}</b>{}: {}. Largest change {:.3g} %{}; eigenvalues, weakest first: {}</li>\n",
                       esc(e.label), esc(from_note(e)), esc(e.assumption), 100.0 * e.max_relative_change,
                       e.moved.empty() ? std::string() : "; moved: " + esc(fmt::format("{}", fmt::join(e.moved, ", "))),
                       esc(fmt::format("{}", fmt::join(eig, ", "))));
    }
    s += "</ul>\n";
  }
  s += "</body></html>\n";
  return s;
}

}  // namespace pkm::postproc
