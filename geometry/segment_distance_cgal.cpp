// The one translation unit of pkmfem that includes CGAL.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include "geometry/segment_distance.hpp"

namespace pkm::geometry {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
Kernel::Point_3 to_cgal(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

double squared_distance_between_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) noexcept {
  const auto a0 = to_cgal(p0), a1 = to_cgal(p1), b0 = to_cgal(q0), b1 = to_cgal(q1);
  const bool a_point = (a0 == a1), b_point = (b0 == b1);
  if (a_point && b_point) return CGAL::to_double(CGAL::squared_distance(a0, b0));
  if (a_point) return CGAL::to_double(CGAL::squared_distance(a0, Kernel::Segment_3(b0, b1)));
  if (b_point) return CGAL::to_double(CGAL::squared_distance(b0, Kernel::Segment_3(a0, a1)));
  return CGAL::to_double(CGAL::squared_distance(Kernel::Segment_3(a0, a1), Kernel::Segment_3(b0, b1)));
}

}  // namespace pkm::geometry
