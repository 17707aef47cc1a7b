#include "geometry/joint_limits.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "core/units.hpp"
#include "geometry/errors.hpp"
#include "geometry/segment_distance.hpp"

namespace pkm::geometry {

const char* to_string(Limit l) noexcept {
  switch (l) {
    case Limit::none:
      return "none";
    case Limit::stroke_low:
      return "stroke below its segment";
    case Limit::stroke_high:
      return "stroke above its segment";
    case Limit::s_joint_angle:
      return "S-joint angle";
    case Limit::r_joint_angle:
      return "R-joint angle";
    case Limit::interference:
      return "link interference";
  }
  return "?";
}

namespace {
double clamped_acos(double c) noexcept {
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double link_distance(const LegState& st, int pair) noexcept {
  const auto& pr = link_pairs[static_cast<std::size_t>(pair)];
  const auto& a = st.limbs[static_cast<std::size_t>(pr[0])];
  const auto& b = st.limbs[static_cast<std::size_t>(pr[1])];
  return std::sqrt(
      squared_distance_between_segments(a.r_joint_centre, a.s_joint_centre, b.r_joint_centre, b.s_joint_centre));
}
}  // namespace

JointAngles joint_angles(const LegState& st) noexcept {
  JointAngles ja;
  const Eigen::Vector3d z1 = st.rotation.col(2);
  for (std::size_t i = 0; i < 3; ++i) {
    ja.s_joint_rad[i] = clamped_acos(st.limbs[i].link_axis.dot(z1));
    ja.r_joint_rad[i] = clamped_acos(st.limbs[i].link_axis.dot(st.limbs[i].actuator_axis));
    ja.link_distance_m[i] = link_distance(st, static_cast<int>(i));
  }
  return ja;
}

LimitMargins limit_margins(const LegParameters& p, const LegState& st, const JointAngles& ja) noexcept {
  LimitMargins m;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto range = stroke_range_m(p, st.coordinates.configuration, static_cast<int>(i));
    m.stroke_low_m[i] = st.limbs[i].stroke_m - range[0];
    m.stroke_high_m[i] = range[1] - st.limbs[i].stroke_m;
    m.s_joint_rad[i] = std::min(ja.s_joint_rad[i] - p.s_joint_min_rad, p.s_joint_max_rad - ja.s_joint_rad[i]);
    m.r_joint_rad[i] = std::min(ja.r_joint_rad[i] - p.r_joint_min_rad, p.r_joint_max_rad - ja.r_joint_rad[i]);
    m.interference_m[i] = ja.link_distance_m[i] - p.link_diameter_m;
  }
  return m;
}

LimitViolation first_violation(const LegParameters& p, const LegState& st) noexcept {
  const Configuration c = st.coordinates.configuration;
  const Eigen::Vector3d z1 = st.rotation.col(2);
  for (int i = 0; i < 3; ++i) {
    const auto& f = st.limbs[static_cast<std::size_t>(i)];
    const auto range = stroke_range_m(p, c, i);
    if (f.stroke_m < range[0] - kStrokeTolerance_m) return {Limit::stroke_low, i, f.stroke_m, range[0]};
    if (f.stroke_m > range[1] + kStrokeTolerance_m) return {Limit::stroke_high, i, f.stroke_m, range[1]};
  }
  for (int i = 0; i < 3; ++i) {
    const double theta = clamped_acos(st.limbs[static_cast<std::size_t>(i)].link_axis.dot(z1));
    if (theta < p.s_joint_min_rad - kAngleTolerance_rad) return {Limit::s_joint_angle, i, theta, p.s_joint_min_rad};
    if (theta > p.s_joint_max_rad + kAngleTolerance_rad) return {Limit::s_joint_angle, i, theta, p.s_joint_max_rad};
  }
  for (int i = 0; i < 3; ++i) {
    const auto& f = st.limbs[static_cast<std::size_t>(i)];
    const double delta = clamped_acos(f.link_axis.dot(f.actuator_axis));
    if (delta < p.r_joint_min_rad - kAngleTolerance_rad) return {Limit::r_joint_angle, i, delta, p.r_joint_min_rad};
    if (delta > p.r_joint_max_rad + kAngleTolerance_rad) return {Limit::r_joint_angle, i, delta, p.r_joint_max_rad};
  }
  for (int k = 0; k < 3; ++k) {
    const double d = link_distance(st, k);
    if (!(d > p.link_diameter_m)) return {Limit::interference, k, d, p.link_diameter_m};
  }
  return {};
}

void require_within_limits(const LegParameters& p, const LegState& st) {
  const LimitViolation v = first_violation(p, st);
  if (v.limit == Limit::none) return;
  constexpr double deg = core::kDegreesPerRadian;
  switch (v.limit) {
    case Limit::stroke_low:
    case Limit::stroke_high:
      throw PoseError(fmt::format("limb {}: {}: stroke {:.6g} mm, allowed [{:.6g}, {:.6g}] mm in configuration {}",
                                  v.index + 1, to_string(v.limit), v.value * 1e3,
                                  stroke_range_m(p, st.coordinates.configuration, v.index)[0] * 1e3,
                                  stroke_range_m(p, st.coordinates.configuration, v.index)[1] * 1e3,
                                  to_string(st.coordinates.configuration)),
                      v.index + 1);
    case Limit::s_joint_angle:
    case Limit::r_joint_angle:
      throw PoseError(fmt::format("limb {}: {} {:.6g} deg crosses its bound {:.6g} deg", v.index + 1,
                                  to_string(v.limit), v.value * deg, v.bound * deg),
                      v.index + 1);
    case Limit::interference: {
      const auto& pr = link_pairs[static_cast<std::size_t>(v.index)];
      throw PoseError(fmt::format("links {} and {}: {}: centre lines {:.6g} mm apart, link diameter {:.6g} mm",
                                  pr[0] + 1, pr[1] + 1, to_string(v.limit), v.value * 1e3, v.bound * 1e3),
                      pr[0] + 1);
    }
    case Limit::none:
      break;
  }
}

}  // namespace pkm::geometry
