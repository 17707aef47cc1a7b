#pragma once
// Random feasible poses of both configurations for the property tests (fixed seed).
#include <cmath>
#include <random>
#include <vector>

#include "geometry/inverse_kinematics.hpp"

namespace pkm::analytic::testing {

/// Up to n feasible states (inverse kinematics solved, every |k.s1| > 0.05), deterministic.
inline std::vector<geometry::LegState> random_states(geometry::Configuration c, int n, unsigned seed = 7) {
  const auto p = geometry::tian2019_parameters();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<geometry::LegState> out;
  for (int tries = 0; tries < 20 * n && static_cast<int>(out.size()) < n; ++tries) {
    geometry::PoseCoordinates q{c, {}};
    if (c == geometry::Configuration::I) {
      q.q = {-0.3 + 0.6 * u(rng), -0.3 + 0.6 * u(rng), 0.15 + 0.12 * u(rng)};
    } else {
      q.q = {0.1 + 0.8 * u(rng), -0.3 + 0.6 * u(rng), -0.15 + 0.2 * u(rng)};
    }
    auto st = geometry::try_inverse_kinematics(p, q);
    if (!st) continue;
    bool ok = true;
    for (const auto& f : st->limbs) ok = ok && std::abs(f.link_axis.dot(f.actuator_axis)) > 0.05;
    if (ok) out.push_back(*st);
  }
  return out;
}

}  // namespace pkm::analytic::testing
