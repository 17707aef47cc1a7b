#include "batch/record_check.hpp"

#include "batch/record_extrapolation.hpp"
#include "batch/record_sensitivity.hpp"
#include "batch/record_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "batch/pose_record.hpp"
#include "core/error.hpp"
#include "postproc/model_names.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

// "" when `v` at `where` is a 6x6 array of finite numbers.
std::string matrix6_defect(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 6) {
    return fmt::format("{} is not 6 rows (got {})", where, brief(v));
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const json& row = v[i];
    if (!row.is_array() || row.size() != 6) return fmt::format("{} row {} is not 6 entries", where, i + 1);
    for (std::size_t j = 0; j < 6; ++j) {
      if (!finite_number(row[j])) {
        return fmt::format("{} entry ({}, {}) is {}, not a finite number", where, i + 1, j + 1, brief(row[j]));
      }
    }
  }
  return {};
}

std::string number_defect(const json& parent, const char* field, const std::string& where) {
  if (!parent.contains(field)) return fmt::format("{} has no \"{}\"", where, field);
  if (!finite_number(parent[field])) {
    return fmt::format("{}.{} is {}, not a finite number", where, field, brief(parent[field]));
  }
  return {};
}

std::string model_defect(const json& m, const std::string& where) {
  if (!m.is_object()) return fmt::format("{} is not an object", where);
  if (!m.contains("k")) return fmt::format("{} has no \"k\"", where);
  if (auto d = matrix6_defect(m["k"], where + ".k"); !d.empty()) return d;
  if (!m.contains("indices") || !m["indices"].is_object()) return fmt::format("{} has no \"indices\" object", where);
  const json& ix = m["indices"];
  const std::string iw = where + ".indices";
  if (!ix.contains("eigenvalues") || !ix["eigenvalues"].is_array() || ix["eigenvalues"].size() != 6) {
    return fmt::format("{}.eigenvalues is not six numbers", iw);
  }
  for (const auto& e : ix["eigenvalues"]) {
    if (!finite_number(e)) return fmt::format("{}.eigenvalues holds {}, not a finite number", iw, brief(e));
  }
  for (const char* f : {"determinant", "ksi"}) {
    if (auto d = number_defect(ix, f, iw); !d.empty()) return d;
  }
  return {};
}

std::string comparison_defect(const json& c, const std::string& where) {
  if (!c.is_object()) return fmt::format("{} is not an object", where);
  if (!c.contains("relative_difference")) return fmt::format("{} has no \"relative_difference\"", where);
  if (auto d = matrix6_defect(c["relative_difference"], where + ".relative_difference"); !d.empty()) return d;
  for (const char* f : {"max_relative_difference", "disagreeing_entries"}) {
    if (auto d = number_defect(c, f, where); !d.empty()) return d;
  }
  return {};
}

// "" when `errors` is an array of sound error objects; the models they name into `failed`.
std::string errors_defect(const json& errors, std::set<std::string>& failed) {
  if (!errors.is_array()) return fmt::format("errors is {}, not an array", brief(errors));
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const json& e = errors[i];
    if (!e.is_object() || !e.contains("model") || !e["model"].is_string() || !e.contains("type") ||
        !e["type"].is_string() || !e.contains("message") || !e["message"].is_string()) {
      return fmt::format("errors[{}] is not an object with string model, type and message", i);
    }
    if (e.contains("kind") && (!e["kind"].is_string() || !core::find_error_kind(e["kind"].get<std::string>()))) {
      return fmt::format("errors[{}].kind is {}, not the name of an error kind", i, brief(e["kind"]));
    }
    failed.insert(e["model"].get<std::string>());
  }
  return {};
}

std::string string_field(const json& r, const char* field) {
  return r.contains(field) && r[field].is_string() ? r[field].get<std::string>() : std::string();
}

}  // namespace

std::string record_defect(const json& r, const RecordExpectation& x) {
  if (!r.is_object()) return "it is not a JSON object";
  if (string_field(r, "format") != kRecordFormat || !r.contains("format_version") ||
      r["format_version"] != kRecordFormatVersion) {
    return fmt::format("format is not \"{}\" version {}", kRecordFormat, kRecordFormatVersion);
  }
  for (const char* k : {"key", "case_hash", "configuration", "status", "q", "errors", "models", "comparisons"}) {
    if (!r.contains(k)) return fmt::format("missing \"{}\"", k);
  }
  if (string_field(r, "key") != x.key) {
    return fmt::format("its key {} is not its file name ({})", brief(r["key"]), x.key);
  }
  if (string_field(r, "case_hash") != x.case_hash) {
    return fmt::format("case hash {} is not the store's {}", brief(r["case_hash"]), x.case_hash);
  }
  const std::string configuration = string_field(r, "configuration");
  if (configuration != "I" && configuration != "III") {
    return fmt::format("configuration is {}, not \"I\" or \"III\"", brief(r["configuration"]));
  }
  const json& q = r["q"];
  if (!q.is_array() || q.size() != 3 || !std::all_of(q.begin(), q.end(), finite_number)) {
    return fmt::format("q is {}, not three finite numbers", brief(q));
  }
  const std::string status = string_field(r, "status");
  if (status != "ok" && status != "partial" && status != "failed") {
    return fmt::format("status is {}, not \"ok\", \"partial\" or \"failed\"", brief(r["status"]));
  }

  const json& errors = r["errors"];
  std::set<std::string> failed_models;
  if (auto d = errors_defect(errors, failed_models); !d.empty()) return d;

  const json& models = r["models"];
  if (!models.is_object()) return fmt::format("models is {}, not an object", brief(models));
  for (const auto& [name, m] : models.items()) {
    if (std::find(x.models.begin(), x.models.end(), name) == x.models.end()) {
      return fmt::format("models.{} is not a model of this store ([{}])", name, fmt::join(x.models, ", "));
    }
    if (auto d = model_defect(m, "models." + name); !d.empty()) return d;
    const bool wanted =
        std::find(x.sensitivity_models.begin(), x.sensitivity_models.end(), name) != x.sensitivity_models.end();
    if (wanted && !m.contains("sensitivity")) return fmt::format("models.{} has no \"sensitivity\"", name);
    if (m.contains("sensitivity")) {
      if (auto d = sensitivity_block_defect(m["sensitivity"], "models." + name + ".sensitivity"); !d.empty()) return d;
    }
    if (name == casefile::to_string(casefile::StudyModel::fe_solid_reduced_extrapolated)) {
      if (!m.contains("richardson")) return fmt::format("models.{} has no \"richardson\"", name);
      if (auto d = extrapolation_block_defect(m["richardson"], "models." + name + ".richardson"); !d.empty()) return d;
    }
  }
  const bool pose_failed = failed_models.count("pose") != 0;
  for (const auto& name : x.models) {
    if (!models.contains(name) && failed_models.count(name) == 0 && !pose_failed) {
      return fmt::format("status \"{}\" but model {} has neither a result nor an error", status, name);
    }
  }
  if (status == "ok" && (!errors.empty() || models.size() != x.models.size())) {
    return fmt::format("status \"ok\" but {} of {} models have results and {} errors are recorded", models.size(),
                       x.models.size(), errors.size());
  }
  if (status == "partial" && (errors.empty() || models.empty())) {
    return fmt::format("status \"partial\" needs at least one result and one error, got {} and {}", models.size(),
                       errors.size());
  }
  if (status == "failed" && (errors.empty() || !models.empty())) {
    return fmt::format("status \"failed\" needs no result and at least one error, got {} and {}", models.size(),
                       errors.size());
  }

  const json& comparisons = r["comparisons"];
  if (!comparisons.is_object()) return fmt::format("comparisons is {}, not an object", brief(comparisons));
  for (const auto& name : postproc::comparison_names(x.models)) {
    const auto colon = name.find(':');
    const bool both = models.contains(name.substr(0, colon)) && models.contains(name.substr(colon + 1));
    if (both && !comparisons.contains(name)) return fmt::format("comparison \"{}\" is missing", name);
    if (comparisons.contains(name)) {
      if (auto d = comparison_defect(comparisons[name], "comparisons." + name); !d.empty()) return d;
    }
  }
  if (r.contains("timings")) {
    const json& t = r["timings"];
    if (!t.is_object()) return fmt::format("timings is {}, not an object", brief(t));
    for (const auto& [name, v] : t.items()) {
      if (!v.is_number()) return fmt::format("timings.{} is {}, not a number", name, brief(v));
    }
  }
  return {};
}

}  // namespace pkm::batch
