#include "core/error.hpp"

namespace pkm::core {

const char* to_string(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::input:
      return "input";
    case ErrorKind::pose:
      return "pose";
    case ErrorKind::numerical:
      return "numerical";
    case ErrorKind::io:
      return "io";
    case ErrorKind::internal:
      return "internal";
  }
  return "internal";
}

int exit_code(ErrorKind kind) noexcept {
  return kind == ErrorKind::internal ? 3 : 1;
}

}  // namespace pkm::core
