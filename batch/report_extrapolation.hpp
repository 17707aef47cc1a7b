#pragma once
// For the batch report: the Richardson-extrapolated solid leg (the fe_solid_reduced_extrapolated
// model, pipeline/extrapolated_solid.hpp) over a pose set. Per ascending eigenvalue: at how many
// poses its three levels were monotone and extrapolated, the range and median of its observed
// order, and the estimated discretisation error of the finest mesh, |lambda_fine - lambda*| /
// |lambda*|, its largest (and where) and mean, and the change between the two finest meshes; per
// pose the order, that error and that change, for the maps.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/pose_record.hpp"

namespace pkm::batch {

/// `poses` the set's poses (each with "key" and "index"), `records` the store's records by key,
/// `model` the extrapolated model's name. null when no record of the set has its "richardson"
/// block. Otherwise {"model", "ratio", "element_sizes_m", "order_band", "poses": n, "entries":
/// {"significant", "extrapolated"} summed over the poses, "eigenvalues": [6]{"monotone",
/// "extrapolated", "finest_change_max", "finest_change_mean", "order_min", "order_median",
/// "order_max", "error_max", "error_mean", "where_index"} (order and error keys only where some
/// pose was extrapolated), "order", "error" and "finest_change": [6][poses]} (null where a pose
/// has no value). The finest change is |lambda_fine - lambda_medium| / |lambda_fine|.
[[nodiscard]] nlohmann::json extrapolation_summary(const nlohmann::json& poses,
                                                   const std::map<std::string, PoseRecord>& records,
                                                   const std::string& model);

}  // namespace pkm::batch
