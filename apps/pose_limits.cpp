#include "apps/pose_limits.hpp"

#include "geometry/errors.hpp"
#include "geometry/joint_limits.hpp"

namespace pkm::apps {

void add_limit_option(CLI::App& sub, bool& allow) {
  sub.add_flag("--allow-limit-violations", allow,
               "evaluate at a pose that violates a limit of Eqs. 12-14 (the output names the limit)");
}

std::string limit_violation(const geometry::LegParameters& mechanism, const geometry::LegState& state, bool allow,
                            const std::string& command) {
  try {
    geometry::require_within_limits(mechanism, state);
  } catch (const geometry::PoseError& e) {
    if (!allow) {
      throw geometry::PoseError(std::string(e.what()) + " (pass --allow-limit-violations to " + command + " anyway)",
                                e.limb());
    }
    return std::string("OUTSIDE THE LIMITS: ") + e.what();
  }
  return {};
}

}  // namespace pkm::apps
