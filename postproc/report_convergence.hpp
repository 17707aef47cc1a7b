#pragma once
// The mesh-convergence part of `pkmfem report`: documents written by `pkmfem convergence
// --out DIR` (convergence.json, docs/leg-fe.md) summarised for the report data (their section
// of the report: postproc/detail/report_sections.hpp). Per study: the levels (element size, DOFs, time) and per
// quantity (eigenvalues, significant entries) the value at each level, the observed order p and the Richardson value
// over the last three levels, the Timoshenko beam model's value.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkm::postproc {

/// A convergence.json with where it came from (named in the report and in errors).
struct ConvergenceDocument {
  std::string source;
  nlohmann::json document;
};

/// Reads `path`; throws std::invalid_argument naming the file unless it is a `pkmfem
/// convergence` result with at least two levels and per-level values for every quantity.
[[nodiscard]] ConvergenceDocument read_convergence_document(const std::string& path);

/// The report data entry of one study (validated as read_convergence_document does).
[[nodiscard]] nlohmann::json convergence_summary(const ConvergenceDocument& d);

}  // namespace pkm::postproc
