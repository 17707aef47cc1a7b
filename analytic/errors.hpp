#pragma once
// Typed errors of the analytic stiffness model. Messages say what, where (limb, entry) and
// the values involved.
#include <stdexcept>
#include <string>

namespace pkm::analytic {

/// Model options or physical parameters that cannot be used (a non-positive modulus, an
/// unknown option name, a characteristic length of zero). Bad input: the CLI exits 1.
class OptionsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A stiffness that cannot be formed or used: a non-positive series compliance, a
/// singular matrix where an inverse is needed, an actuator row with k.s1 = 0.
/// `limb` is 1-based (0 when no single limb is concerned). Bad input (a pose or parameters
/// that cannot be evaluated), hence derived from std::invalid_argument: the CLI exits 1.
class StiffnessError : public std::invalid_argument {
 public:
  StiffnessError(const std::string& message, int limb) : std::invalid_argument(message), limb_(limb) {}
  [[nodiscard]] int limb() const noexcept { return limb_; }

 private:
  int limb_;
};

}  // namespace pkm::analytic
