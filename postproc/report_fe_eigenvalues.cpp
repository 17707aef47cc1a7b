#include "postproc/report_fe_eigenvalues.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "postproc/stiffness_comparison.hpp"

namespace pkm::postproc {
namespace {

Eigen::Matrix<double, 6, 1> ascending_eigenvalues(const nlohmann::json& k) {
  Matrix6 m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      m(i, j) = k.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>();
  return symmetric_eigenvalues(m);
}

}  // namespace

nlohmann::json fe_eigenvalue_change(const nlohmann::json& poses, const std::map<std::string, nlohmann::json>& records,
                                    const std::string& a, const std::string& b) {
  std::array<double, 6> lo{}, hi{}, sum{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  std::size_t n = 0;
  for (const auto& p : poses) {
    const auto it = records.find(p.at("key").get<std::string>());
    if (it == records.end() || !it->second.contains("models")) continue;
    const auto& models = it->second.at("models");
    if (!models.contains(a) || !models.contains(b) || !models.at(a).contains("k") || !models.at(b).contains("k")) {
      continue;
    }
    const auto ea = ascending_eigenvalues(models.at(a).at("k")), eb = ascending_eigenvalues(models.at(b).at("k"));
    ++n;
    for (std::size_t i = 0; i < 6; ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      const double x = (ea[r] - eb[r]) / std::abs(eb[r]);
      lo[i] = std::min(lo[i], x);
      hi[i] = std::max(hi[i], x);
      sum[i] += x;
    }
  }
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < 6; ++i) {
    if (n == 0) {
      out.push_back({{"n", 0}});
    } else {
      out.push_back({{"n", n}, {"min", lo[i]}, {"max", hi[i]}, {"mean", sum[i] / static_cast<double>(n)}});
    }
  }
  return out;
}

}  // namespace pkm::postproc
