#include "analytic/subworkspace.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analytic/errors.hpp"
#include "analytic/stiffness_model.hpp"
#include "core/units.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pkm::analytic {

namespace {
using core::kPi;
double lerp(double lo, double hi, double u) {
  return lo + (hi - lo) * u;
}
}  // namespace

geometry::PoseCoordinates subworkspace_pose(const geometry::LegParameters& p, geometry::Configuration c, double u1,
                                            double u2) noexcept {
  const double b = p.end_link_m;
  if (c == geometry::Configuration::I) {
    const double alpha = lerp(-0.018 * kPi, 0.018 * kPi, u1);
    const double beta = lerp(-0.09 * kPi, 0.09 * kPi, u2);
    return {c, {alpha, beta, 0.195 + b - b * std::cos(beta)}};
  }
  const double alpha = kPi / 6.0 + lerp(-0.0058 * kPi, 0.0058 * kPi, u1);
  const double gamma = lerp(-0.0175 * kPi, 0.0175 * kPi, u2);
  const double a = p.platform_side_m, l1 = p.link_length_prrs_m;
  const double reach = p.actuator_zero_length_m + p.segment_initial_m + p.segment_middle_m + p.dc_m / 2.0 +
                       p.segment_end_m / 2.0 - a / 2.0;
  const double yc = std::sqrt(3.0) / 6.0 * a * std::cos(alpha) - std::sqrt(std::max(0.0, l1 * l1 - reach * reach)) -
                    b * std::sin(alpha) + b * std::sin(alpha) * std::cos(gamma);
  return {c, {alpha, gamma, yc}};
}

std::vector<SweepPoint> sweep_subworkspace(const geometry::LegParameters& p, const ModelConstants& model,
                                           geometry::Configuration c, const SubworkspaceGrid& grid) {
  if (grid.n1 < 2 || grid.n2 < 2 || grid.n1 > 100000 || grid.n2 > 100000) {
    throw OptionsError(fmt::format("sub-workspace grid {}x{}: each count must be in [2, 100000]", grid.n1, grid.n2));
  }
  std::vector<SweepPoint> out;
  out.reserve(static_cast<std::size_t>(grid.n1) * static_cast<std::size_t>(grid.n2));
  for (int i = 0; i < grid.n1; ++i) {
    for (int j = 0; j < grid.n2; ++j) {
      SweepPoint pt;
      pt.i1 = i;
      pt.i2 = j;
      pt.pose = subworkspace_pose(p, c, static_cast<double>(i) / (grid.n1 - 1), static_cast<double>(j) / (grid.n2 - 1));
      if (auto st = geometry::try_inverse_kinematics(p, pt.pose)) {
        const Matrix6 k = stiffness_matrix(model, *st);
        for (int d = 0; d < 6; ++d) pt.diagonal[static_cast<std::size_t>(d)] = k(d, d);
        pt.feasible = true;
      }
      out.push_back(pt);
    }
  }
  return out;
}

namespace {

std::vector<double> series(const std::vector<SweepPoint>& pts, int d) {
  std::vector<double> v;
  for (const auto& p : pts) {
    if (p.feasible) v.push_back(p.diagonal[static_cast<std::size_t>(d)]);
  }
  return v;
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0.0 || syy == 0.0) return 0.0;
  return sxy / std::sqrt(sxx * syy);
}

// min over the feasible points and the `others` of k_dom / k_other (dominant_larger) or
// k_other / k_dom.
double min_ratio(const std::vector<SweepPoint>& pts, int dom, std::initializer_list<int> others, bool dominant_larger) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) {
    if (!p.feasible) continue;
    for (int o : others) {
      const double kd = p.diagonal[static_cast<std::size_t>(dom)], ko = p.diagonal[static_cast<std::size_t>(o)];
      r = std::min(r, dominant_larger ? kd / ko : ko / kd);
    }
  }
  return r;
}

double symmetry_defect(const std::vector<SweepPoint>& pts, const SubworkspaceGrid& g) {
  double worst = 0.0, scale = 0.0;
  for (const auto& p : pts) {
    if (!p.feasible) continue;
    const auto& q = pts[static_cast<std::size_t>(p.i1 * g.n2 + (g.n2 - 1 - p.i2))];
    if (!q.feasible) return std::numeric_limits<double>::infinity();
    for (std::size_t d = 0; d < 6; ++d) {
      worst = std::max(worst, std::abs(p.diagonal[d] - q.diagonal[d]) / std::max(std::abs(p.diagonal[d]), 1e-300));
      scale = std::max(scale, std::abs(p.diagonal[d]));
    }
  }
  return scale > 0.0 ? worst : 0.0;
}

double relative_range(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  return (*hi - *lo) / mean;
}

}  // namespace

std::vector<ClaimCheck> check_section42_claims(geometry::Configuration c, const std::vector<SweepPoint>& points,
                                               const SubworkspaceGrid& grid) {
  std::vector<ClaimCheck> out;
  const char* names[6] = {"kx", "ky", "kz", "ku", "kv", "kw"};
  std::size_t feasible = 0;
  for (const auto& p : points) feasible += p.feasible ? 1 : 0;
  if (feasible < 3) {
    out.push_back({"sub-workspace reachable", "feasible grid points", static_cast<double>(feasible), 3.0, false});
    return out;
  }
  auto ratio = [&](const char* claim, int dom, int o1, int o2, bool dominant_larger) {
    const double v = min_ratio(points, dom, {o1, o2}, dominant_larger);
    const std::string m = dominant_larger
                              ? fmt::format("min over grid of {0}/{1} and {0}/{2}", names[dom], names[o1], names[o2])
                              : fmt::format("min over grid of {1}/{0} and {2}/{0}", names[dom], names[o1], names[o2]);
    out.push_back({claim, m, v, 5.0, v >= 5.0});
  };
  auto corr = [&](const char* claim, int d1, int d2, bool antipodal) {
    const double r = correlation(series(points, d1), series(points, d2));
    out.push_back({claim, fmt::format("Pearson correlation of {} and {} over the grid", names[d1], names[d2]), r,
                   antipodal ? -0.7 : 0.7, antipodal ? r <= -0.7 : r >= 0.7});
  };
  const double sym = symmetry_defect(points, grid);
  if (c == geometry::Configuration::I) {
    ratio("kz is significantly larger than kx and ky", 2, 0, 1, true);
    ratio("kw is much lower than ku and kv", 5, 3, 4, false);
    out.push_back({"all variations are symmetric about beta = 0", "max relative |k(alpha, beta) - k(alpha, -beta)|",
                   sym, 1e-9, sym <= 1e-9});
    corr("kx and ky have similar variation tendencies", 0, 1, false);
    for (int d : {0, 1}) {
      const double rr = relative_range(series(points, d));
      out.push_back({fmt::format("{} shows little change", names[d]), fmt::format("(max - min) / mean of {}", names[d]),
                     rr, 0.2, rr <= 0.2});
    }
    corr("kz, ku and kv have similar variation tendencies", 2, 3, false);
    corr("kz, ku and kv have similar variation tendencies", 2, 4, false);
    corr("kz, ku and kv have similar variation tendencies", 3, 4, false);
  } else {
    ratio("kv is significantly lower than ku and kw", 4, 3, 5, false);
    out.push_back({"all variations are symmetric about gamma = 0",
                   "max relative |k(alpha', gamma) - k(alpha', -gamma)|", sym, 1e-9, sym <= 1e-9});
    corr("kx and ky have antipodal variation tendencies", 0, 1, true);
    corr("kz, ku and kv have similar variation tendencies", 2, 3, false);
    corr("kz, ku and kv have similar variation tendencies", 2, 4, false);
    corr("kz, ku and kv have similar variation tendencies", 3, 4, false);
    corr("the variation tendency of ky is similar to that of kw", 1, 5, false);
  }
  return out;
}

}  // namespace pkm::analytic
