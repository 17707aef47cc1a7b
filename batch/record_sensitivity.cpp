#include "batch/record_sensitivity.hpp"

#include "batch/record_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace pkm::batch {

using nlohmann::json;

namespace {

bool recorded(const sensitivity::Response& r) {
  const std::string& n = r.name;
  const bool diagonal = n.size() == 3 && n[0] == 'K' && n[1] == n[2];
  return diagonal || n.rfind("lambda", 0) == 0 || n == "trace_compliance" || n == "ksi";
}

std::string spread_text(const sensitivity::UncertaintySpec& spec) {
  std::string s;
  for (const auto& u : spec.inputs) {
    const auto& i = sensitivity::info(u.input);
    s += fmt::format("{}{} {} [{:.4g}, {:.4g}] {}", s.empty() ? "" : "; ", i.symbol,
                     u.distribution == sensitivity::Distribution::interval ? "uniform on" : "normal (mean, sd)", u.a,
                     u.b, i.si_unit);
  }
  return s;
}

}  // namespace

json sensitivity_block(const std::vector<sensitivity::Response>& responses, const sensitivity::InputValues& inputs,
                       const std::optional<sensitivity::UncertaintySpec>& spread,
                       const std::vector<sensitivity::Response>& at_centre) {
  json keys = json::array(), values = json::array();
  for (const auto& i : sensitivity::input_table()) {
    keys.push_back(i.key);
    values.push_back(sensitivity::value(inputs, i.input));
  }
  json derivatives = json::object();
  for (const auto& r : responses) {
    if (!recorded(r)) continue;
    json d = json::array();
    for (double x : r.derivative) d.push_back(r.differentiable ? json(x) : json(nullptr));
    derivatives[r.name] = d;
  }
  json out{{"inputs", keys}, {"input_values", values}, {"derivatives", derivatives}};
  if (spread && !spread->inputs.empty()) {
    std::vector<sensitivity::Response> kept;
    for (const auto& r : at_centre) {
      if (recorded(r)) kept.push_back(r);
    }
    json sd = json::object(), centre = json::object();
    for (const auto& b : sensitivity::first_order_bands(kept, *spread)) {
      if (std::isfinite(b.first_order_sd) && std::isfinite(b.centre)) {
        sd[b.name] = b.first_order_sd;
        centre[b.name] = b.centre;
      }
    }
    out["first_order_sd"] = sd;
    out["first_order_centre"] = centre;
    out["spread"] = spread_text(*spread) + " (first order about the centres)";
  }
  return out;
}

std::string sensitivity_block_defect(const json& s, const std::string& where) {
  if (!s.is_object()) return fmt::format("{} is not an object", where);
  const auto& table = sensitivity::input_table();
  if (!s.contains("inputs") || !s["inputs"].is_array() || s["inputs"].size() != table.size()) {
    return fmt::format("{}.inputs is not the {} input keys", where, table.size());
  }
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (s["inputs"][k] != table[k].key) {
      return fmt::format("{}.inputs[{}] is {}, not \"{}\"", where, k, s["inputs"][k].dump(), table[k].key);
    }
  }
  if (!s.contains("input_values") || !s["input_values"].is_array() || s["input_values"].size() != table.size()) {
    return fmt::format("{}.input_values is not {} numbers", where, table.size());
  }
  for (const auto& v : s["input_values"]) {
    if (!finite_number(v)) return fmt::format("{}.input_values holds {}, not a finite number", where, v.dump());
  }
  if (!s.contains("derivatives") || !s["derivatives"].is_object() || s["derivatives"].empty()) {
    return fmt::format("{} has no \"derivatives\" object", where);
  }
  for (const auto& [name, d] : s["derivatives"].items()) {
    if (!d.is_array() || d.size() != table.size()) {
      return fmt::format("{}.derivatives.{} is not {} numbers", where, name, table.size());
    }
    const bool none = std::all_of(d.begin(), d.end(), [](const json& v) { return v.is_null(); });
    if (none) continue;
    for (const auto& v : d) {
      if (!finite_number(v))
        return fmt::format("{}.derivatives.{} holds {}, not a finite number", where, name, v.dump());
    }
  }
  if (s.contains("first_order_sd")) {
    if (!s["first_order_sd"].is_object()) return fmt::format("{}.first_order_sd is not an object", where);
    for (const auto& [name, v] : s["first_order_sd"].items()) {
      if (!finite_number(v) || v.get<double>() < 0.0) {
        return fmt::format("{}.first_order_sd.{} is {}, not a finite number >= 0", where, name, v.dump());
      }
    }
  }
  if (s.contains("first_order_centre")) {
    if (!s["first_order_centre"].is_object()) return fmt::format("{}.first_order_centre is not an object", where);
    for (const auto& [name, v] : s["first_order_centre"].items()) {
      if (!finite_number(v))
        return fmt::format("{}.first_order_centre.{} is {}, not a finite number", where, name, v.dump());
    }
  }
  return {};
}

}  // namespace pkm::batch
