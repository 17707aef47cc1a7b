#include "batch/record_extrapolation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "batch/record_values.hpp"
#include "pipeline/extrapolated_solid.hpp"

namespace pkm::batch {

using nlohmann::json;

namespace {

std::array<double, 6> six(const core::Vector6& v) {
  std::array<double, 6> a{};
  for (int k = 0; k < 6; ++k) a[static_cast<std::size_t>(k)] = v[k];
  return a;
}

// b[field] as an array of n entries, each passing `ok` (else the defect names the entry).
template <class Ok>
const json& checked_array(const json& b, const char* field, std::size_t n, Ok ok, const char* what,
                          const std::string& where) {
  if (!b.contains(field) || !b[field].is_array() || b[field].size() != n) {
    throw record_field_error(fmt::format("{}.{} is {}, not {} entries ({} each)", where, field,
                                         b.contains(field) ? brief(b[field]) : "absent", n, what));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok(b[field][i]))
      throw record_field_error(fmt::format("{}.{}[{}] is {}, not {}", where, field, i, brief(b[field][i]), what));
  }
  return b[field];
}

int entry_count(const json& b, const char* field, const std::string& where) {
  if (!b.contains(field) || !b[field].is_number_integer() || b[field].get<long long>() < 0 ||
      b[field].get<long long>() > 21) {
    throw record_field_error(fmt::format("{}.{} is {}, not an integer in [0, 21]", where, field,
                                         b.contains(field) ? brief(b[field]) : "absent"));
  }
  return b[field].get<int>();
}

// std::array as a JSON array (through a vector: GCC's null-dereference analysis trips on
// nlohmann's conversion of std::array).
template <class T, std::size_t N>
json array_json(const std::array<T, N>& a) {
  return std::vector<T>(a.begin(), a.end());
}

}  // namespace

ExtrapolationRecord extrapolation_record(const pipeline::ExtrapolatedSolidLeg& leg) {
  const auto& x = leg.stiffness;
  ExtrapolationRecord r;
  r.ratio = leg.ratio;
  r.element_sizes_m = leg.element_sizes_m;
  r.dofs = leg.dofs;
  for (std::size_t l = 0; l < 3; ++l) r.eigenvalues[l] = six(x.eigenvalues[l]);
  for (int k = 0; k < 6; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (std::isfinite(x.eigenvalue_orders[k])) r.eigenvalue_orders[i] = x.eigenvalue_orders[k];
    r.eigenvalue_extrapolated[i] = x.eigenvalue_extrapolated[i];
  }
  r.extrapolated_eigenvalues = six(x.extrapolated_eigenvalues);
  r.order_band = {leg.band.min, leg.band.max};
  r.significant_entries = x.significant_entries;
  r.extrapolated_entries = x.extrapolated_entries;
  r.rule = fmt::format(
      "levels coarse to fine; the symmetric part's entries (|K_ij| >= {:g} max|K|) and the ascending eigenvalues each "
      "extrapolated with its own observed order p when monotone with p in the order band [{:g}, {:g}], otherwise the "
      "finest level's value",
      fem::kSignificance, leg.band.min, leg.band.max);
  return r;
}

json to_json(const ExtrapolationRecord& r) {
  json orders = json::array(), eigenvalues = json::array();
  for (const auto& o : r.eigenvalue_orders) orders.push_back(o ? json(*o) : json(nullptr));
  for (const auto& level : r.eigenvalues) eigenvalues.push_back(array_json(level));
  json j{{"ratio", r.ratio},
         {"element_sizes_m", array_json(r.element_sizes_m)},
         {"dofs", array_json(r.dofs)},
         {"eigenvalues", eigenvalues},
         {"eigenvalue_orders", orders},
         {"eigenvalue_extrapolated", array_json(r.eigenvalue_extrapolated)},
         {"extrapolated_eigenvalues", array_json(r.extrapolated_eigenvalues)},
         {"order_band", array_json(r.order_band)},
         {"significant_entries", r.significant_entries},
         {"extrapolated_entries", r.extrapolated_entries}};
  if (!r.rule.empty()) j["rule"] = r.rule;
  return j;
}

ExtrapolationRecord extrapolation_record_from_json(const json& b, const std::string& where) {
  if (!b.is_object()) throw record_field_error(fmt::format("{} is {}, not an object", where, brief(b)));
  ExtrapolationRecord r;
  if (!b.contains("ratio") || !finite_number(b["ratio"]) || !(b["ratio"].get<double>() > 1.0)) {
    throw record_field_error(
        fmt::format("{}.ratio is {}, not a number > 1", where, b.contains("ratio") ? brief(b["ratio"]) : "absent"));
  }
  r.ratio = b["ratio"].get<double>();
  const auto positive = [](const json& v) { return finite_number(v) && v.get<double>() > 0.0; };
  const json& h = checked_array(b, "element_sizes_m", 3, positive, "a positive number", where);
  for (std::size_t l = 0; l < 3; ++l) r.element_sizes_m[l] = h[l].get<double>();
  if (!(r.element_sizes_m[0] > r.element_sizes_m[1] && r.element_sizes_m[1] > r.element_sizes_m[2])) {
    throw record_field_error(fmt::format("{}.element_sizes_m is {}, not coarse to fine", where, brief(h)));
  }
  const auto count = [](const json& v) { return v.is_number_integer() && v.get<long long>() > 0; };
  const json& dofs = checked_array(b, "dofs", 3, count, "a positive integer", where);
  for (std::size_t l = 0; l < 3; ++l) r.dofs[l] = dofs[l].get<std::int64_t>();
  const auto six_finite = [](const json& v) {
    if (!v.is_array() || v.size() != 6) return false;
    for (const auto& e : v)
      if (!finite_number(e)) return false;
    return true;
  };
  const json& eig = checked_array(b, "eigenvalues", 3, six_finite, "six finite numbers", where);
  for (std::size_t l = 0; l < 3; ++l) r.eigenvalues[l] = eig[l].get<std::array<double, 6>>();
  const json& band = checked_array(b, "order_band", 2, positive, "a positive number", where);
  r.order_band = {band[0].get<double>(), band[1].get<double>()};
  const auto order = [](const json& v) { return v.is_null() || finite_number(v); };
  const json& orders = checked_array(b, "eigenvalue_orders", 6, order, "a finite number or null", where);
  const auto boolean = [](const json& v) { return v.is_boolean(); };
  const json& extrapolated = checked_array(b, "eigenvalue_extrapolated", 6, boolean, "true or false", where);
  const json& star = checked_array(b, "extrapolated_eigenvalues", 6, finite_number, "a finite number", where);
  for (std::size_t k = 0; k < 6; ++k) {
    if (!orders[k].is_null()) r.eigenvalue_orders[k] = orders[k].get<double>();
    r.eigenvalue_extrapolated[k] = extrapolated[k].get<bool>();
    r.extrapolated_eigenvalues[k] = star[k].get<double>();
  }
  r.significant_entries = entry_count(b, "significant_entries", where);
  r.extrapolated_entries = entry_count(b, "extrapolated_entries", where);
  if (r.extrapolated_entries > r.significant_entries) {
    throw record_field_error(fmt::format("{}.extrapolated_entries {} exceeds significant_entries {}", where,
                                         r.extrapolated_entries, r.significant_entries));
  }
  if (b.contains("rule")) {
    if (!b["rule"].is_string())
      throw record_field_error(fmt::format("{}.rule is {}, not text", where, brief(b["rule"])));
    r.rule = b["rule"].get<std::string>();
  }
  return r;
}

}  // namespace pkm::batch
