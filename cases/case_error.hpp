#pragma once
#include <stdexcept>
#include <string>

namespace pkm::cases {

/// A case file (or a --set override) that cannot be used: a syntax error, an unknown,
/// missing or mistyped key, a value out of range. The message names the file, the line,
/// the key and the value.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pkm::cases
