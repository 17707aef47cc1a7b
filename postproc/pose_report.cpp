#include "postproc/pose_report.hpp"
#include "core/units.hpp"

#include <fmt/format.h>

namespace pkm::postproc {

nlohmann::json to_json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json pose_json(const geometry::LegParameters& p, const geometry::LegState& st) {
  using nlohmann::json;
  const auto c = st.coordinates.configuration;
  const auto names = geometry::coordinate_names(c);
  json j;
  j["configuration"] = geometry::to_string(c);
  j["frame"] =
      "O: origin at the intersection of the actuator axes, X along limb 1's actuator, Y to the base vertex, Z up";
  json q;
  for (std::size_t i = 0; i < 3; ++i) q[names[i]] = st.coordinates.q[i];
  j["coordinates"] = q;
  const auto par = st.parasitic_m();
  j["parasitic"] = c == geometry::Configuration::I ? json{{"xc_m", par[0]}, {"yc_m", par[1]}}
                                                   : json{{"xc_m", par[0]}, {"zc_m", par[1]}};
  j["platform_centre_m"] = to_json(st.platform_centre);
  j["rotation"] = json::array();
  for (int r = 0; r < 3; ++r) j["rotation"].push_back({st.rotation(r, 0), st.rotation(r, 1), st.rotation(r, 2)});
  j["end_link_tip_m"] = to_json(st.end_link_tip);
  const auto angles = geometry::joint_angles(st);
  const auto margins = geometry::limit_margins(p, st, angles);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    const auto range = geometry::stroke_range_m(p, c, static_cast<int>(i));
    j["limbs"].push_back({{"limb", i + 1},
                          {"r_joint_centre_m", to_json(f.r_joint_centre)},
                          {"s_joint_centre_m", to_json(f.s_joint_centre)},
                          {"actuator_axis", to_json(f.actuator_axis)},
                          {"r_joint_axis", to_json(f.r_joint_axis)},
                          {"link_axis", to_json(f.link_axis)},
                          {"link_length_m", f.link_length_m},
                          {"slider_position_m", f.slider_position_m},
                          {"stroke_m", f.stroke_m},
                          {"stroke_range_m", {range[0], range[1]}},
                          {"s_joint_angle_rad", angles.s_joint_rad[i]},
                          {"r_joint_angle_rad", angles.r_joint_rad[i]},
                          {"margin",
                           {{"stroke_low_m", margins.stroke_low_m[i]},
                            {"stroke_high_m", margins.stroke_high_m[i]},
                            {"s_joint_rad", margins.s_joint_rad[i]},
                            {"r_joint_rad", margins.r_joint_rad[i]}}}});
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& pr = geometry::link_pairs[k];
    j["link_distances"].push_back({{"links", {pr[0] + 1, pr[1] + 1}},
                                   {"distance_m", angles.link_distance_m[k]},
                                   {"margin_m", margins.interference_m[k]}});
  }
  const auto v = geometry::first_violation(p, st);
  j["within_limits"] = v.limit == geometry::Limit::none;
  return j;
}

std::string pose_text(const geometry::LegParameters& p, const geometry::LegState& st) {
  const auto c = st.coordinates.configuration;
  const auto angles = geometry::joint_angles(st);
  const auto margins = geometry::limit_margins(p, st, angles);
  std::string s;
  auto out = [&s]<typename... A>(fmt::format_string<A...> f, A&&... a) { s += fmt::format(f, std::forward<A>(a)...); };
  out("configuration {}  (frame O: origin at the actuator-axis intersection, Y to the base vertex, Z up)\n",
      geometry::to_string(c));
  if (c == geometry::Configuration::I) {
    out("pose       alpha = {:.6f} deg, beta = {:.6f} deg, zc = {:.6f} mm\n",
        st.coordinates.q[0] * core::kDegreesPerRadian, st.coordinates.q[1] * core::kDegreesPerRadian,
        st.coordinates.q[2] * 1e3);
    out("parasitic  xc = {:.6f} mm, yc = {:.6f} mm\n", st.platform_centre.x() * 1e3, st.platform_centre.y() * 1e3);
  } else {
    out("pose       alpha' = {:.6f} deg, gamma = {:.6f} deg, yc = {:.6f} mm\n",
        st.coordinates.q[0] * core::kDegreesPerRadian, st.coordinates.q[1] * core::kDegreesPerRadian,
        st.coordinates.q[2] * 1e3);
    out("parasitic  xc = {:.6f} mm, zc = {:.6f} mm\n", st.platform_centre.x() * 1e3, st.platform_centre.z() * 1e3);
  }
  out("end-link tip  ({:.4f}, {:.4f}, {:.4f}) mm\n\n", st.end_link_tip.x() * 1e3, st.end_link_tip.y() * 1e3,
      st.end_link_tip.z() * 1e3);
  out("{:<5} {:>10} {:>10} {:>30} {:>30} {:>24} {:>9} {:>9}\n", "limb", "stroke mm", "D mm", "Bi (R joint) mm",
      "Si (S joint) mm", "ki (link, unit)", "theta deg", "delta deg");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& f = st.limbs[i];
    out("{:<5} {:>10.4f} {:>10.4f} ({:>8.3f},{:>8.3f},{:>8.3f})   ({:>8.3f},{:>8.3f},{:>8.3f})   "
        "({:>6.4f},{:>6.4f},{:>6.4f}) {:>9.3f} {:>9.3f}\n",
        i + 1, f.stroke_m * 1e3, f.slider_position_m * 1e3, f.r_joint_centre.x() * 1e3, f.r_joint_centre.y() * 1e3,
        f.r_joint_centre.z() * 1e3, f.s_joint_centre.x() * 1e3, f.s_joint_centre.y() * 1e3, f.s_joint_centre.z() * 1e3,
        f.link_axis.x(), f.link_axis.y(), f.link_axis.z(), angles.s_joint_rad[i] * core::kDegreesPerRadian,
        angles.r_joint_rad[i] * core::kDegreesPerRadian);
  }
  out("\nR-joint axes s2: ({:.0f},{:.0f},{:.0f}) ({:.0f},{:.0f},{:.0f}) ({:.0f},{:.0f},{:.0f}); actuator axes s1: "
      "+X, -X, +Y\n",
      st.limbs[0].r_joint_axis.x(), st.limbs[0].r_joint_axis.y(), st.limbs[0].r_joint_axis.z(),
      st.limbs[1].r_joint_axis.x(), st.limbs[1].r_joint_axis.y(), st.limbs[1].r_joint_axis.z(),
      st.limbs[2].r_joint_axis.x(), st.limbs[2].r_joint_axis.y(), st.limbs[2].r_joint_axis.z());
  out("\nlimit margins (positive = satisfied)\n");
  for (std::size_t i = 0; i < 3; ++i) {
    out("  limb {}: stroke {:+.4f} / {:+.4f} mm (to min / max), S joint {:+.3f} deg, R joint {:+.3f} deg\n", i + 1,
        margins.stroke_low_m[i] * 1e3, margins.stroke_high_m[i] * 1e3, margins.s_joint_rad[i] * core::kDegreesPerRadian,
        margins.r_joint_rad[i] * core::kDegreesPerRadian);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& pr = geometry::link_pairs[k];
    out("  links {}-{}: centre-line distance {:.3f} mm, margin {:+.3f} mm over d = {:.1f} mm\n", pr[0] + 1, pr[1] + 1,
        angles.link_distance_m[k] * 1e3, margins.interference_m[k] * 1e3, p.link_diameter_m * 1e3);
  }
  const auto v = geometry::first_violation(p, st);
  out("\n{}\n", v.limit == geometry::Limit::none ? "within all limits" : "LIMIT VIOLATED");
  return s;
}

}  // namespace pkm::postproc
