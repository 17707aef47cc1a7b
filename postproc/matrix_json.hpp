#pragma once
// A 6x6 matrix as JSON: an array of six rows of six numbers, row-major.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace pkm::postproc {

[[nodiscard]] nlohmann::json matrix_json(const Eigen::Matrix<double, 6, 6>& m);

}  // namespace pkm::postproc
