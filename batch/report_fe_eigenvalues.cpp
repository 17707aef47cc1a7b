#include "batch/report_fe_eigenvalues.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "postproc/stiffness_comparison.hpp"

namespace pkm::batch {

nlohmann::json fe_eigenvalue_change(const nlohmann::json& poses, const std::map<std::string, PoseRecord>& records,
                                    const std::string& a, const std::string& b) {
  std::array<double, 6> lo{}, hi{}, sum{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  std::size_t n = 0;
  for (const auto& p : poses) {
    const auto it = records.find(p.at("key").get<std::string>());
    if (it == records.end()) continue;
    const auto ma = it->second.models.find(a), mb = it->second.models.find(b);
    if (ma == it->second.models.end() || mb == it->second.models.end()) continue;
    const auto ea = postproc::symmetric_eigenvalues(ma->second.k), eb = postproc::symmetric_eigenvalues(mb->second.k);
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

}  // namespace pkm::batch
