#pragma once
// Typed errors of the fem library. Bad input (an invalid section, a node id out of
// range, a singular stiffness) throws one of these; programmer errors are assertions.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pkm::fem {

/// Base of every error the fem library throws for bad input.
class FemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid model data: a non-positive section property, an unknown node, a zero-length beam...
class InputError : public FemError {
 public:
  using FemError::FemError;
};

/// Inconsistent constraints: a DOF constrained twice, a dependency cycle, a singular coupling.
class ConstraintError : public FemError {
 public:
  using FemError::FemError;
};

/// A linear-solver failure (not positive definite, singular, out of memory, ill-conditioned).
/// `column()` is the failing column of the solved (reduced) system when the back-end tells
/// it, -1 otherwise; the analysis layer rethrows it with the node and DOF named.
class SolverError : public FemError {
 public:
  SolverError(const std::string& what, std::int64_t column = -1)
      : FemError(what), column_(column) {}
  [[nodiscard]] std::int64_t column() const noexcept { return column_; }

 private:
  std::int64_t column_;
};

}  // namespace pkm::fem
