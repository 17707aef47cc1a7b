// Richardson extrapolation against a quantity with a known expansion f(h) = f* + C h^p.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fem/richardson.hpp"

namespace pkm::fem {
namespace {

TEST(Richardson, RecoversOrderAndLimitOfAPowerLaw) {
  for (double p : {1.0, 2.0, 3.7}) {
    const double r = 1.5, fstar = 2.5, c = -0.8, h = 0.1;
    auto f = [&](double hh) { return fstar + c * std::pow(hh, p); };
    const auto e = richardson(f(h), f(h / r), f(h / (r * r)), r);
    EXPECT_TRUE(e.monotone);
    EXPECT_NEAR(e.order, p, 1e-9);
    EXPECT_NEAR(e.extrapolated, fstar, 1e-12);
  }
}

TEST(Richardson, OscillatingSequenceIsReportedNotExtrapolated) {
  const auto e = richardson(1.0, 0.9, 0.95, 2.0);
  EXPECT_FALSE(e.monotone);
  EXPECT_TRUE(std::isnan(e.order));
  EXPECT_EQ(e.extrapolated, 0.95);
  EXPECT_THROW((void)richardson(1, 2, 3, 1.0), core::Error);
}

}  // namespace
}  // namespace pkm::fem
