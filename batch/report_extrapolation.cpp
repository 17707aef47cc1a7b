#include "batch/report_extrapolation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace pkm::batch {

using nlohmann::json;

namespace {

json six_arrays() {
  json a = json::array();
  for (int k = 0; k < 6; ++k) a.push_back(json::array());
  return a;
}

}  // namespace

json extrapolation_summary(const json& poses, const std::map<std::string, PoseRecord>& records,
                           const std::string& model) {
  json out = {{"model", model}};
  json order = six_arrays(), error = six_arrays(), change = six_arrays();
  std::array<std::vector<double>, 6> orders;
  std::array<double, 6> error_max{}, error_sum{}, change_max{}, change_sum{};
  std::array<std::size_t, 6> monotone{}, extrapolated{};
  std::array<json, 6> where;
  long long significant = 0, entries = 0;
  std::size_t n = 0;
  for (const auto& p : poses) {
    const auto it = records.find(p.at("key").get<std::string>());
    const ExtrapolationRecord* b = nullptr;
    if (it != records.end()) {
      const auto m = it->second.models.find(model);
      const auto* x = m == it->second.models.end() ? nullptr : std::get_if<ExtrapolatedFigures>(&m->second.figures);
      if (x != nullptr) b = &x->richardson;
    }
    if (b == nullptr) {
      for (std::size_t k = 0; k < 6; ++k) order[k].push_back(nullptr), error[k].push_back(nullptr);
      for (std::size_t k = 0; k < 6; ++k) change[k].push_back(nullptr);
      continue;
    }
    if (n++ == 0) {
      out["ratio"] = b->ratio;
      out["element_sizes_m"] = b->element_sizes_m;
      out["order_band"] = b->order_band;
    }
    significant += b->significant_entries;
    entries += b->extrapolated_entries;
    for (std::size_t k = 0; k < 6; ++k) {
      // The change between the two finest meshes, whether or not the three are asymptotic.
      const double fine = b->eigenvalues[2][k];
      const double c = std::abs(fine - b->eigenvalues[1][k]) / std::abs(fine);
      change[k].push_back(c);
      change_max[k] = std::max(change_max[k], c);
      change_sum[k] += c;
      const std::optional<double>& o = b->eigenvalue_orders[k];
      if (!o) {
        order[k].push_back(nullptr), error[k].push_back(nullptr);
        continue;
      }
      ++monotone[k];
      order[k].push_back(*o);
      if (!b->eigenvalue_extrapolated[k]) {
        error[k].push_back(nullptr);
        continue;
      }
      ++extrapolated[k];
      orders[k].push_back(*o);
      const double star = b->extrapolated_eigenvalues[k];
      const double e = std::abs(fine - star) / std::abs(star);
      error[k].push_back(e);
      error_sum[k] += e;
      if (e >= error_max[k]) error_max[k] = e, where[k] = p.at("index");
    }
  }
  if (n == 0) return nullptr;
  out["poses"] = n;
  out["entries"] = {{"significant", significant}, {"extrapolated", entries}};
  json per = json::array();
  for (std::size_t k = 0; k < 6; ++k) {
    json e = {{"monotone", monotone[k]},
              {"extrapolated", extrapolated[k]},
              {"finest_change_max", change_max[k]},
              {"finest_change_mean", change_sum[k] / static_cast<double>(n)}};
    if (extrapolated[k] > 0) {
      auto& o = orders[k];
      std::sort(o.begin(), o.end());
      const std::size_t m = o.size();
      e["order_min"] = o.front();
      e["order_max"] = o.back();
      e["order_median"] = m % 2 == 1 ? o[m / 2] : 0.5 * (o[m / 2 - 1] + o[m / 2]);
      e["error_max"] = error_max[k];
      e["error_mean"] = error_sum[k] / static_cast<double>(extrapolated[k]);
      e["where_index"] = where[k];
    }
    per.push_back(e);
  }
  out["eigenvalues"] = per;
  out["order"] = order;
  out["error"] = error;
  out["finest_change"] = change;
  return out;
}

}  // namespace pkm::batch
