#pragma once
#include <string>

#include "core/error.hpp"

namespace pkm::casefile {

/// A case file (or a --set override) that cannot be used: a syntax error, an unknown,
/// missing or mistyped key, a value out of range. The message names the file, the line,
/// the key and the value.
class CaseError : public core::Error {
 public:
  explicit CaseError(const std::string& message) : core::Error(core::ErrorKind::input, message) {}
};

}  // namespace pkm::casefile
