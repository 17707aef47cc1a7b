// CGAL's segment distance against hand-solved cases.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/segment_distance.hpp"

namespace pkm::geometry {
namespace {

using V = Eigen::Vector3d;

double dist(const V& a, const V& b, const V& c, const V& d) {
  return std::sqrt(squared_distance_between_segments(a, b, c, d));
}

TEST(SegmentDistance, SkewSegmentsCrossingInProjection) {
  // x-axis segment at z = 0 and y-direction segment at z = 3: closest points (0,0,0), (0,0,3).
  EXPECT_NEAR(dist(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 3), V(0, 1, 3)), 3.0, 1e-14);
}

TEST(SegmentDistance, SkewSegmentsWhoseClosestPointIsAnEndpoint) {
  // The infinite lines are 3 apart at x = 0, but segment 1 stops at x = 1 + 1 = 2 ... shifted:
  // segment 1 on x in [2, 4] (y = z = 0), segment 2 along y at x = 0, z = 3: closest (2,0,0)-(0,0,3).
  EXPECT_NEAR(dist(V(2, 0, 0), V(4, 0, 0), V(0, -1, 3), V(0, 1, 3)), std::sqrt(4.0 + 9.0), 1e-14);
}

TEST(SegmentDistance, ParallelOverlappingAndDisjoint) {
  EXPECT_NEAR(dist(V(0, 0, 0), V(5, 0, 0), V(1, 2, 0), V(3, 2, 0)), 2.0, 1e-14);
  // Collinear, disjoint by a gap of 1.5.
  EXPECT_NEAR(dist(V(0, 0, 0), V(1, 0, 0), V(2.5, 0, 0), V(4, 0, 0)), 1.5, 1e-14);
  // Parallel, offset 1 in z and not overlapping in x by 3: sqrt(9 + 1).
  EXPECT_NEAR(dist(V(0, 0, 0), V(1, 0, 0), V(4, 0, 1), V(6, 0, 1)), std::sqrt(10.0), 1e-14);
}

TEST(SegmentDistance, IntersectingSegmentsAreAtZero) {
  EXPECT_NEAR(dist(V(-1, -1, 0), V(1, 1, 0), V(-1, 1, 0), V(1, -1, 0)), 0.0, 1e-14);
  // Touching at an endpoint.
  EXPECT_NEAR(dist(V(0, 0, 0), V(1, 0, 0), V(1, 0, 0), V(1, 5, 7)), 0.0, 1e-14);
}

TEST(SegmentDistance, DegenerateSegmentIsAPoint) {
  EXPECT_NEAR(dist(V(0, 3, 4), V(0, 3, 4), V(-1, 0, 0), V(1, 0, 0)), 5.0, 1e-14);
  EXPECT_NEAR(dist(V(0, 3, 4), V(0, 3, 4), V(0, 0, 0), V(0, 0, 0)), 5.0, 1e-14);
}

}  // namespace
}  // namespace pkm::geometry
