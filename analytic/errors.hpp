#pragma once
// Typed errors of the analytic stiffness model. Messages say what, where (limb, entry) and
// the values involved.
#include <string>

#include "core/error.hpp"

namespace pkm::analytic {

/// Model options or physical parameters that cannot be used (a non-positive modulus, an
/// unknown option name, a characteristic length of zero). Kind input.
class OptionsError : public core::Error {
 public:
  explicit OptionsError(const std::string& message) : core::Error(core::ErrorKind::input, message) {}
};

/// A stiffness that cannot be formed or used: a non-positive series compliance, a
/// singular matrix where an inverse is needed, an actuator row with k.s1 = 0.
/// `limb` is 1-based (0 when no single limb is concerned). Kind numerical: the inputs (a pose
/// or parameters) make the stiffness impossible to evaluate.
class StiffnessError : public core::Error {
 public:
  StiffnessError(const std::string& message, int limb)
      : core::Error(core::ErrorKind::numerical, message), limb_(limb) {}
  [[nodiscard]] int limb() const noexcept { return limb_; }

 private:
  int limb_;
};

}  // namespace pkm::analytic
