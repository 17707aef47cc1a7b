#pragma once
// The value tests of the record checks (record_check, record_sensitivity, record_extrapolation).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace pkm::batch {

/// JSON cannot hold inf or NaN: nlohmann writes them as null, so a finite number is a JSON
/// number (a null where a number belongs is a non-finite result that was written).
[[nodiscard]] inline bool finite_number(const nlohmann::json& v) {
  return v.is_number() && std::isfinite(v.get<double>());
}

/// `v` as JSON text, cut to 40 characters, for messages.
[[nodiscard]] inline std::string brief(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

}  // namespace pkm::batch
