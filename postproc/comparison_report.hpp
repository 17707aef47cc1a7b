#pragma once
// The FE-vs-analytic comparison report: one document rendered as text for the terminal and
// as Markdown and HTML for reading (postproc/document.hpp), and JSON for machines.
// Every convention is named in every output.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "postproc/document.hpp"
#include "postproc/stiffness_comparison.hpp"

namespace pkm::postproc {

/// One model of the assumption chain (see pipeline/assumption_chain.hpp).
struct ChainEntry {
  std::string label;
  std::string assumption;
  std::string relative_to;  ///< the label of the step it changes; empty: the step before
  Matrix6 stiffness;
};

struct ComparisonContext {
  std::string case_name, case_path;
  std::string pose;            ///< e.g. "configuration I, alpha = 0 deg, beta = 0 deg, zc = 247.992 mm"
  std::string fe_model;        ///< e.g. "beam, Timoshenko, 8 elements per link, joint springs along_link"
  std::string analytic_model;  ///< e.g. "paper" or "consistent"
  std::string convention;      ///< reference point, frame, homogenisation, units
  std::string units;           ///< unit of the entries, e.g. "N/m (homogenised by a = 0.28 m)"
  long long fe_dofs = 0;
  double fe_seconds = 0.0;
  double fe_symmetry_error = 0.0;
  double fe_equilibrium_residual = 0.0;
  std::vector<ChainEntry> chain;
  std::vector<std::string> files;  ///< VTK and report files written
};

[[nodiscard]] nlohmann::json comparison_json(const ComparisonContext& ctx, const StiffnessComparison& c);
/// The report as one document: the header (case, pose, models, convention, units, checks,
/// tolerance), the entry table, the eigenvalues and eigenvectors, the assumption chain (what each
/// step changes, its K and its eigenvalues) when ctx.chain is set, and the files written.
[[nodiscard]] Document comparison_document(const ComparisonContext& ctx, const StiffnessComparison& c);

/// What each step of the chain changes: the entries whose value moves by more than
/// `threshold` relative to its base step (the step before unless the entry names another; over
/// the significant entries, below).
struct StepEffect {
  std::string label, assumption;
  std::string relative_to;    ///< the base step's label
  bool from_previous = true;  ///< whether the base is the step before
  double max_relative_change = 0.0;
  std::vector<std::string> moved;  ///< "K33 -95.2%" for the largest changes, largest first
  /// Eigenvalues of the step's K (of its symmetric part), ascending, and their relative change
  /// from the base step's, paired in ascending order (the weakest with the weakest).
  std::array<double, 6> eigenvalues{};
  std::array<double, 6> eigenvalue_change{};
};
/// Entries are weighed where they matter: those below 1e-6 of the largest entry in both steps,
/// and the couplings below 1e-3 of sqrt(|K_ii K_jj|) in both, are left out of
/// max_relative_change and moved. Throws core::Error (internal) when an entry's relative_to
/// names no earlier step.
[[nodiscard]] std::vector<StepEffect> chain_effects(const std::vector<ChainEntry>& chain, double threshold = 1e-3);

}  // namespace pkm::postproc
