#include "batch/record_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "batch/record_values.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

std::string spread_text(const sensitivity::UncertaintySpec& spec) {
  std::string s;
  for (const auto& u : spec.inputs) {
    s += fmt::format("{}{} {} [{:.4g}, {:.4g}] {}", s.empty() ? "" : "; ", u.symbol(),
                     u.distribution == sensitivity::Distribution::interval ? "uniform on" : "normal (mean, sd)", u.a,
                     u.b, u.si_unit());
  }
  return s;
}

// An object of finite numbers (>= 0 with `non_negative`), by response name.
std::map<std::string, double> number_map(const json& s, const char* field, bool non_negative,
                                         const std::string& where) {
  const json& m = s[field];
  if (!m.is_object()) throw record_field_error(fmt::format("{}.{} is not an object", where, field));
  std::map<std::string, double> out;
  for (const auto& [name, v] : m.items()) {
    if (!finite_number(v) || (non_negative && v.get<double>() < 0.0)) {
      throw record_field_error(fmt::format("{}.{}.{} is {}, not a finite number{}", where, field, name, v.dump(),
                                           non_negative ? " >= 0" : ""));
    }
    out[name] = v.get<double>();
  }
  return out;
}

// 16 lower-case hex digits (core::hex64) as the number, or none.
std::optional<std::uint64_t> parse_hex64(const std::string& text) {
  if (text.size() != 16) return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 16);
  if (ec != std::errc() || end != text.data() + text.size() || core::hex64(v) != text) return std::nullopt;
  return v;
}

// The "monte_carlo" block at `where`.
MonteCarloRecord monte_carlo_from_json(const json& m, const std::string& where) {
  if (!m.is_object()) throw record_field_error(fmt::format("{} is {}, not an object", where, brief(m)));
  MonteCarloRecord r;
  const auto integer = [&](const char* field, std::int64_t lo, std::int64_t hi) {
    const json& v = m.contains(field) ? m[field] : json();
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi) {
      throw record_field_error(fmt::format("{}.{} is {}, not an integer in [{}, {}]", where, field, brief(v), lo, hi));
    }
    return v.get<std::int64_t>();
  };
  r.samples = integer("samples", 1, std::numeric_limits<std::int64_t>::max());
  r.failed_samples = integer("failed_samples", 0, r.samples);
  const json& seed = m.contains("seed") ? m["seed"] : json();
  const auto parsed = seed.is_string() ? parse_hex64(seed.get<std::string>()) : std::nullopt;
  if (!parsed) throw record_field_error(fmt::format("{}.seed is {}, not 16 hex digits", where, brief(seed)));
  r.seed = *parsed;
  if (!m.contains("responses") || !m["responses"].is_object()) {
    throw record_field_error(fmt::format("{}.responses is not an object", where));
  }
  for (const auto& [name, st] : m["responses"].items()) {
    const std::string at = fmt::format("{}.responses.{}", where, name);
    MonteCarloStatistics x;
    for (auto [field, target] :
         {std::pair{"mean", &x.mean}, std::pair{"sd", &x.sd}, std::pair{"p025", &x.p025}, std::pair{"p975", &x.p975}}) {
      const json& v = st.is_object() && st.contains(field) ? st[field] : json();
      if (!finite_number(v))
        throw record_field_error(fmt::format("{}.{} is {}, not a finite number", at, field, brief(v)));
      *target = v.get<double>();
    }
    if (x.sd < 0.0 || x.p025 > x.p975) {
      throw record_field_error(fmt::format("{}: sd {} < 0 or p025 {} > p975 {}", at, x.sd, x.p025, x.p975));
    }
    r.responses[name] = x;
  }
  return r;
}

// Derivatives by response name as JSON: NaN (an input not differentiated) as null, and all
// null (n of them) where a response has none.
json derivatives_json(const std::map<std::string, std::optional<std::vector<double>>>& derivatives, std::size_t n) {
  json out = json::object();
  for (const auto& [name, d] : derivatives) {
    json values = json::array();
    for (std::size_t k = 0; k < n; ++k) {
      const double v = d && k < d->size() ? (*d)[k] : std::numeric_limits<double>::quiet_NaN();
      values.push_back(std::isnan(v) ? json(nullptr) : json(v));
    }
    out[name] = values;
  }
  return out;
}

// The "derivatives" object of `s` at `where`: per response n finite numbers or nulls.
std::map<std::string, std::optional<std::vector<double>>> derivatives_from_json(const json& s, std::size_t n,
                                                                                const std::string& where) {
  if (!s.contains("derivatives") || !s["derivatives"].is_object() || s["derivatives"].empty()) {
    throw record_field_error(fmt::format("{} has no \"derivatives\" object", where));
  }
  std::map<std::string, std::optional<std::vector<double>>> r;
  for (const auto& [name, d] : s["derivatives"].items()) {
    if (!d.is_array() || d.size() != n) {
      throw record_field_error(fmt::format("{}.derivatives.{} is not {} numbers", where, name, n));
    }
    auto& out = r[name];
    if (std::all_of(d.begin(), d.end(), [](const json& v) { return v.is_null(); })) continue;
    out.emplace();
    for (const auto& v : d) {
      // A null among numbers: an input the model's method does not differentiate.
      if (!finite_number(v) && !v.is_null()) {
        throw record_field_error(
            fmt::format("{}.derivatives.{} holds {}, not a finite number or null", where, name, v.dump()));
      }
      out->push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
    }
  }
  return r;
}

// The "joint_inputs" block at `where`, its responses those of `derivatives` (the main block's).
JointInputsRecord joint_inputs_from_json(const json& j, const std::string& where,
                                         const std::map<std::string, std::optional<std::vector<double>>>& derivatives) {
  if (!j.is_object()) throw record_field_error(fmt::format("{} is {}, not an object", where, brief(j)));
  const auto keys = sensitivity::joint_solid_input_keys();
  const json& in = j.contains("inputs") ? j["inputs"] : json();
  if (!in.is_array() || in.size() != keys.size()) {
    throw record_field_error(
        fmt::format("{}.inputs is {}, not the {} joint input keys", where, brief(in), keys.size()));
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (in[k] != keys[k])
      throw record_field_error(fmt::format("{}.inputs[{}] is {}, not \"{}\"", where, k, in[k].dump(), keys[k]));
  }
  JointInputsRecord r;
  const json& symbols = j.contains("symbols") ? j["symbols"] : json();
  if (!symbols.is_array() || symbols.size() != keys.size() ||
      !std::all_of(symbols.begin(), symbols.end(), [](const json& v) { return v.is_string(); })) {
    throw record_field_error(fmt::format("{}.symbols is not {} texts", where, keys.size()));
  }
  for (const auto& v : symbols) r.symbols.push_back(v.get<std::string>());
  const json& values = j.contains("input_values") ? j["input_values"] : json();
  if (!values.is_array() || values.size() != keys.size()) {
    throw record_field_error(fmt::format("{}.input_values is not {} numbers", where, keys.size()));
  }
  for (const auto& v : values) {
    if (!finite_number(v))
      throw record_field_error(fmt::format("{}.input_values holds {}, not a finite number", where, v.dump()));
    r.values.push_back(v.get<double>());
  }
  r.derivatives = derivatives_from_json(j, keys.size(), where);
  for (const auto& [name, d] : derivatives) {
    const auto it = r.derivatives.find(name);
    if (it == r.derivatives.end()) {
      throw record_field_error(
          fmt::format("{}.derivatives has no \"{}\", which the model's derivatives have", where, name));
    }
    // A response without a derivative (a repeated eigenvalue) has none in any input.
    if (!d && it->second) {
      throw record_field_error(
          fmt::format("{}.derivatives.{} has numbers where the model's derivatives are all null", where, name));
    }
  }
  if (r.derivatives.size() != derivatives.size()) {
    throw record_field_error(fmt::format("{}.derivatives has {} responses, not the model's {}", where,
                                         r.derivatives.size(), derivatives.size()));
  }
  return r;
}

}  // namespace

MonteCarloRecord monte_carlo_record(const std::vector<sensitivity::ResponseBand>& bands, std::int64_t samples,
                                    std::int64_t failed, std::uint64_t seed) {
  MonteCarloRecord r{samples, failed, seed, {}};
  for (const auto& b : bands) {
    if (b.samples > 0 && std::isfinite(b.mc_mean) && std::isfinite(b.mc_sd) && std::isfinite(b.mc_p025) &&
        std::isfinite(b.mc_p975)) {
      r.responses[b.name] = {b.mc_mean, b.mc_sd, b.mc_p025, b.mc_p975};
    }
  }
  return r;
}

SensitivityRecord sensitivity_record(const std::vector<sensitivity::Response>& responses,
                                     const sensitivity::InputValues& inputs,
                                     const std::optional<sensitivity::UncertaintySpec>& spread,
                                     const std::vector<sensitivity::Response>& at_centre,
                                     const std::array<bool, sensitivity::kInputCount>& differentiated) {
  SensitivityRecord out;
  for (const auto& i : sensitivity::input_table()) out.input_values.push_back(sensitivity::value(inputs, i.input));
  for (const auto& r : responses) {
    if (!sensitivity::is_principal(r)) continue;
    auto& d = out.derivatives[r.name];
    if (!r.differentiable) continue;
    d.emplace();
    for (const auto& i : sensitivity::input_table()) {
      const std::size_t k = sensitivity::slot(i.input);
      if (!differentiated[k]) {
        d->push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      if (!std::isfinite(r.derivative[k])) {
        throw core::Error(core::ErrorKind::numerical,
                          fmt::format("the derivative d{}/d{} is {} at this pose (an overflow or a singular model)",
                                      r.name, i.symbol, r.derivative[k]));
      }
      d->push_back(r.derivative[k]);
    }
  }
  if (spread && !spread->inputs.empty()) {
    std::vector<sensitivity::Response> kept;
    for (const auto& r : at_centre) {
      if (sensitivity::is_principal(r)) kept.push_back(r);
    }
    std::map<std::string, double> sd, centre;
    for (const auto& b : sensitivity::first_order_bands(kept, *spread)) {
      if (std::isfinite(b.first_order_sd) && std::isfinite(b.centre)) {
        sd[b.name] = b.first_order_sd;
        centre[b.name] = b.centre;
      }
    }
    out.first_order_sd = std::move(sd);
    out.first_order_centre = std::move(centre);
    out.spread = spread_text(*spread) + " (first order about the centres)";
  }
  return out;
}

JointInputsRecord joint_inputs_record(const std::vector<sensitivity::Response>& responses,
                                      const std::vector<sensitivity::JointInputSensitivity>& joint_inputs) {
  JointInputsRecord out;
  for (const auto& ji : joint_inputs) {
    out.symbols.push_back(ji.input.symbol);
    out.values.push_back(ji.input.value_si);
  }
  for (std::size_t r = 0; r < responses.size(); ++r) {
    if (!sensitivity::is_principal(responses[r])) continue;
    auto& d = out.derivatives[responses[r].name];
    if (!responses[r].differentiable) continue;
    d.emplace();
    for (const auto& ji : joint_inputs) {
      const double v = r < ji.derivative.size() ? ji.derivative[r] : std::numeric_limits<double>::quiet_NaN();
      if (ji.input.differentiated && !std::isfinite(v)) {
        throw core::Error(core::ErrorKind::numerical,
                          fmt::format("the derivative d{}/d({}) is {} at this pose (an overflow or a singular model)",
                                      responses[r].name, ji.input.symbol, v));
      }
      d->push_back(ji.input.differentiated ? v : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return out;
}

json to_json(const SensitivityRecord& r) {
  json keys = json::array();
  for (const auto& i : sensitivity::input_table()) keys.push_back(i.key);
  json out{{"inputs", keys},
           {"input_values", r.input_values},
           {"derivatives", derivatives_json(r.derivatives, keys.size())}};
  if (r.first_order_sd) out["first_order_sd"] = *r.first_order_sd;
  if (r.first_order_centre) out["first_order_centre"] = *r.first_order_centre;
  if (r.spread) out["spread"] = *r.spread;
  if (r.monte_carlo) {
    json responses = json::object();
    for (const auto& [name, x] : r.monte_carlo->responses)
      responses[name] = {{"mean", x.mean}, {"sd", x.sd}, {"p025", x.p025}, {"p975", x.p975}};
    out["monte_carlo"] = {{"samples", r.monte_carlo->samples},
                          {"failed_samples", r.monte_carlo->failed_samples},
                          {"seed", core::hex64(r.monte_carlo->seed)},
                          {"responses", responses}};
  }
  if (r.joint_inputs) {
    const auto joint_keys = sensitivity::joint_solid_input_keys();
    out["joint_inputs"] = {{"inputs", joint_keys},
                           {"symbols", r.joint_inputs->symbols},
                           {"input_values", r.joint_inputs->values},
                           {"derivatives", derivatives_json(r.joint_inputs->derivatives, joint_keys.size())}};
  }
  return out;
}

SensitivityRecord sensitivity_record_from_json(const json& s, const std::string& where) {
  if (!s.is_object()) throw record_field_error(fmt::format("{} is {}, not an object", where, brief(s)));
  const auto& table = sensitivity::input_table();
  if (!s.contains("inputs") || !s["inputs"].is_array() || s["inputs"].size() != table.size()) {
    throw record_field_error(fmt::format("{}.inputs is not the {} input keys", where, table.size()));
  }
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (s["inputs"][k] != table[k].key) {
      throw record_field_error(
          fmt::format("{}.inputs[{}] is {}, not \"{}\"", where, k, s["inputs"][k].dump(), table[k].key));
    }
  }
  if (!s.contains("input_values") || !s["input_values"].is_array() || s["input_values"].size() != table.size()) {
    throw record_field_error(fmt::format("{}.input_values is not {} numbers", where, table.size()));
  }
  SensitivityRecord r;
  for (const auto& v : s["input_values"]) {
    if (!finite_number(v))
      throw record_field_error(fmt::format("{}.input_values holds {}, not a finite number", where, v.dump()));
    r.input_values.push_back(v.get<double>());
  }
  r.derivatives = derivatives_from_json(s, table.size(), where);
  if (s.contains("first_order_sd")) r.first_order_sd = number_map(s, "first_order_sd", true, where);
  if (s.contains("first_order_centre")) r.first_order_centre = number_map(s, "first_order_centre", false, where);
  if (s.contains("spread")) {
    if (!s["spread"].is_string())
      throw record_field_error(fmt::format("{}.spread is {}, not text", where, brief(s["spread"])));
    r.spread = s["spread"].get<std::string>();
  }
  if (s.contains("monte_carlo")) r.monte_carlo = monte_carlo_from_json(s["monte_carlo"], where + ".monte_carlo");
  if (s.contains("joint_inputs"))
    r.joint_inputs = joint_inputs_from_json(s["joint_inputs"], where + ".joint_inputs", r.derivatives);
  return r;
}

}  // namespace pkm::batch
