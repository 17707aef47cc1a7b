#include "batch/record_check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "batch/model_names.hpp"
#include "batch/pose_record.hpp"
#include "casefile/study_spec.hpp"
#include "core/error.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The store's models only, each with the blocks its study asks for, sound.
std::string models_defect(const PoseRecord& r, const RecordExpectation& x) {
  const std::string extrapolated = casefile::to_string(casefile::StudyModel::fe_solid_reduced_extrapolated);
  for (const auto& [name, m] : r.models) {
    if (!listed(x.models, name)) {
      return fmt::format("models.{} is not a model of this store ([{}])", name, fmt::join(x.models, ", "));
    }
    if (listed(x.sensitivity_models, name) && !m.sensitivity) {
      return fmt::format("models.{} has no \"sensitivity\"", name);
    }
    if (m.sensitivity && listed(x.joint_input_models, name) != m.sensitivity->joint_inputs.has_value()) {
      return fmt::format("models.{}.sensitivity {} \"joint_inputs\", which the store {}", name,
                         m.sensitivity->joint_inputs ? "has" : "has no",
                         m.sensitivity->joint_inputs ? "does not record for it" : "records for it");
    }
    if (name == extrapolated && !std::holds_alternative<ExtrapolatedFigures>(m.figures)) {
      return fmt::format("models.{} has no \"richardson\"", name);
    }
  }
  return {};
}

// A model's indices against its K: the diagonal is K's, positive definite exactly when the
// smallest eigenvalue is positive, and then only may trace(K^-1) be finite.
std::string indices_defect(const std::string& name, const ModelResult& m) {
  const auto& ix = m.indices;
  for (int i = 0; i < 6; ++i) {
    if (ix.diagonal[static_cast<std::size_t>(i)] != m.k(i, i)) {
      return fmt::format("models.{}.indices.diagonal[{}] is {}, not K{}{} = {}", name, i,
                         ix.diagonal[static_cast<std::size_t>(i)], i + 1, i + 1, m.k(i, i));
    }
  }
  if (ix.positive_definite != (ix.eigenvalues[0] > 0.0)) {
    return fmt::format("models.{}.indices.positive_definite is {} but the smallest eigenvalue is {}", name,
                       ix.positive_definite, ix.eigenvalues[0]);
  }
  if (!ix.positive_definite && std::isfinite(ix.compliance_trace)) {
    return fmt::format("models.{}.indices.compliance_trace is {}, not null (K is not positive definite)", name,
                       ix.compliance_trace);
  }
  return {};
}

// A comparison against its key and its own counts (near-zero entries may disagree too, so the
// disagreeing entries are not bounded by the significant ones).
std::string comparison_defect(const std::string& key, const ComparisonResult& c) {
  if (key != c.fe + ":" + c.analytic) {
    return fmt::format("comparisons.{} compares {} with {}, not what its key names", key, c.fe, c.analytic);
  }
  if (c.all_agree != (c.disagreeing_entries == 0)) {
    return fmt::format("comparisons.{}.all_agree is {} with {} disagreeing entries", key, c.all_agree,
                       c.disagreeing_entries);
  }
  if (c.max_relative_difference < 0.0) {
    return fmt::format("comparisons.{}.max_relative_difference is {}, not >= 0", key, c.max_relative_difference);
  }
  return {};
}

// The status against the models that have results and the errors recorded.
std::string status_defect(const PoseRecord& r, const RecordExpectation& x) {
  std::set<std::string> failed;
  for (const auto& e : r.errors) failed.insert(e.model);
  const std::string status = to_string(r.status);
  for (const auto& name : x.models) {
    if (r.models.count(name) == 0 && failed.count(name) == 0 && failed.count("pose") == 0) {
      return fmt::format("status \"{}\" but model {} has neither a result nor an error", status, name);
    }
  }
  const std::size_t n_models = r.models.size(), n_errors = r.errors.size();
  if (r.status == PoseStatus::ok && (n_errors != 0 || n_models != x.models.size())) {
    return fmt::format("status \"ok\" but {} of {} models have results and {} errors are recorded", n_models,
                       x.models.size(), n_errors);
  }
  if (r.status == PoseStatus::partial && (n_errors == 0 || n_models == 0)) {
    return fmt::format("status \"partial\" needs at least one result and one error, got {} and {}", n_models, n_errors);
  }
  if (r.status == PoseStatus::failed && (n_errors == 0 || n_models != 0)) {
    return fmt::format("status \"failed\" needs no result and at least one error, got {} and {}", n_models, n_errors);
  }
  return {};
}

}  // namespace

std::string record_defect(const json& j, const RecordExpectation& x, PoseRecord* read) {
  if (!j.is_object()) return "it is not a JSON object";
  if (!j.contains("format") || j["format"] != kRecordFormat || !j.contains("format_version") ||
      j["format_version"] != kRecordFormatVersion) {
    return fmt::format("format is not \"{}\" version {}", kRecordFormat, kRecordFormatVersion);
  }
  PoseRecord r;
  try {
    r = pose_record_from_json(j);
  } catch (const std::exception& e) {  // core::Error names the field; anything else still refuses the record
    return e.what();
  }
  if (r.key != x.key) return fmt::format("its key \"{}\" is not its file name ({})", r.key, x.key);
  if (r.case_hash != x.case_hash)
    return fmt::format("case hash \"{}\" is not the store's {}", r.case_hash, x.case_hash);
  if (auto d = models_defect(r, x); !d.empty()) return d;
  if (auto d = status_defect(r, x); !d.empty()) return d;
  for (const auto& [name, m] : r.models) {
    if (auto d = indices_defect(name, m); !d.empty()) return d;
  }
  for (const auto& [key, c] : r.comparisons) {
    if (auto d = comparison_defect(key, c); !d.empty()) return d;
  }
  for (const auto& name : comparison_names(x.models)) {
    const auto colon = name.find(':');
    const bool both = r.models.count(name.substr(0, colon)) != 0 && r.models.count(name.substr(colon + 1)) != 0;
    if (both && r.comparisons.count(name) == 0) return fmt::format("comparison \"{}\" is missing", name);
  }
  if (read != nullptr) *read = std::move(r);
  return {};
}

}  // namespace pkm::batch
