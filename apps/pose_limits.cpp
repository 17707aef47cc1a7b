#include "apps/pose_limits.hpp"

#include <fmt/format.h>

#include <iostream>

#include "core/units.hpp"

#include "geometry/errors.hpp"
#include "geometry/joint_limits.hpp"

namespace pkm::apps {

std::string pose_description(const geometry::LegState& st) {
  const auto& q = st.coordinates.q;
  const double deg = core::kDegreesPerRadian;
  if (st.coordinates.configuration == geometry::Configuration::I) {
    return fmt::format("configuration I, alpha = {:.6g} deg, beta = {:.6g} deg, zc = {:.6g} mm", q[0] * deg, q[1] * deg,
                       q[2] * 1e3);
  }
  return fmt::format("configuration III, alpha' = {:.6g} deg, gamma = {:.6g} deg, yc = {:.6g} mm", q[0] * deg,
                     q[1] * deg, q[2] * 1e3);
}

void add_limit_option(CLI::App& sub, bool& allow) {
  sub.add_flag("--allow-limit-violations", allow,
               "evaluate at a pose that violates a limit of Eqs. 12-14 (the output names the limit)");
}

std::string limit_violation(const geometry::LegParameters& mechanism, const geometry::LegState& state,
                            const LimitAllowance& allowance, const std::string& command) {
  try {
    geometry::require_within_limits(mechanism, state);
  } catch (const geometry::PoseError& e) {
    if (!allowance.flag && !allowance.case_file) {
      const std::string source = allowance.case_path.empty() ? "" : allowance.case_path + ": [pose]: ";
      throw geometry::PoseError(source + e.what() + " (pass --allow-limit-violations to " + command +
                                    " anyway, or state it in the case: [pose] allow_limit_violations = true)",
                                e.limb());
    }
    const std::string by = allowance.flag ? std::string("--allow-limit-violations")
                                          : "[pose] allow_limit_violations = true in " + allowance.case_path;
    const std::string note = std::string("OUTSIDE THE LIMITS: ") + e.what() + " (allowed by " + by + ")";
    std::cerr << "pkmfem " << command << ": warning: " << note << '\n';
    return note;
  }
  return {};
}

}  // namespace pkm::apps
