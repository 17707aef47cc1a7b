#pragma once
// Typed errors of the fem library. Bad input (an invalid section, a node id out of
// range, a singular stiffness) throws one of these; programmer errors are assertions.
#include <cstdint>
#include <string>

#include "core/error.hpp"

namespace pkm::fem {

/// Base of every error the fem library throws for bad input. Kind numerical unless said:
/// the model data make the problem unsolvable.
class FemError : public core::Error {
 public:
  explicit FemError(const std::string& message, core::ErrorKind kind = core::ErrorKind::numerical)
      : core::Error(kind, message) {}
};

/// Invalid model data: a non-positive section property, an unknown node, a zero-length beam...
class InputError : public FemError {
 public:
  explicit InputError(const std::string& message) : FemError(message, core::ErrorKind::input) {}
};

/// Inconsistent constraints: a DOF constrained twice, a dependency cycle, a singular coupling.
class ConstraintError : public FemError {
 public:
  explicit ConstraintError(const std::string& message) : FemError(message, core::ErrorKind::input) {}
};

/// A linear-solver failure (not positive definite, singular, out of memory, ill-conditioned).
/// `column()` is the failing column of the solved (reduced) system when the back-end tells
/// it, -1 otherwise; the analysis layer rethrows it with the node and DOF named.
class SolverError : public FemError {
 public:
  SolverError(const std::string& what, std::int64_t column = -1) : FemError(what), column_(column) {}
  [[nodiscard]] std::int64_t column() const noexcept { return column_; }

 private:
  std::int64_t column_;
};

}  // namespace pkm::fem
