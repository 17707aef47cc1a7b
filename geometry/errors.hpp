#pragma once
// Typed errors of the geometry library: bad input (an unreachable pose, a violated limit,
// inconsistent parameters). Messages say what, where (limb, joint) and the values involved.
#include <string>

#include "core/error.hpp"

namespace pkm::geometry {

/// A pose the mechanism cannot take: no real inverse-kinematics solution, or a limit of
/// Eqs. 12-14 violated. `limb` is 1-based (0 when no single limb is concerned).
class PoseError : public core::Error {
 public:
  PoseError(const std::string& message, int limb) : core::Error(core::ErrorKind::pose, message), limb_(limb) {}
  [[nodiscard]] int limb() const noexcept { return limb_; }

 private:
  int limb_;
};

/// Mechanism parameters that cannot describe a mechanism (negative lengths, empty ranges).
class ParameterError : public core::Error {
 public:
  explicit ParameterError(const std::string& message) : core::Error(core::ErrorKind::input, message) {}
};

}  // namespace pkm::geometry
