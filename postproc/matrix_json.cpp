#include "postproc/matrix_json.hpp"

namespace pkm::postproc {

nlohmann::json matrix_json(const Eigen::Matrix<double, 6, 6>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace pkm::postproc
