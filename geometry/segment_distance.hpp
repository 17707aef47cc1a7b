#pragma once
// Shortest distance between two straight segments, answered by CGAL. This header is
// CGAL-free; CGAL is included only by segment_distance_cgal.cpp (it costs ~25 s to compile).
#include <Eigen/Core>

namespace pkm::geometry {

/// Squared Euclidean distance between segments [p0, p1] and [q0, q1] (CGAL::squared_distance
/// on Segment_3 of the Exact_predicates_inexact_constructions kernel). Degenerate segments
/// (p0 == p1) are treated as points. Works for skew, parallel and intersecting segments.
[[nodiscard]] double squared_distance_between_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                       const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) noexcept;

}  // namespace pkm::geometry
