// Monte-Carlo workspace: bookkeeping, determinism, and that every point kept is feasible.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/workspace.hpp"

namespace pkm::geometry {
namespace {

WorkspaceOptions options(Configuration c, unsigned threads) {
  const auto p = tian2019_parameters();
  WorkspaceOptions o;
  o.configuration = c;
  o.samples = 50000;
  o.seed = 42;
  o.box = default_workspace_box(p, c);
  o.threads = threads;
  return o;
}

TEST(Workspace, CountsAddUpAndEveryKeptPointIsFeasible) {
  const auto p = tian2019_parameters();
  for (auto c : {Configuration::I, Configuration::III}) {
    const auto o = options(c, 2);
    const auto r = sample_workspace(p, o);
    std::size_t rejected = r.unreachable;
    for (auto n : r.rejected_by) rejected += n;
    EXPECT_EQ(r.feasible + rejected, o.samples);
    EXPECT_EQ(r.points.size(), r.feasible);
    EXPECT_GT(r.feasible, 0U) << to_string(c);
    for (const auto& pt : r.points) {
      const auto st = inverse_kinematics(p, PoseCoordinates{c, pt.q});
      EXPECT_EQ(first_violation(p, st).limit, Limit::none);
      EXPECT_NEAR((st.end_link_tip - pt.tip).norm(), 0.0, 1e-15);
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_GE(pt.q[k], o.box[k][0]);
        EXPECT_LE(pt.q[k], o.box[k][1]);
      }
    }
  }
}

// The feasible set's ranges are those of its points, and the same when the points are not kept
// (the `workspace` command keeps them only for --out).
TEST(Workspace, FeasibleRangesAreThePointsRangesWithOrWithoutThePoints) {
  const auto p = tian2019_parameters();
  for (auto c : {Configuration::I, Configuration::III}) {
    auto o = options(c, 2);
    const auto kept = sample_workspace(p, o);
    ASSERT_GT(kept.points.size(), 1U);
    for (std::size_t k = 0; k < 3; ++k) {
      double lo = kept.points.front().q[k], hi = lo, tlo = kept.points.front().tip[static_cast<Eigen::Index>(k)],
             thi = tlo;
      for (const auto& pt : kept.points) {
        lo = std::min(lo, pt.q[k]);
        hi = std::max(hi, pt.q[k]);
        tlo = std::min(tlo, pt.tip[static_cast<Eigen::Index>(k)]);
        thi = std::max(thi, pt.tip[static_cast<Eigen::Index>(k)]);
      }
      EXPECT_EQ(kept.feasible_q_range[k][0], lo);
      EXPECT_EQ(kept.feasible_q_range[k][1], hi);
      EXPECT_EQ(kept.tip_range[k][0], tlo);
      EXPECT_EQ(kept.tip_range[k][1], thi);
    }
    o.keep_points = false;
    const auto counted = sample_workspace(p, o);
    EXPECT_TRUE(counted.points.empty());
    EXPECT_EQ(counted.feasible, kept.feasible);
    EXPECT_EQ(counted.feasible_q_range, kept.feasible_q_range);
    EXPECT_EQ(counted.tip_range, kept.tip_range);
  }
}

TEST(Workspace, DeterministicForASeedWhateverTheThreadCount) {
  const auto p = tian2019_parameters();
  const auto a = sample_workspace(p, options(Configuration::I, 1));
  const auto b = sample_workspace(p, options(Configuration::I, 2));
  const auto c = sample_workspace(p, options(Configuration::I, 5));
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.points.size(), c.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].q, b.points[i].q);
    EXPECT_EQ(a.points[i].q, c.points[i].q);
  }
  EXPECT_EQ(a.rejected_by, b.rejected_by);
  auto o = options(Configuration::I, 2);
  o.seed = 43;
  EXPECT_NE(sample_workspace(p, o).feasible, a.feasible);
}

TEST(Workspace, BadOptionsAreRejected) {
  const auto p = tian2019_parameters();
  auto o = options(Configuration::I, 1);
  o.samples = 0;
  EXPECT_THROW((void)sample_workspace(p, o), core::Error);
  o = options(Configuration::I, 1);
  o.box[2] = {0.3, 0.1};
  EXPECT_THROW((void)sample_workspace(p, o), core::Error);
}

}  // namespace
}  // namespace pkm::geometry
