// One pose set of the batch report (postproc/detail/report_sections.hpp): where the analytic
// models hold against FE over the set, in words and in tables of the diagonal's relative
// differences.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "postproc/detail/report_sections.hpp"
#include "postproc/report_figures.hpp"

namespace pkm::postproc::detail {

using nlohmann::json;

namespace {

constexpr std::array<const char*, 6> kEntry{"kx", "ky", "kz", "ku", "kv", "kw"};

std::string listed(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i > 0 ? ", " : "") + items[i];
  return s;
}

// Plain words for one comparison over one set, from the per-entry statistics: per diagonal
// entry, whether the analytic model holds (within 5 %), roughly (5–20 %) or not.
Inline verdict(const std::string& comp, const json& st, double tolerance) {
  if (st.value("poses", 0) == 0) return {plain("No pose of this set has both models; nothing to compare.")};
  const auto colon = comp.find(':');
  const std::string fe = comp.substr(0, colon), an = comp.substr(colon + 1);
  std::vector<std::string> holds, rough, fails;
  for (std::size_t d = 0; d < 6; ++d) {
    const json& e = st["diagonal"][d];
    if (e.value("n", 0) == 0) continue;
    const double m = e["max_abs"].get<double>();
    const std::string item = fmt::format("{} (max |difference| {})", kEntry[d], percent(m));
    (m <= 0.05 ? holds : m <= 0.20 ? rough : fails).push_back(item);
  }
  std::string words = fmt::format(" over {} poses: ", st["poses"].get<int>());
  if (st["max_relative_difference"].get<double>() <= tolerance) {
    words += fmt::format(
        "every significant entry of the 6×6 agrees within the tolerance {:.3g} at every pose (the two models rest on "
        "the same assumptions here). ",
        tolerance);
  }
  if (!holds.empty()) words += fmt::format("The {} model holds (within 5 %) for {}. ", an, listed(holds));
  if (!rough.empty()) words += fmt::format("It holds only roughly (5–20 %) for {}. ", listed(rough));
  if (!fails.empty()) words += fmt::format("It does not hold (more than 20 % off) for {}. ", listed(fails));
  words += fmt::format(
      "Over all significant entries, off-diagonal ones included, the largest relative difference is {}; {} of {} "
      "poses have entries outside the tolerance {:.3g}.",
      percent(st["max_relative_difference"].get<double>()), st["poses_with_disagreeing_entries"].get<int>(),
      st["poses"].get<int>(), tolerance);
  return {strong(an), plain(" against "), strong(fe), plain(words)};
}

// The verdict and the diagonal's statistics of every FE:analytic comparison of a set.
void append_comparisons(Document& d, const json& s, double tolerance) {
  for (const auto& [comp, st] : s["statistics"].items()) {
    d.paragraph(verdict(comp, st, tolerance));
    DocTable t{
        {{"", "", false}, {"min", "", true}, {"max", "", true}, {"mean", "", true}, {"max |.|", "", true}}, {}, {}};
    t.caption = fmt::format("relative difference (FE − analytic)/|analytic| of the diagonal, {}", comp);
    t.row_headers = true;
    t.attributes = {{"data-set", s["name"].get<std::string>()}, {"data-comparison", comp}};
    for (std::size_t k = 0; k < 6; ++k) {
      const json& e = st["diagonal"][k];
      ValueRow row;
      row.text(kEntry[k]);
      for (const char* stat : {"min", "max", "mean", "max_abs"}) row.number(e.value(stat, json()), "{:.3e}");
      add_row(t, std::move(row));
    }
    d.table(std::move(t));
  }
}

double worst_diagonal(const json& st) {
  double m = 0.0;
  for (const auto& e : st["diagonal"]) m = std::max(m, e.value("max_abs", 0.0));
  return m;
}

// Which assumption moves the entries: when the consistent model agrees with an FE model
// (every diagonal entry within 5 %) and the paper's model does not, the difference is the
// paper's own reading of its equations, not the FE modelling.
void append_assumption_notes(Document& d, const json& s) {
  for (const auto& [comp, st] : s["statistics"].items()) {
    const auto colon = comp.find(':');
    if (comp.substr(colon + 1) != "analytic_consistent") continue;
    const std::string paper = comp.substr(0, colon) + ":analytic_paper";
    if (!s["statistics"].contains(paper)) continue;
    const double wc = worst_diagonal(st), wp = worst_diagonal(s["statistics"][paper]);
    if (wc > 0.05 || wp <= 0.05) continue;
    d.paragraph({plain(fmt::format(
        "The self-consistent analytic model stays within {} of {} on the diagonal while the paper's model is up to "
        "{} off: over this set the gap between the paper's model and FE comes from the paper's own equations (the "
        "1/(k·s1) row scaling of Ja in Eq. 36, which weights the actuation by Ka/(k·s1)²; docs/analytic.md, \"The "
        "self-consistent variant\"), not from the FE modelling (Timoshenko shear, joint-spring directions), which "
        "moves the entries by at most {}.",
        percent(wc), comp.substr(0, colon), percent(wp), percent(wc)))});
  }
}

// The eigenvalue changes of one FE pair of a set (nothing when the set has none).
void append_fe_pair_eigenvalues(Document& d, const json& s, const std::string& pair, const std::string& a,
                                const std::string& b) {
  if (!s.contains("fe_eigenvalue_change") || !s["fe_eigenvalue_change"].contains(pair)) return;
  DocTable t{{{"", "", false}, {"min", "", true}, {"mean", "", true}, {"max", "", true}}, {}, {}};
  t.caption = fmt::format("eigenvalues of {0} vs {1}, weakest first: (λi({0}) − λi({1}))/|λi({1})|", a, b);
  t.row_headers = true;
  t.attributes = {{"data-set", s["name"].get<std::string>()}, {"data-fe-pair-eigenvalues", pair}};
  for (std::size_t i = 0; i < 6; ++i) {
    const json& e = s["fe_eigenvalue_change"][pair][i];
    if (e.value("n", 0) == 0) continue;
    ValueRow row;
    row.text(fmt::format("λ{}", i + 1));
    for (const char* stat : {"min", "mean", "max"}) row.number(e[stat], "{:+.3e}");
    add_row(t, std::move(row));
  }
  if (!t.rows.empty()) d.table(std::move(t));
}

// FE vs FE: how far one FE leg is from another (the solid leg from the beam leg), per entry.
void append_fe_pairs(Document& d, const json& s) {
  for (const auto& [pair, per] : s["fe_statistics"].items()) {
    const auto colon = pair.find(':');
    const std::string a = pair.substr(0, colon), b = pair.substr(colon + 1);
    const auto& names = s["coordinate_names"];
    DocTable t{
        {{"", "", false}, {"max |.|", "", true}, {"mean |.|", "", true}, {"where the largest is", "", false}}, {}, {}};
    t.caption = fmt::format("{} vs {}", a, b);
    t.row_headers = true;
    t.attributes = {{"data-set", s["name"].get<std::string>()}, {"data-fe-pair", pair}};
    std::string worst_entry;
    double worst = -1.0;
    for (std::size_t k = 0; k < 6; ++k) {
      const json& e = per[k];
      if (e.value("n", 0) == 0) continue;
      const auto& q = e["where_q_display"];
      ValueRow row;
      row.text(kEntry[k]).number(e["max_abs"], "{:.3e}").number(e["mean_abs"], "{:.3e}");
      row.text(fmt::format("{} = {:.4g}°, {} = {:.4g}°, {} = {:.4g} mm", names[0].get<std::string>(),
                           q[0].get<double>(), names[1].get<std::string>(), q[1].get<double>(),
                           names[2].get<std::string>(), q[2].get<double>()));
      add_row(t, std::move(row));
      if (e["max_abs"].get<double>() > worst) worst = e["max_abs"].get<double>(), worst_entry = kEntry[k];
    }
    if (t.rows.empty()) continue;
    d.paragraph({plain(fmt::format(
        "Over this set {0} differs from {1} by at most {2} on the diagonal (entry {3}); the table gives per entry the "
        "largest and the mean |({0} − {1})/{1}| and the pose of the largest.",
        a, b, percent(worst), worst_entry))});
    d.table(std::move(t));
    append_fe_pair_eigenvalues(d, s, pair, a, b);
  }
}

// The Monte Carlo against the first order: per diagonal entry the range over the set of the
// Monte Carlo sd over the first-order sd (1 where the entry is linear in the inputs over their
// spread).
std::string monte_carlo_words(const json& mc, bool with_figures) {
  std::vector<std::string> ranges;
  const auto range = [](const json& values) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& v : values) {
      if (v.is_number()) lo = std::min(lo, v.get<double>()), hi = std::max(hi, v.get<double>());
    }
    return std::pair{lo, hi};
  };
  for (std::size_t k = 0; k < 6; ++k) {
    const auto [lo, hi] = range(mc["sd_ratio"][k]);
    const auto [shift_lo, shift_hi] = range(mc["mean_shift"][k]);
    if (lo <= hi) {
      ranges.push_back(
          fmt::format("{} {:.4g} to {:.4g} (mean shift {:.3g} to {:.3g} sd)", kEntry[k], lo, hi, shift_lo, shift_hi));
    }
  }
  std::string w = fmt::format(
      " Monte Carlo, {} seeded samples per pose ({} failed over the set: an unreachable pose or a singular model): "
      "its sd over the first-order sd, and its mean's shift from the entry at the centres in first-order sds (1 and "
      "0 for an entry linear in the inputs over their spread), are ",
      mc["samples"].get<std::int64_t>(), mc["failed_samples"].get<std::int64_t>());
  for (std::size_t i = 0; i < ranges.size(); ++i) w += (i > 0 ? "; " : "") + ranges[i];
  w += with_figures ? " (the mc_ratio figure maps it; the band sections draw its 2.5 and 97.5 percentiles)."
                    : " (report_data.json: monte_carlo).";
  return w;
}

// A leg whose joints are the joint solids (bonded, or their contact tangents): per diagonal
// entry, the joint solid's input with the largest |elasticity| over the set and its range.
std::string joint_input_words(const json& sens) {
  const std::size_t from = sens["joint_inputs_from"].get<std::size_t>();
  const json& inputs = sens["inputs"];
  std::vector<std::string> parts;
  for (std::size_t d = 0; d < 6; ++d) {
    const json& e_d = sens["elasticity"][d];
    std::size_t best = from;
    double peak = 0.0, lo = 0.0, hi = 0.0;
    for (std::size_t k = from; k < inputs.size(); ++k) {
      double p = 0.0, l = std::numeric_limits<double>::infinity(), h = -l;
      for (const auto& v : e_d[k]) {
        if (!v.is_number()) continue;
        p = std::max(p, std::abs(v.get<double>()));
        l = std::min(l, v.get<double>());
        h = std::max(h, v.get<double>());
      }
      if (p > peak) peak = p, best = k, lo = l, hi = h;
    }
    if (peak > 0.0)
      parts.push_back(fmt::format("{}: {} ({:.3g} to {:.3g})", kEntry[d], inputs[best].get<std::string>(), lo, hi));
  }
  std::string w = " Its joints are the joint solids' matrices, so Ksp and Krp do not enter";
  if (parts.empty()) return w + "; no joint solid's input moves its diagonal entries here.";
  w += "; among the joint solids' own inputs it differentiates (their parts' E and nu; their dimensions, but for the "
       "contact tangents) the largest |elasticity| is, per "
       "diagonal entry, ";
  for (std::size_t i = 0; i < parts.size(); ++i) w += (i > 0 ? "; " : "") + parts[i];
  return w +
         ". The bands of the case's spread hold the joint solids' inputs at their case values, but for those the "
         "spread names.";
}

// Sensitivity: which input dominates each diagonal entry over the set, and how often.
void append_sensitivity_notes(Document& d, const json& s, bool with_figures) {
  if (!s.contains("sensitivity")) return;
  for (const auto& [model, sens] : s["sensitivity"].items()) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < 6; ++k) {
      std::string best;
      double share = 0.0;
      for (const auto& [symbol, v] : sens["dominant_share"][k].items()) {
        if (v.get<double>() > share) share = v.get<double>(), best = symbol;
      }
      if (!best.empty()) parts.push_back(fmt::format("{}: {} ({:.0f} % of the poses)", kEntry[k], best, 100.0 * share));
    }
    std::string words = fmt::format(
        "Sensitivity of {} (elasticities (p/K) dK/dp, the pose held): the input with the largest |elasticity| is, per "
        "diagonal entry, ",
        model);
    for (std::size_t i = 0; i < parts.size(); ++i) words += (i > 0 ? "; " : "") + parts[i];
    words += ".";
    if (sens.contains("not_differentiated") && !sens["not_differentiated"].empty()) {
      std::vector<std::string> skipped;
      for (const auto& v : sens["not_differentiated"]) skipped.push_back(v.get<std::string>());
      words += fmt::format(
          " {} does not differentiate {}: the dominant input is chosen among the others, and these may move K more.",
          model, fmt::join(skipped, ", "));
    }
    if (sens.contains("joint_inputs_from")) words += joint_input_words(sens);
    if (sens.contains("spread") && with_figures) {
      words += fmt::format(
          " The band figures give the first-order sd(K)/K under {} over the grid, the entry at the spread's centres "
          "with its band ± 2 sd as surfaces over the two angles (as Figs. 8 and 9 draw the entries) and, along the "
          "grid's middle row and column, beside the entry at the case's values.",
          sens["spread"].get<std::string>());
    } else if (sens.contains("spread")) {
      words += fmt::format(
          " The first-order sd(K)/K under {} is in report_data.json (relative_sd, and centre: the "
          "entry at the spread's centres).",
          sens["spread"].get<std::string>());
    }
    if (sens.contains("monte_carlo")) words += monte_carlo_words(sens["monte_carlo"], with_figures);
    d.paragraph({plain(words)});
  }
}

}  // namespace

void append_set_section(Document& d, const json& s, const std::vector<std::string>& figures, double tolerance,
                        const std::vector<std::string>& set_names) {
  const std::string name = s["name"].get<std::string>();
  d.heading(3, fmt::format("{} ({}, configuration {}, {} poses)", name, s["kind"].get<std::string>(),
                           s["configuration"].get<std::string>(), s["poses"].get<int>()));
  append_comparisons(d, s, tolerance);
  append_assumption_notes(d, s);
  append_fe_pairs(d, s);
  if (s.contains("extrapolation")) append_extrapolation(d, name, s["extrapolation"]);
  append_sensitivity_notes(d, s, !figures.empty());
  append_png_figures(d, figures, [&](const std::string& file) { return is_set_figure(file, name, set_names); });
}

}  // namespace pkm::postproc::detail

namespace pkm::postproc {

bool is_set_figure(const std::string& file, const std::string& set, const std::vector<std::string>& set_names) {
  const auto drawn_for = [&file](const std::string& name) {
    if (file.rfind(name + "_", 0) != 0) return false;
    const std::string kind = file.substr(name.size() + 1);
    for (const char* k : {"stiffness.", "reldiff_", "fediff_", "diagonal.", "dominant_", "elasticity_", "band_",
                          "mc_ratio_", "extrapolation."}) {
      if (kind.rfind(k, 0) == 0) return true;
    }
    return false;
  };
  if (!drawn_for(set)) return false;
  return std::none_of(set_names.begin(), set_names.end(),
                      [&](const std::string& other) { return other.size() > set.size() && drawn_for(other); });
}

}  // namespace pkm::postproc
