#pragma once
// The value tests of the record checks and readers (record_check, pose_record_reader,
// record_sensitivity, record_extrapolation), and the error a defect of a record raises.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "core/error.hpp"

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

/// A record's field that is missing, of the wrong type or out of range: an io error (the file
/// on disk is damaged), its message naming the field's path and value.
[[nodiscard]] inline core::Error record_field_error(std::string message) {
  return {core::ErrorKind::io, std::move(message)};
}

}  // namespace pkm::batch
