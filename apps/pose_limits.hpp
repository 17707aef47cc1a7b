#pragma once
// The limits of Eqs. 12-14 at a command's pose, the same way on every command that evaluates
// a stiffness: a pose that breaks one is refused (a pose error naming the limit, limb and
// values) unless the user passes --allow-limit-violations, and then every output says so.
#include <CLI/CLI.hpp>
#include <string>

#include "geometry/leg_parameters.hpp"
#include "geometry/pose.hpp"

namespace pkm::apps {

/// Adds --allow-limit-violations to a subcommand.
void add_limit_option(CLI::App& sub, bool& allow);

/// "" when `state` is within every limit; else, with `allow`, the violation as a note for the
/// outputs ("OUTSIDE THE LIMITS: ..."); without it, throws geometry::PoseError naming the
/// limit and the flag.
[[nodiscard]] std::string limit_violation(const geometry::LegParameters& mechanism, const geometry::LegState& state,
                                          bool allow, const std::string& command);

}  // namespace pkm::apps
