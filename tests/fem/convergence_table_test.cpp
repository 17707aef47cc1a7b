// ConvergenceTable on synthetic data with known rates.
#include "fem/convergence_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/error.hpp"

namespace pkm::fem {
namespace {

TEST(ConvergenceTable, RecoversKnownRates) {
  ConvergenceTable t("e = 3 h^2");
  for (double h : {0.4, 0.2, 0.1, 0.05}) t.add(h, 1, 3.0 * h * h);
  for (double r : t.rates()) EXPECT_NEAR(r, 2.0, 1e-12);
  EXPECT_NEAR(t.fitted_rate(), 2.0, 1e-12);
  // From DOF counts in 3D: N = h^-3 -> h = N^(-1/3).
  ConvergenceTable d("e = N^(-4/3)");
  for (std::int64_t n : {1000, 8000, 64000}) d.add(0.0, n, std::pow(static_cast<double>(n), -4.0 / 3.0));
  for (double r : d.rates()) EXPECT_NEAR(r, 4.0, 1e-9);
  EXPECT_NE(d.str().find("4.00"), std::string::npos);
  EXPECT_THROW(d.add(0.1, 0, 1.0), InputError);
}

}  // namespace
}  // namespace pkm::fem
