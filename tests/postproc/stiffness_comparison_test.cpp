// postproc::compare_stiffness on hand-made matrices: verdicts, and a finite relative
// difference where the analytic entry is exactly zero but the FE one is not; two matrices in
// different conventions are not compared. postproc::chain_effects: which entries a step moves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "postproc/comparison_report.hpp"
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

namespace pkm::postproc {
namespace {

// The chain's "moved" list weighs a coupling against its two diagonal entries: a coupling at
// 4e-6 of sqrt(K11 K33) that turns from +16 to -110 (an asymmetry's size; above 1e-6 of the
// largest entry) is left out, a rotational coupling at 4-5 % of its diagonals that grows by 25 %
// is listed, as is a 2 % change of a diagonal entry.
TEST(ChainEffects, ACouplingNegligibleAgainstItsDiagonalsIsNotListedAndASignificantOneIs) {
  Matrix6 before = Matrix6::Zero();
  before.diagonal() << 1e7, 1e7, 1e8, 1e6, 1e6, 1e6;
  before(0, 2) = before(2, 0) = 16.0;
  before(3, 5) = before(5, 3) = 4e4;
  Matrix6 after = before;
  after(0, 0) *= 1.02;
  after(0, 2) = after(2, 0) = -110.0;
  after(3, 5) = after(5, 3) = 5e4;
  const auto effects = chain_effects({{"a", "", "", before}, {"b", "the change", "", after}});
  ASSERT_EQ(effects.size(), 1u);
  const auto& moved = effects[0].moved;
  auto listed = [&](const std::string& entry) {
    for (const auto& m : moved)
      if (m.rfind(entry + " ", 0) == 0) return true;
    return false;
  };
  EXPECT_TRUE(listed("K11"));
  EXPECT_TRUE(listed("K46"));
  EXPECT_FALSE(listed("K13"));
  EXPECT_EQ(moved.size(), 2u);
  EXPECT_NEAR(effects[0].max_relative_change, 0.25, 1e-12);
}

}  // namespace
}  // namespace pkm::postproc
