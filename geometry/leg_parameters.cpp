#include "geometry/leg_parameters.hpp"

#include <cmath>
#include <string>

#include "core/name_table.hpp"
#include "core/units.hpp"
#include "geometry/errors.hpp"

namespace pkm::geometry {

namespace {
constexpr core::NameTable<Configuration, 2> kConfigurationNames{{{Configuration::I, "I"}, {Configuration::III, "III"}}};
}  // namespace

const char* to_string(Configuration c) noexcept {
  return core::name_in(kConfigurationNames, c);
}

std::vector<std::string> configuration_names() {
  return core::names_in(kConfigurationNames);
}

std::optional<Configuration> find_configuration(std::string_view name) noexcept {
  return core::find_in(kConfigurationNames, name);
}

LegParameters tian2019_parameters() noexcept {
  return LegParameters{};
}

namespace {
void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw ParameterError(std::string("mechanism parameter ") + name + " must be positive and finite, got " +
                         std::to_string(value));
  }
}
void require_angle_range(double lo, double hi, const char* name) {
  if (!(lo >= 0.0 && lo < hi && hi <= core::kPi)) {
    throw ParameterError(std::string("joint angle range ") + name + " must satisfy 0 <= min < max <= 180 deg, got [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "] rad");
  }
}
}  // namespace

void validate(const LegParameters& p) {
  require_positive(p.platform_side_m, "platform_side (a)");
  require_positive(p.link_length_prrs_m, "link_length_prrs (l1)");
  require_positive(p.link_length_prps_config1_m, "link_length_prps_config1 (l)");
  require_positive(p.link_length_prps_config3_m, "link_length_prps_config3 (L)");
  require_positive(p.dc_m, "dc");
  require_positive(p.end_link_m, "end_link (b)");
  require_positive(p.actuator_zero_length_m, "actuator_zero_length (Sd0)");
  require_positive(p.stroke_max_m, "stroke_max (Sd)");
  require_positive(p.segment_initial_m, "segment_initial (Sd1)");
  require_positive(p.segment_middle_m, "segment_middle (Sd2)");
  require_positive(p.segment_end_m, "segment_end (Sd3)");
  require_positive(p.link_diameter_m, "link_diameter (d)");
  require_positive(p.zero_stroke_position_prrs_m, "zero_stroke_position_prrs (D0 of limbs 1, 2)");
  require_positive(p.zero_stroke_position_prps_m, "zero_stroke_position_prps (D0 of limb 3)");
  const double segments = p.segment_initial_m + p.segment_middle_m + p.segment_end_m;
  if (segments > p.stroke_max_m * (1.0 + 1e-12)) {
    throw ParameterError("stroke segments Sd1 + Sd2 + Sd3 = " + std::to_string(segments) +
                         " m exceed the maximum stroke Sd = " + std::to_string(p.stroke_max_m) + " m");
  }
  require_angle_range(p.s_joint_min_rad, p.s_joint_max_rad, "s_joint (theta)");
  require_angle_range(p.r_joint_min_rad, p.r_joint_max_rad, "r_joint (delta)");
}

std::array<double, 2> stroke_range_m(const LegParameters& p, Configuration c, int limb) noexcept {
  if (limb == 2) return {0.0, p.stroke_max_m};
  if (c == Configuration::I) return {0.0, p.segment_initial_m};
  const double start = p.segment_initial_m + p.segment_middle_m;
  return {start, start + p.segment_end_m};
}

}  // namespace pkm::geometry
