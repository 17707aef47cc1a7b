#pragma once
// For the batch report: how far the eigenvalues of one FE leg are from another's over a pose
// set (e.g. the beam leg with joint solids against the beam leg with joint springs). Each
// pose's two stiffness matrices (as recorded, in the case's convention) give their eigenvalues
// of the symmetric part, ascending, paired weakest with weakest; the change of eigenvalue i is
// (lambda_i(a) - lambda_i(b)) / |lambda_i(b)|.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/pose_record.hpp"

namespace pkm::batch {

/// `poses` the set's poses (each with "key"), `records` the store's records by key. Returns
/// [6]{"n", "min", "max", "mean"} of the signed change of each ascending eigenvalue over the
/// poses where both models have a K ({"n": 0} where none has).
[[nodiscard]] nlohmann::json fe_eigenvalue_change(const nlohmann::json& poses,
                                                  const std::map<std::string, PoseRecord>& records,
                                                  const std::string& a, const std::string& b);

}  // namespace pkm::batch
