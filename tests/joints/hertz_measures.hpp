#pragma once
// What the Hertz tests measure on a contact solution: the Hertz profile fitted to pressures
// along the contact, and the contact pressure read from the bodies' stress at nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "fem/element_results.hpp"
#include "fem/model.hpp"

namespace pkm::test {

/// Least squares of the Hertz form p^2 = p0^2 (1 - x^2 / a^2), i.e. p^2 = A + B x^2, over
/// the (x, p) samples: {p0 = sqrt(A), a = sqrt(-A / B)}.
inline std::pair<double, double> hertz_profile_fit(const std::vector<std::pair<double, double>>& samples) {
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (const auto& [x, p] : samples) {
    const double xx = x * x, y = p * p;
    s0 += 1;
    s1 += xx;
    s2 += xx * xx;
    t0 += y;
    t1 += xx * y;
  }
  const double b = (s0 * t1 - s1 * t0) / (s0 * s2 - s1 * s1);
  const double a = (t0 - b * s1) / s0;
  return {std::sqrt(a), std::sqrt(-a / b)};
}

/// The contact half-width or radius from the second moment of the transmitted nodal contact
/// forces f_i = p_i A_i at distances x_i from the contact centre: a = sqrt(k sum f x^2 / sum f).
/// For the Hertz pressure p0 sqrt(1 - x^2/a^2): k = 5/2 for a circle (int p r^2 dA / int p dA
/// = 2 a^2 / 5), k = 4 for a line contact (b^2 / 4). An integral measure: the nodal forces
/// are what the contact transmits (their sum is the load), and their second moment does not
/// depend on how a quadratic face splits its force between corner and mid-edge nodes, which
/// makes the nodal pressures p_i oscillate (see hertz_contact_test.cpp).
inline double hertz_radius_from_force_moment(const std::vector<std::pair<double, double>>& distance_force, double k) {
  double f = 0.0, fx2 = 0.0;
  for (const auto& [x, fi] : distance_force) {
    f += fi;
    fx2 += fi * x * x;
  }
  return std::sqrt(k * fx2 / f);
}

/// -n^T sigma n at `nodes` (the element stresses at each node averaged over the tet10
/// elements sharing it, then over the nodes): the contact pressure on a face of normal n.
inline double normal_pressure(const fem::Model& model, const fem::Vec3& n, const std::vector<fem::NodeId>& nodes,
                              const Eigen::VectorXd& u) {
  const fem::DofMap dofs(model);
  double sum = 0.0;
  int count = 0;
  for (const fem::NodeId node : nodes) {
    for (std::size_t e = 0; e < model.solids().size(); ++e) {
      const auto& el = model.solids()[e];
      for (int k = 0; k < 10; ++k) {
        if (el.nodes[static_cast<std::size_t>(k)] != node) continue;
        const auto s = fem::solid_nodal_stress(model, dofs, static_cast<std::int32_t>(e), u);
        // Voigt order xx yy zz yz xz xy.
        const double snn = n.x() * n.x() * s(0, k) + n.y() * n.y() * s(1, k) + n.z() * n.z() * s(2, k) +
                           2.0 * (n.y() * n.z() * s(3, k) + n.x() * n.z() * s(4, k) + n.x() * n.y() * s(5, k));
        sum += -snn;
        ++count;
      }
    }
  }
  return count > 0 ? sum / count : 0.0;
}

/// One quantity of a Hertz mesh-convergence study over levels of type Level (which has the
/// contact element size `h` [m] and the reduced `dofs`).
template <class Level>
struct HertzQuantity {
  const char* name;
  double Level::*field;
  double hertz;           ///< the closed-form value
  bool assert_converged;  ///< also held to the convergence band
};

/// Prints the study (difference from Hertz per mesh, coarsest first) and asserts, for every
/// quantity, the finest level within `tolerance` x Hertz and, for those marked, that the last
/// refinement changed the value by less than `band` x Hertz (converged).
template <class Level>
void check_hertz_convergence(const char* title, const std::vector<Level>& levels,
                             const std::vector<HertzQuantity<Level>>& quantities, double tolerance = 0.05,
                             double band = 0.02) {
  ASSERT_GE(levels.size(), 2U);
  std::printf("%s, mesh convergence (difference from Hertz per contact element size h):\n%-34s", title, "quantity");
  for (const auto& l : levels) std::printf("  h %.4f mm (%lld DOFs)", l.h * 1e3, static_cast<long long>(l.dofs));
  std::printf("  Hertz\n");
  for (const auto& q : quantities) {
    std::printf("%-34s", q.name);
    for (const auto& l : levels) std::printf("  %+22.2f %%", 100.0 * (l.*q.field / q.hertz - 1.0));
    std::printf("  %.4e\n", q.hertz);
    const double finest = levels.back().*q.field, previous = levels[levels.size() - 2].*q.field;
    EXPECT_NEAR(finest, q.hertz, tolerance * q.hertz) << q.name;
    if (q.assert_converged) {
      EXPECT_LT(std::abs(finest - previous), band * q.hertz) << q.name << ": not converged";
    }
  }
}

}  // namespace pkm::test
