#include "sensitivity/uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "core/error.hpp"
#include "core/non_finite.hpp"
#include "sensitivity/joint_solid_input.hpp"

namespace pkm::sensitivity {

double UncertainInput::centre() const noexcept {
  return distribution == Distribution::interval ? 0.5 * (a + b) : a;
}

double UncertainInput::standard_deviation() const noexcept {
  return distribution == Distribution::interval ? (b - a) / std::sqrt(12.0) : b;
}

std::string_view UncertainInput::key() const noexcept {
  return is_joint() ? joint_solid_input_table()[static_cast<std::size_t>(joint)].key : info(input).key;
}

std::string_view UncertainInput::symbol() const noexcept {
  return is_joint() ? joint_solid_input_table()[static_cast<std::size_t>(joint)].symbol : info(input).symbol;
}

std::string_view UncertainInput::si_unit() const noexcept {
  return is_joint() ? joint_solid_input_table()[static_cast<std::size_t>(joint)].si_unit : info(input).si_unit;
}

bool spreads_joint_solids(const UncertaintySpec& spec) noexcept {
  return std::any_of(spec.inputs.begin(), spec.inputs.end(), [](const UncertainInput& u) { return u.is_joint(); });
}

bool spreads_link_bodies(const UncertaintySpec& spec) noexcept {
  return std::any_of(spec.inputs.begin(), spec.inputs.end(),
                     [](const UncertainInput& u) { return !u.is_joint() && changes_link_bodies(u.input); });
}

namespace {

using core::kNaN;

[[noreturn]] void refuse_input(const UncertainInput& u, const std::string& why) {
  throw core::Error(core::ErrorKind::input, fmt::format("{}: {}", u.where, why));
}

// Where an input's values may lie: above `lowest` (or at it), below `highest`.
struct Domain {
  double lowest, highest;
  bool lowest_allowed;
};

Domain domain_of(const UncertainInput& u) {
  if (!u.is_joint()) {
    const InputInfo& i = info(u.input);
    return {i.lowest, i.highest, i.lowest_allowed};
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (joint_solid_input_table()[static_cast<std::size_t>(u.joint)].kind) {
    case JointInputKind::poisson_ratio:
      return {-1.0, 0.5, false};
    case JointInputKind::offset:
      return {-inf, inf, false};
    case JointInputKind::youngs_modulus:
    case JointInputKind::length:
      break;
  }
  return {0.0, inf, false};
}

std::string domain_text(const Domain& i) {
  if (std::isinf(i.lowest) && std::isinf(i.highest)) return "finite";
  if (std::isinf(i.highest)) return fmt::format("{} {} (SI)", i.lowest_allowed ? ">=" : ">", i.lowest);
  return fmt::format("in ({}, {})", i.lowest, i.highest);
}

bool in_domain(const Domain& i, double v) {
  const bool above = i.lowest_allowed ? v >= i.lowest : v > i.lowest;
  return std::isfinite(v) && above && v < i.highest;
}

}  // namespace

void validate(const UncertaintySpec& spec) {
  std::vector<bool> seen(kInputCount + joint_solid_input_table().size(), false);
  for (const auto& u : spec.inputs) {
    const Domain i = domain_of(u);
    const std::size_t slot_of = u.is_joint() ? kInputCount + static_cast<std::size_t>(u.joint) : slot(u.input);
    if (seen[slot_of]) refuse_input(u, fmt::format("{} is uncertain twice", u.key()));
    seen[slot_of] = true;
    if (!std::isfinite(u.a) || !std::isfinite(u.b)) {
      refuse_input(u, fmt::format("{} [{:.6g}, {:.6g}]: both numbers must be finite",
                                  u.distribution == Distribution::interval ? "interval" : "normal", u.a, u.b));
    }
    if (u.distribution == Distribution::interval) {
      if (!(u.a <= u.b)) refuse_input(u, fmt::format("interval lower {:.6g} > upper {:.6g} (SI)", u.a, u.b));
      if (!in_domain(i, u.a) || !in_domain(i, u.b)) {
        refuse_input(u, fmt::format("interval [{:.6g}, {:.6g}] (SI) leaves the domain of {}: it must be {}", u.a, u.b,
                                    u.symbol(), domain_text(i)));
      }
    } else {
      if (!(u.b >= 0.0) || !std::isfinite(u.b)) {
        refuse_input(u, fmt::format("normal standard deviation {:.6g} must be finite and >= 0", u.b));
      }
      if (!in_domain(i, u.a - 6.0 * u.b) || !in_domain(i, u.a + 6.0 * u.b)) {
        refuse_input(u, fmt::format("normal (mean {:.6g}, sd {:.6g}) (SI) puts more than 1e-9 of its mass outside the "
                                    "domain of {} ({}): mean -/+ 6 sd = {:.6g}, {:.6g}; narrow it or give an interval",
                                    u.a, u.b, u.symbol(), domain_text(i), u.a - 6.0 * u.b, u.a + 6.0 * u.b));
      }
    }
  }
  if (spec.monte_carlo_samples < 0) {
    throw core::Error(core::ErrorKind::input,
                      fmt::format("[sensitivity] monte_carlo_samples = {} must be >= 0", spec.monte_carlo_samples));
  }
  if (spec.solid_monte_carlo_samples < 0) {
    throw core::Error(core::ErrorKind::input, fmt::format("[sensitivity] solid_monte_carlo_samples = {} must be >= 0",
                                                          spec.solid_monte_carlo_samples));
  }
}

InputValues centred(const InputValues& base, const UncertaintySpec& spec) {
  InputValues v = base;
  for (const auto& u : spec.inputs)
    if (!u.is_joint()) set_value(v, u.input, u.centre());
  return v;
}

std::vector<ResponseBand> first_order_bands(const std::vector<Response>& at_centre, const UncertaintySpec& spec) {
  std::vector<ResponseBand> out;
  for (const auto& r : at_centre) {
    ResponseBand b;
    b.name = r.name;
    b.unit = r.unit;
    b.centre = r.value;
    double var = 0.0, half = 0.0;
    for (const auto& u : spec.inputs) {
      double d = kNaN;
      if (r.differentiable && !u.is_joint()) d = r.derivative[slot(u.input)];
      if (r.differentiable && u.is_joint())
        d = r.joint_derivative.empty() ? 0.0 : r.joint_derivative.at(static_cast<std::size_t>(u.joint));
      const double sd = u.standard_deviation();
      var += d * d * sd * sd;
      half += std::abs(d) * (u.distribution == Distribution::interval ? 0.5 * (u.b - u.a) : 3.0 * sd);
    }
    b.first_order_sd = std::sqrt(var);
    b.linear_low = r.value - half;
    b.linear_high = r.value + half;
    out.push_back(b);
  }
  return out;
}

bool spread_moves(const std::vector<Response>& responses, const UncertaintySpec& spec) {
  return std::any_of(responses.begin(), responses.end(), [&spec](const Response& r) {
    return r.differentiable && std::any_of(spec.inputs.begin(), spec.inputs.end(), [&r](const UncertainInput& u) {
             if (!u.is_joint()) return r.derivative[slot(u.input)] != 0.0;
             return !r.joint_derivative.empty() && r.joint_derivative[static_cast<std::size_t>(u.joint)] != 0.0;
           });
  });
}

void for_each_sample(const UncertaintySpec& spec, const InputValues& centre,
                     const std::function<void(const InputSample&)>& use) {
  if (spec.monte_carlo_samples <= 0 || spec.inputs.empty()) return;
  std::mt19937_64 rng(spec.seed);
  for (int s = 0; s < spec.monte_carlo_samples; ++s) {
    InputSample v{centre, {}};
    for (const auto& u : spec.inputs) {
      double x = 0.0;
      if (u.distribution == Distribution::interval) {
        x = std::uniform_real_distribution<double>(u.a, u.b)(rng);
        if (u.a == u.b) x = u.a;
      } else {
        x = u.b > 0.0 ? std::normal_distribution<double>(u.a, u.b)(rng) : u.a;
      }
      if (u.is_joint())
        v.joint_values.emplace_back(static_cast<std::size_t>(u.joint), x);
      else
        set_value(v.inputs, u.input, x);
    }
    use(v);
  }
}

std::vector<InputSample> draw_samples(const UncertaintySpec& spec, const InputValues& centre) {
  std::vector<InputSample> out;
  for_each_sample(spec, centre, [&out](const InputSample& v) { out.push_back(v); });
  return out;
}

int add_monte_carlo(std::vector<ResponseBand>& bands, const UncertaintySpec& spec, const InputValues& centre,
                    const std::function<std::vector<Response>(const InputSample&)>& model) {
  int failed = 0;
  std::map<std::string, std::vector<double>> values;
  for_each_sample(spec, centre, [&](const InputSample& v) {
    const auto responses = model(v);
    const bool finite =
        std::all_of(responses.begin(), responses.end(), [](const Response& r) { return std::isfinite(r.value); });
    if (responses.empty() || !finite) {
      ++failed;  // the model failed at this sample, or gave a value that is not finite
      return;
    }
    for (const auto& r : responses) values[r.name].push_back(r.value);
  });
  for (auto& b : bands) {
    auto it = values.find(b.name);
    if (it == values.end() || it->second.empty()) continue;
    auto& x = it->second;
    std::sort(x.begin(), x.end());
    const double n = static_cast<double>(x.size());
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= n;
    double ss = 0.0;
    for (double v : x) ss += (v - mean) * (v - mean);
    auto quantile = [&x](double q) {  // linear interpolation between order statistics
      const double pos = q * static_cast<double>(x.size() - 1);
      const auto lo = static_cast<std::size_t>(std::floor(pos));
      const auto hi = std::min(lo + 1, x.size() - 1);
      return x[lo] + (pos - static_cast<double>(lo)) * (x[hi] - x[lo]);
    };
    b.samples = static_cast<int>(x.size());
    b.mc_mean = mean;
    b.mc_sd = x.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    b.mc_p025 = quantile(0.025);
    b.mc_p975 = quantile(0.975);
    b.mc_min = x.front();
    b.mc_max = x.back();
  }
  return failed;
}

}  // namespace pkm::sensitivity
