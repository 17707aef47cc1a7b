#pragma once
// Central finite differences of the stiffness responses, the independent check of the exact
// derivatives. Step: h = 1e-4 |p| (relative), so the truncation error of the central
// difference is ~ (h/p)^2 / 6 ~ 2e-9 of the derivative for the power laws of these models; the
// architecture's inputs, which enter through the kinematics, take Richardson's extrapolation of
// the steps h and h/2 (below).
// Its rounding error is delta_R / h, with delta_R the absolute rounding of R computed from a
// K whose entries carry errors of eps ||K|| (rounding(), first-order perturbation theory):
//   entries, eigenvalues: eps ||K||;  det: |det| eps ||K|| sum 1/|lambda_i|;
//   trace(K^-1): eps ||K|| sum 1/lambda_i^2;  KSI: eps ||K|| (1/|l_max| + |l_min|/l_max^2).
// The comparison allows 1e-6 of the derivative plus delta_R / h (FdTolerance states eps).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sensitivity/inputs.hpp"
#include "sensitivity/responses.hpp"

namespace pkm::sensitivity::testing {

inline constexpr double kRelativeStep = 1e-4;

struct FdTolerance {
  double relative = 1e-6;  ///< of the exact derivative
  /// Relative rounding of K's entries: 64 unit roundoffs for the analytic K (a sum of a few
  /// dozen products); larger for an FE K (the solve and the condensation).
  double eps = 64.0 * 1.1e-16;
  /// An FE K is C^-1 of a compliance solved to machine precision: dK = -K dC K bounds its
  /// rounding by eps cond(K) ||K||, so eps is scaled by cond(K) = |lambda|max / |lambda|min.
  bool scale_with_condition = false;
  /// The step h, relative to |p|.
  double relative_step = kRelativeStep;
  /// The inputs compared (all when empty): a model's method may leave some undifferentiated.
  std::function<bool(Input)> compared;
};

/// delta_R: the absolute rounding of response r of `all` (the responses of one K), see above.
inline double rounding(const std::vector<Response>& all, const Response& r, double eps,
                       bool scale_with_condition = false) {
  std::vector<double> lambda;
  for (const auto& x : all) {
    if (x.name.rfind("lambda", 0) == 0) lambda.push_back(x.value);
  }
  double norm = 0.0, inv = 0.0, inv2 = 0.0;
  for (double l : lambda) {
    norm = std::max(norm, std::abs(l));
    inv += 1.0 / std::abs(l);
    inv2 += 1.0 / (l * l);
  }
  double smallest = norm;
  for (double l : lambda) smallest = std::min(smallest, std::abs(l));
  const double d = eps * norm * (scale_with_condition && smallest > 0.0 ? norm / smallest : 1.0);
  if (r.name == "det") return std::abs(r.value) * d * inv;
  if (r.name == "trace_compliance") return d * inv2;
  if (r.name == "ksi" && lambda.size() == 6) {
    return d * (1.0 / std::abs(lambda[5]) + std::abs(lambda[0]) / (lambda[5] * lambda[5]));
  }
  return d;
}

/// Responses of the model at the inputs `v` (the derivatives need not be filled), the pose
/// solved again from v.mechanism where the architecture is differentiated.
using ResponseFunction = std::function<std::vector<Response>(const InputValues& v)>;

/// Largest |exact - fd| / |exact| over the comparisons where the difference's rounding
/// allowance is below 1e-7 of the derivative (where the central difference is itself accurate
/// enough to measure the exact one: a figure to print), for the physical inputs and for the
/// architecture's.
struct Worst {
  double physical = 0.0;
  double geometric = 0.0;
  void merge(const Worst& o) {
    physical = std::max(physical, o.physical);
    geometric = std::max(geometric, o.geometric);
  }
};

/// Checks every response and input against the tolerance; returns the largest discrepancies.
inline Worst expect_matches_central_differences(const std::vector<Response>& exact, const InputValues& at,
                                                const ResponseFunction& f, const std::string& where,
                                                const FdTolerance& tol = {}) {
  Worst worst;
  for (int k = 0; k < kInputCount; ++k) {
    const auto input = static_cast<Input>(k);
    if (tol.compared && !tol.compared(input)) continue;
    const double p = value(at, input);
    const double h = tol.relative_step * std::abs(p);
    // Central difference of step `step`, each response by name.
    const auto central = [&](double step) {
      InputValues lo = at, hi = at;
      set_value(lo, input, p - step);
      set_value(hi, input, p + step);
      std::map<std::string, double> r_lo, d;
      for (const auto& r : f(lo)) r_lo[r.name] = r.value;
      for (const auto& r : f(hi)) {
        if (r_lo.count(r.name)) d[r.name] = (r.value - r_lo[r.name]) / (2.0 * step);
      }
      return d;
    };
    // The architecture's inputs: Richardson's extrapolation of the central differences at h and
    // h/2, (4 D(h/2) - D(h)) / 3, truncation O(h^4). Near an actuation singularity the slider's
    // dD/dl = 1/|k.s1| makes the third derivatives ~ 1/(k.s1)^3: at |k.s1| = 0.05 the plain
    // central difference misses the derivative by ~1e-4 at this h. Rounding: D(h) carries
    // delta_R / h, so the extrapolation carries (4 * 2 + 1) / 3 = 3 delta_R / h.
    const bool extrapolated = is_geometric(input);
    const auto fd_h = central(h);
    const auto fd_half = extrapolated ? central(0.5 * h) : fd_h;
    const double rounding_factor = extrapolated ? 3.0 : 1.0;
    for (const auto& r : exact) {
      if (!r.differentiable || !fd_h.count(r.name) || !fd_half.count(r.name)) continue;
      const double fd = extrapolated ? (4.0 * fd_half.at(r.name) - fd_h.at(r.name)) / 3.0 : fd_h.at(r.name);
      const double d = r.derivative[static_cast<std::size_t>(k)];
      const double round = rounding_factor * rounding(exact, r, tol.eps, tol.scale_with_condition) / h;
      const double allowed = tol.relative * std::abs(d) + round;
      EXPECT_LE(std::abs(d - fd), allowed)
          << where << ": d" << r.name << "/d" << info(input).symbol << " exact " << d
          << (extrapolated ? ", extrapolated central difference " : ", central difference ") << fd;
      double& w = extrapolated ? worst.geometric : worst.physical;
      if (round < 1e-7 * std::abs(d)) w = std::max(w, std::abs(d - fd) / std::abs(d));
    }
  }
  return worst;
}

}  // namespace pkm::sensitivity::testing
