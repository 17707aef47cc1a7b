#pragma once
// The limits of Eqs. 12-14 at a command's pose, the same way on every command that evaluates
// a stiffness: a pose that breaks one is refused (a pose error naming the limit, limb and
// values) unless it is allowed — by the user's --allow-limit-violations or by the case's own
// [pose] allow_limit_violations = true — and then every output says so, and stderr too.
#include <CLI/CLI.hpp>
#include <string>

#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"

namespace pkm::apps {

/// "configuration I, alpha = 0 deg, beta = 0 deg, zc = 250.549 mm": the pose in words, with units.
[[nodiscard]] std::string pose_description(const geometry::LegState& state);

/// Adds --allow-limit-violations to a subcommand.
void add_limit_option(CLI::App& sub, bool& allow);

/// Who allows a pose outside the limits: the flag, the case file, or no one.
struct LimitAllowance {
  bool flag = false;       ///< --allow-limit-violations
  bool case_file = false;  ///< [pose] allow_limit_violations = true
  std::string case_path;   ///< for the note
};

/// "" when `state` is within every limit. Otherwise, when allowed, the violation as a note
/// for the outputs ("OUTSIDE THE LIMITS: ... (allowed by ...)"), also printed on stderr as a
/// warning; when not allowed, throws geometry::PoseError naming the limit, the case key and
/// the flag.
[[nodiscard]] std::string limit_violation(const geometry::LegParameters& mechanism, const geometry::LegState& state,
                                          const LimitAllowance& allowance, const std::string& command);

}  // namespace pkm::apps
