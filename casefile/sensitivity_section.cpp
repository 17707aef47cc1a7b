#include "casefile/detail/sections.hpp"

#include <fmt/format.h>

#include <limits>
#include <string>
#include <string_view>

#include "casefile/case_error.hpp"
#include "core/error.hpp"
#include "mesh/gmsh_session.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::casefile {

sensitivity::UncertaintySpec parse_sensitivity(TableReader r) {
  sensitivity::UncertaintySpec spec;
  spec.monte_carlo_samples = static_cast<int>(r.optional_integer("monte_carlo_samples", 0, 10'000'000).value_or(1000));
  spec.solid_monte_carlo_samples =
      static_cast<int>(r.optional_integer("solid_monte_carlo_samples", 0, 10'000'000).value_or(0));
  spec.seed = static_cast<std::uint64_t>(
      r.optional_integer("seed", 0, std::numeric_limits<std::int64_t>::max()).value_or(20261220));
  if (auto u = r.table("uncertain")) {
    for (const auto& key : u->keys()) {
      sensitivity::UncertainInput in;
      double case_to_si = 1.0;
      std::string_view input_key;
      if (const auto input = sensitivity::find_input(key)) {
        in.input = *input;
        case_to_si = sensitivity::info(*input).case_to_si;
        input_key = sensitivity::info(*input).key;
      } else if (const auto joint = sensitivity::find_joint_solid_input(key)) {
        const auto& j = sensitivity::joint_solid_input_table()[*joint];
        in.joint = static_cast<int>(*joint);
        case_to_si = j.case_to_si;
        input_key = j.key;
      } else {
        std::string joint_keys;
        for (const auto& j : sensitivity::joint_solid_input_table())
          joint_keys += fmt::format("{}{} ({})", joint_keys.empty() ? "" : ", ", j.key, j.symbol);
        throw CaseError(fmt::format(
            "{}: unknown input \"{}\"; the inputs are (case key or symbol): {}; and the joint solids' (their case key "
            "or symbol, for the FE legs whose joints are the joint solids): {}",
            u->where(key), key, sensitivity::input_keys(), joint_keys));
      }
      auto t = u->table(key);
      if (!t) continue;
      const auto interval = t->optional_numbers("interval", 2);
      const auto normal = t->optional_numbers("normal", 2);
      if (interval.has_value() == normal.has_value()) {
        throw CaseError(fmt::format("{}: give exactly one of interval = [lower, upper] or normal = [mean, sd] (in {})",
                                    u->where(key), input_key));
      }
      const auto& v = interval ? *interval : *normal;
      in.distribution = interval ? sensitivity::Distribution::interval : sensitivity::Distribution::normal;
      in.where = fmt::format("{} = {{ {} = [{}, {}] }}", u->where(key), interval ? "interval" : "normal", v[0], v[1]);
      in.a = v[0] * case_to_si;
      in.b = v[1] * case_to_si;
      t->finish();
      spec.inputs.push_back(in);
    }
    u->finish();
  }
  r.finish();
  try {
    sensitivity::validate(spec);
  } catch (const core::Error& e) {
    throw CaseError(e.what());
  }
  return spec;
}

void check_joint_spread(const sensitivity::UncertaintySpec& spec, const JointsSpec& joints) {
  for (const auto& u : spec.inputs) {
    if (!u.is_joint()) continue;
    const auto& info = sensitivity::joint_solid_input_table()[static_cast<std::size_t>(u.joint)];
    const bool interval = u.distribution == sensitivity::Distribution::interval;
    for (const double v : {interval ? u.a : u.a - 6.0 * u.b, u.centre(), interval ? u.b : u.a + 6.0 * u.b}) {
      JointsSpec at = joints;
      sensitivity::set_joint_solid_input(at.spherical, at.revolute, static_cast<std::size_t>(u.joint), v);
      try {
        if (info.joint == mesh::JointType::spherical)
          mesh::validate(at.spherical);
        else
          mesh::validate(at.revolute);
      } catch (const mesh::GmshError& e) {
        throw CaseError(fmt::format(
            "{}: with {} = {:.6g} {} (in the spread) the {} is not valid: {}", u.where, info.key, v / info.case_to_si,
            info.si_unit == "m" ? "mm" : std::string(info.si_unit), mesh::to_string(info.joint), e.what()));
      }
    }
  }
}

}  // namespace pkm::casefile
