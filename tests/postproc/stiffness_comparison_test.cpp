// postproc::compare_stiffness on hand-made matrices: verdicts, and a finite relative
// difference where the analytic entry is exactly zero but the FE one is not; two matrices in
// different conventions are not compared.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "postproc/stiffness_comparison.hpp"

namespace pkm::postproc {
namespace {

TEST(StiffnessComparison, ExactZeroAnalyticEntryGivesAFiniteLargeDifference) {
  Matrix6 an = Matrix6::Identity() * 1e8;
  an(0, 1) = an(1, 0) = 2e7;
  Matrix6 fe = an;
  fe(0, 1) = fe(1, 0) = 2.02e7;  // +1 %
  fe(3, 4) = fe(4, 3) = 500.0;   // analytic exactly 0 there; 5e-6 of the largest: significant
  ComparisonOptions o;
  o.relative_tolerance = 0.02;
  const auto c = compare_stiffness(fe, an, o);
  const auto& e01 = c.entries[0][1];
  EXPECT_NEAR(e01.relative_difference, 0.01, 1e-12);
  EXPECT_TRUE(e01.agrees);
  const auto& e34 = c.entries[3][4];
  EXPECT_FALSE(e34.near_zero);
  EXPECT_TRUE(std::isfinite(e34.relative_difference));
  // 500 / (1e-6 * 1e8) = 5: measured against the significance floor, not divided by zero.
  EXPECT_NEAR(e34.relative_difference, 500.0 / (o.significance * 1e8), 1e-12);
  EXPECT_FALSE(e34.agrees);
  EXPECT_TRUE(std::isfinite(c.max_relative_difference));
  EXPECT_EQ(c.disagreeing_entries, 2);
}

TEST(StiffnessComparison, MatricesInDifferentConventionsAreNotCompared) {
  analytic::StiffnessMatrix an;
  an.k = Matrix6::Identity() * 1e8;
  an.homogenisation = analytic::Homogenisation::divide;
  an.characteristic_length_m = 0.28;
  analytic::StiffnessMatrix fe = an;
  EXPECT_TRUE(compare_stiffness(fe, an).all_agree());
  fe.homogenisation = analytic::Homogenisation::none;  // the same entries, another meaning
  try {
    (void)compare_stiffness(fe, an);
    ADD_FAILURE() << "compared across conventions";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.kind(), core::ErrorKind::internal) << e.what();
  }
}

}  // namespace
}  // namespace pkm::postproc
