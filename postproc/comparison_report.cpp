#include "postproc/comparison_report.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "postproc/detail/comparison_entries.hpp"
#include "postproc/matrix_json.hpp"

namespace pkm::postproc {

using detail::entry_name;
using detail::for_each_upper_entry;

namespace {
constexpr double kNegligibleCoupling = 1e-3;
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
    // A coupling is weighed against its two diagonal entries, in its own unit: below
    // kNegligibleCoupling of sqrt(|K_ii K_jj|) in both steps it is not listed (a near-zero
    // coupling that a small asymmetry changes by hundreds of percent says nothing).
    auto negligible_coupling = [](const Matrix6& k, int i, int j) {
      return std::abs(k(i, j)) < kNegligibleCoupling * std::sqrt(std::abs(k(i, i) * k(j, j)));
    };
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) {
        const double a = prev(i, j), b = cur(i, j);
        if (std::max(std::abs(a), std::abs(b)) < 1e-6 * big) continue;
        if (i != j && negligible_coupling(prev, i, j) && negligible_coupling(cur, i, j)) continue;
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

}  // namespace pkm::postproc
