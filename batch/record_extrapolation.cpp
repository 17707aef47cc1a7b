#include "batch/record_extrapolation.hpp"

#include "batch/record_values.hpp"

#include <fmt/format.h>

#include <cmath>

namespace pkm::batch {

using nlohmann::json;

namespace {

json vector_json(const core::Vector6& v) {
  return std::vector<double>(v.data(), v.data() + 6);
}

// "" when b[field] is an array of n entries that each pass `ok`.
template <class Ok>
std::string array_defect(const json& b, const char* field, std::size_t n, Ok ok, const char* what,
                         const std::string& where) {
  if (!b.contains(field) || !b[field].is_array() || b[field].size() != n) {
    return fmt::format("{}.{} is not {} {}", where, field, n, what);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok(b[field][i])) return fmt::format("{}.{}[{}] is {}, not {}", where, field, i, brief(b[field][i]), what);
  }
  return {};
}

}  // namespace

json extrapolation_block(const pipeline::ExtrapolatedSolidLeg& leg) {
  const auto& x = leg.stiffness;
  json orders = json::array();
  json extrapolated = json::array();
  for (int k = 0; k < 6; ++k) {
    orders.push_back(std::isfinite(x.eigenvalue_orders[k]) ? json(x.eigenvalue_orders[k]) : json(nullptr));
    extrapolated.push_back(x.eigenvalue_extrapolated[static_cast<std::size_t>(k)]);
  }
  return {
      {"ratio", leg.ratio},
      {"element_sizes_m", leg.element_sizes_m},
      {"dofs", leg.dofs},
      {"eigenvalues", {vector_json(x.eigenvalues[0]), vector_json(x.eigenvalues[1]), vector_json(x.eigenvalues[2])}},
      {"eigenvalue_orders", orders},
      {"eigenvalue_extrapolated", extrapolated},
      {"extrapolated_eigenvalues", vector_json(x.extrapolated_eigenvalues)},
      {"order_band", {leg.band.min, leg.band.max}},
      {"significant_entries", x.significant_entries},
      {"extrapolated_entries", x.extrapolated_entries},
      {"rule", fmt::format("levels coarse to fine; the symmetric part's entries (|K_ij| >= {:g} max|K|) and the "
                           "ascending eigenvalues each extrapolated with its own observed order p when monotone "
                           "with p in the order band [{:g}, {:g}], otherwise the finest level's value",
                           fem::kSignificance, leg.band.min, leg.band.max)}};
}

std::string extrapolation_block_defect(const json& b, const std::string& where) {
  if (!b.is_object()) return fmt::format("{} is not an object", where);
  if (!b.contains("ratio") || !finite_number(b["ratio"]) || !(b["ratio"].get<double>() > 1.0)) {
    return fmt::format("{}.ratio is {}, not a number > 1", where, b.contains("ratio") ? brief(b["ratio"]) : "absent");
  }
  const auto positive = [](const json& v) { return finite_number(v) && v.get<double>() > 0.0; };
  if (auto d = array_defect(b, "element_sizes_m", 3, positive, "a positive number", where); !d.empty()) return d;
  const auto& h = b["element_sizes_m"];
  if (!(h[0].get<double>() > h[1].get<double>() && h[1].get<double>() > h[2].get<double>())) {
    return fmt::format("{}.element_sizes_m is {}, not coarse to fine", where, brief(h));
  }
  const auto count = [](const json& v) { return v.is_number_integer() && v.get<long long>() > 0; };
  if (auto d = array_defect(b, "dofs", 3, count, "a positive integer", where); !d.empty()) return d;
  const auto six_finite = [](const json& v) {
    if (!v.is_array() || v.size() != 6) return false;
    for (const auto& e : v)
      if (!finite_number(e)) return false;
    return true;
  };
  if (auto d = array_defect(b, "eigenvalues", 3, six_finite, "six finite numbers", where); !d.empty()) return d;
  if (auto d = array_defect(b, "order_band", 2, positive, "a positive number", where); !d.empty()) return d;
  const auto order = [](const json& v) { return v.is_null() || finite_number(v); };
  if (auto d = array_defect(b, "eigenvalue_orders", 6, order, "a finite number or null", where); !d.empty()) return d;
  const auto boolean = [](const json& v) { return v.is_boolean(); };
  if (auto d = array_defect(b, "eigenvalue_extrapolated", 6, boolean, "true or false", where); !d.empty()) return d;
  if (auto d = array_defect(b, "extrapolated_eigenvalues", 6, finite_number, "a finite number", where); !d.empty()) {
    return d;
  }
  for (const char* f : {"significant_entries", "extrapolated_entries"}) {
    if (!b.contains(f) || !b[f].is_number_integer() || b[f].get<long long>() < 0 || b[f].get<long long>() > 21) {
      return fmt::format("{}.{} is {}, not an integer in [0, 21]", where, f, b.contains(f) ? brief(b[f]) : "absent");
    }
  }
  if (b["extrapolated_entries"].get<long long>() > b["significant_entries"].get<long long>()) {
    return fmt::format("{}.extrapolated_entries {} exceeds significant_entries {}", where,
                       b["extrapolated_entries"].get<long long>(), b["significant_entries"].get<long long>());
  }
  return {};
}

}  // namespace pkm::batch
