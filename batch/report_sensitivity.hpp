#pragma once
// The sensitivity maps of a grid set for the batch report: per model and diagonal entry, the
// elasticity (p/K) dK/dp of every input (with bonded joint solids also the joint solids' own)
// at every pose, the dominant input (largest |elasticity|; none where no |elasticity| exceeds
// 1e-9, the rounding of an input that does not move K) and, with the case's uncertain inputs, the first-order relative
// band sd(K)/K and the entry at the spread's centres (where the first order is taken: the band's middle).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/pose_record.hpp"

namespace pkm::batch {

/// `poses` the set's poses (each with "key"), `records` the store's records by key. Returns
/// {model: {"inputs": [symbols] (the case's inputs, sensitivity::input_table() order, then for a
/// leg with bonded joint solids the joint solids' own), "elasticity": [6][inputs][poses], "dominant": [6][poses]
/// (input index or null, among the inputs the model differentiates), "dominant_share":
/// [6]{symbol: share of the poses}, "not_differentiated": [symbols] (null at every pose: the
/// reduced solid leg's D, d and architecture), "joint_inputs_from" (with bonded joint solids: the
/// index of the first joint solid's input in "inputs"), "relative_sd":
/// [6][poses], "centre": [6][poses] (N/m, in the record's convention) and "spread": text (when
/// recorded), and with [study] monte_carlo_samples "monte_carlo": {"samples" (per pose),
/// "failed_samples" (over the set), "relative_sd": [6][poses] (the Monte Carlo sd over |K| at the
/// centres), "sd_ratio": [6][poses] (Monte Carlo sd / first-order sd), "mean_shift": [6][poses]
/// ((Monte Carlo mean - K at the centres) / first-order sd), "p025", "p975": [6][poses]
/// (N/m)}}} for the
/// models whose records carry a "sensitivity" block; an empty object when none does.
[[nodiscard]] nlohmann::json sensitivity_map_data(const nlohmann::json& poses,
                                                  const std::map<std::string, PoseRecord>& records,
                                                  const std::vector<std::string>& models);

}  // namespace pkm::batch
