#pragma once
// How a results store names its models and comparisons: the record check, the table and the
// report's data.
#include <string>
#include <vector>

namespace pkm::batch {

/// True for an FE model name ("fe_beam", "fe_solid").
[[nodiscard]] inline bool is_fe_model_name(const std::string& m) {
  return m.rfind("fe_", 0) == 0;
}

/// "fe:analytic" for every FE x analytic pair of `models`, in model order.
[[nodiscard]] inline std::vector<std::string> comparison_names(const std::vector<std::string>& models) {
  std::vector<std::string> out;
  for (const auto& f : models) {
    if (!is_fe_model_name(f)) continue;
    for (const auto& a : models) {
      if (!is_fe_model_name(a)) out.push_back(f + ":" + a);
    }
  }
  return out;
}

/// "later:earlier" for every pair of FE models of `models` (e.g. "fe_solid_reduced:fe_beam"):
/// the report's FE-vs-FE maps, (later - earlier)/|earlier| of each diagonal entry.
[[nodiscard]] inline std::vector<std::string> fe_pair_names(const std::vector<std::string>& models) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < models.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (is_fe_model_name(models[i]) && is_fe_model_name(models[j])) out.push_back(models[j] + ":" + models[i]);
  return out;
}

}  // namespace pkm::batch
