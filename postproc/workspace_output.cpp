#include "postproc/workspace_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/atomic_file.hpp"
#include "core/units.hpp"

namespace pkm::postproc {

namespace {

const char* limit_key(geometry::Limit l) {
  switch (l) {
    case geometry::Limit::stroke_low:
      return "stroke_low";
    case geometry::Limit::stroke_high:
      return "stroke_high";
    case geometry::Limit::s_joint_angle:
      return "s_joint_angle";
    case geometry::Limit::r_joint_angle:
      return "r_joint_angle";
    case geometry::Limit::interference:
      return "interference";
    case geometry::Limit::none:
      break;
  }
  return "none";
}
constexpr std::array<geometry::Limit, 5> kLimits{geometry::Limit::stroke_low, geometry::Limit::stroke_high,
                                                 geometry::Limit::s_joint_angle, geometry::Limit::r_joint_angle,
                                                 geometry::Limit::interference};
}  // namespace

nlohmann::json workspace_json(const geometry::WorkspaceOptions& o, const geometry::WorkspaceResult& r) {
  using nlohmann::json;
  const auto names = geometry::coordinate_names(o.configuration);
  json j;
  j["configuration"] = geometry::to_string(o.configuration);
  j["samples"] = r.samples;
  j["seed"] = o.seed;
  j["feasible"] = r.feasible;
  j["feasible_fraction"] = r.feasible_fraction();
  j["reference_point"] = "end-link tip, o1 + b z1";
  json rejected;
  rejected["unreachable"] = r.unreachable;
  for (auto l : kLimits) rejected[limit_key(l)] = r.rejected_by[static_cast<std::size_t>(l)];
  j["rejected"] = rejected;
  for (std::size_t k = 0; k < 3; ++k) {
    j["sampling_box"][names[k]] = {o.box[k][0], o.box[k][1]};
    if (r.feasible > 0) j["feasible_range"][names[k]] = {r.feasible_q_range[k][0], r.feasible_q_range[k][1]};
  }
  if (r.feasible > 0) {
    const std::array<const char*, 3> axes{"tip_x_m", "tip_y_m", "tip_z_m"};
    for (std::size_t k = 0; k < 3; ++k) j["feasible_range"][axes[k]] = {r.tip_range[k][0], r.tip_range[k][1]};
  }
  return j;
}

std::string workspace_text(const geometry::WorkspaceOptions& o, const geometry::WorkspaceResult& r) {
  const auto names = geometry::coordinate_names(o.configuration);
  std::string s = fmt::format(
      "Monte-Carlo workspace, configuration {}: {} samples (seed {}), {} feasible ({:.3f} %)\n"
      "reference point: end-link tip (o1 + b z1)\n\nrejected by:\n  unreachable (no IK solution) {:>9}\n",
      geometry::to_string(o.configuration), r.samples, o.seed, r.feasible, 100.0 * r.feasible_fraction(),
      r.unreachable);
  for (auto l : kLimits) {
    s += fmt::format("  {:<28} {:>9}\n", geometry::to_string(l), r.rejected_by[static_cast<std::size_t>(l)]);
  }
  s += "\n(a sample counts against the first limit it violates, in the order listed)\n\nranges     sampled"
       "                       feasible\n";
  for (std::size_t k = 0; k < 3; ++k) {
    const bool angle = k < 2;
    const double f = angle ? core::kDegreesPerRadian : 1e3;
    const char* unit = angle ? "deg" : "mm";
    std::string name(names[k]);
    name = name.substr(0, name.rfind('_'));
    s += fmt::format("  {:<12} [{:>9.3f}, {:>9.3f}] {:<3}   ", name, o.box[k][0] * f, o.box[k][1] * f, unit);
    if (r.feasible > 0) {
      s += fmt::format("[{:>9.3f}, {:>9.3f}] {}\n", r.feasible_q_range[k][0] * f, r.feasible_q_range[k][1] * f, unit);
    } else {
      s += "(none)\n";
    }
  }
  if (r.feasible > 0) {
    const std::array<const char*, 3> axes{"tip x", "tip y", "tip z"};
    for (std::size_t k = 0; k < 3; ++k) {
      s += fmt::format("  {:<12} {:>27}   [{:>9.3f}, {:>9.3f}] mm\n", axes[k], "", r.tip_range[k][0] * 1e3,
                       r.tip_range[k][1] * 1e3);
    }
  }
  return s;
}

void write_workspace_csv(const std::string& path, const geometry::WorkspaceOptions& o,
                         const geometry::WorkspaceResult& r) {
  const auto names = geometry::coordinate_names(o.configuration);
  core::write_file_atomically(path, [&](std::ostream& out) {
    fmt::print(out, "{},{},{},tip_x_m,tip_y_m,tip_z_m\n", names[0], names[1], names[2]);
    for (const auto& pt : r.points) {
      fmt::print(out, "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", pt.q[0], pt.q[1], pt.q[2], pt.tip.x(),
                 pt.tip.y(), pt.tip.z());
    }
  });
}

}  // namespace pkm::postproc
