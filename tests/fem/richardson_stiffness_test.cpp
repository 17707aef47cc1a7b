// The entry-wise and eigenvalue Richardson extrapolation of a 6x6 stiffness against matrices
// with a known expansion K(h) = K* + h^p C.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fem/richardson_stiffness.hpp"

namespace pkm::fem {
namespace {

using core::Matrix6;

constexpr OrderBand kWide{0.5, 8.0};

Matrix6 symmetric_positive() {
  Matrix6 a;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = std::sin(1.0 + i + 7.0 * j);
  return a * a.transpose() + 6.0 * Matrix6::Identity();
}

std::array<Matrix6, 3> levels_of(const Matrix6& limit, const Matrix6& c, double p, double r, double h) {
  return {limit + std::pow(h, p) * c, limit + std::pow(h / r, p) * c, limit + std::pow(h / (r * r), p) * c};
}

TEST(RichardsonStiffness, RecoversTheLimitOfAPowerLawInEveryEntry) {
  const Matrix6 limit = symmetric_positive();
  Matrix6 c = Matrix6::Constant(0.7);
  c.diagonal().setConstant(1.3);
  for (double p : {1.0, 2.0, 3.5}) {
    const auto e = extrapolate_stiffness(levels_of(limit, c, p, 1.5, 0.2), 1.5, kWide);
    EXPECT_EQ(e.significant_entries, 21);
    EXPECT_EQ(e.extrapolated_entries, 21);
    EXPECT_LT((e.stiffness - limit).cwiseAbs().maxCoeff(), 1e-11 * limit.cwiseAbs().maxCoeff()) << "p = " << p;
    EXPECT_EQ((e.stiffness - e.stiffness.transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(RichardsonStiffness, EigenvaluesOfADiagonalFamilyKeepTheirOwnOrders) {
  // Diagonal matrices: the eigenvalues are the entries, each its own power law; the ascending
  // order is the same at every level, so each eigenvalue has a known limit and order.
  const core::Vector6 limit = (core::Vector6() << 1.0, 2.0, 4.0, 8.0, 16.0, 32.0).finished();
  const core::Vector6 order = (core::Vector6() << 1.0, 2.0, 2.0, 3.0, 4.0, 1.5).finished();
  const double r = 2.0, h = 0.1;
  std::array<Matrix6, 3> k;
  for (int l = 0; l < 3; ++l) {
    core::Vector6 d;
    for (int i = 0; i < 6; ++i) d[i] = limit[i] + 0.3 * std::pow(h / std::pow(r, l), order[i]);
    k[static_cast<std::size_t>(l)] = d.asDiagonal();
  }
  const auto e = extrapolate_stiffness(k, r, kWide);
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(e.eigenvalue_extrapolated[static_cast<std::size_t>(i)]);
    EXPECT_NEAR(e.eigenvalue_orders[i], order[i], 1e-6) << i;
    EXPECT_NEAR(e.extrapolated_eigenvalues[i], limit[i], 1e-10 * limit[i]) << i;
  }
  // The off-diagonal zeros are not significant; the diagonal is.
  EXPECT_EQ(e.significant_entries, 6);
}

TEST(RichardsonStiffness, OutsideTheAsymptoticBandAnEntryKeepsItsFinestValue) {
  const Matrix6 limit = symmetric_positive();
  auto k = levels_of(limit, Matrix6::Constant(1.0), 2.0, 1.5, 0.2);
  // Entry (1, 2): equal steps, order 0 (unbounded extrapolation); entry (3, 4): oscillating.
  k[0](0, 1) = k[0](1, 0) = 1.02, k[1](0, 1) = k[1](1, 0) = 1.01, k[2](0, 1) = k[2](1, 0) = 1.0;
  k[0](2, 3) = k[0](3, 2) = 1.0, k[1](2, 3) = k[1](3, 2) = 0.9, k[2](2, 3) = k[2](3, 2) = 0.95;
  const auto e = extrapolate_stiffness(k, 1.5, kWide);
  EXPECT_EQ(e.extrapolated_entries, 19);
  EXPECT_EQ(e.stiffness(0, 1), 1.0);
  EXPECT_EQ(e.stiffness(2, 3), 0.95);
  EXPECT_NEAR(e.stiffness(4, 5), limit(4, 5), 1e-11 * limit.cwiseAbs().maxCoeff());
  // The band decides: order 2 everywhere is outside [2.5, 6], and every entry keeps its finest value.
  const auto narrow = extrapolate_stiffness(k, 1.5, {2.5, 6.0});
  EXPECT_EQ(narrow.extrapolated_entries, 0);
  EXPECT_EQ(narrow.stiffness, 0.5 * (k[2] + k[2].transpose()));
  for (std::size_t i = 0; i < 6; ++i) EXPECT_FALSE(narrow.eigenvalue_extrapolated[i]);
}

TEST(RichardsonStiffness, TheSymmetricPartIsExtrapolatedAndTheRatioChecked) {
  const Matrix6 limit = symmetric_positive();
  auto k = levels_of(limit, Matrix6::Constant(1.0), 2.0, 1.5, 0.2);
  for (auto& m : k) m(0, 5) += 1e-3, m(5, 0) -= 1e-3;  // an antisymmetric part, equal at every level
  const auto e = extrapolate_stiffness(k, 1.5, kWide);
  EXPECT_NEAR(e.stiffness(0, 5), limit(0, 5), 1e-11 * limit.cwiseAbs().maxCoeff());
  EXPECT_THROW((void)extrapolate_stiffness(k, 1.0, kWide), core::Error);
  EXPECT_THROW((void)extrapolate_stiffness(k, 1.5, {3.0, 2.0}), core::Error);
  EXPECT_THROW((void)extrapolate_stiffness(k, 1.5, {0.0, 2.0}), core::Error);
}

}  // namespace
}  // namespace pkm::fem
