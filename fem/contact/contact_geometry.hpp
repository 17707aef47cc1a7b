#pragma once
// The geometry of node-to-surface pairing (fem/contact/contact.cpp): closest points on a
// segment and a triangle, and a uniform grid of master sub-triangles that returns the
// candidates near a point in the order a brute-force scan would visit them.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "fem/types.hpp"

namespace pkm::fem::contact_geometry {

/// A tri6 face's four flat sub-triangles (contact.hpp): corners 0-2, mid-edge nodes 3 (0,1),
/// 4 (1,2), 5 (2,0).
inline constexpr std::array<std::array<int, 3>, 4> kSubTriangles{{{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}}};

/// The point of segment [a, b] closest to p; `t` in [0, 1] is its parameter from a. A
/// degenerate segment (a = b) gives a, t = 0.
inline Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, double& t) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// The point of triangle (a, b, c) closest to p, as barycentric weights of a, b, c: the
/// projection on the plane when it falls inside, else the closest point of the nearest edge.
/// The triangle must not be degenerate (zero area).
inline Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  const Vec3 q = p - (p - a).dot(n) / n2 * n;  // projection on the plane
  // Barycentric of q.
  const double wa = (b - q).cross(c - q).dot(n) / n2;
  const double wb = (c - q).cross(a - q).dot(n) / n2;
  const double wc = 1.0 - wa - wb;
  if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) return {wa, wb, wc};
  double t = 0.0;
  Vec3 best(0, 0, 0);
  double best_d = std::numeric_limits<double>::infinity();
  const std::array<std::array<int, 2>, 3> edges{{{0, 1}, {1, 2}, {2, 0}}};
  const std::array<Vec3, 3> v{a, b, c};
  for (const auto& e : edges) {
    const Vec3 x = closest_on_segment(p, v[static_cast<std::size_t>(e[0])], v[static_cast<std::size_t>(e[1])], t);
    const double d = (x - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = Vec3::Zero();
      best(e[0]) = 1.0 - t;
      best(e[1]) = t;
    }
  }
  return best;
}

/// The rate of closest_on_triangle's weights when p, a, b, c move at vp, va, vb, vc, on the branch
/// closest_on_triangle takes at this geometry (the same tests, so the same branch): inside, the
/// projection's barycentric weights w_a = ((b - p) x (c - p)) . N / N.N, N = (b - a) x (c - a)
/// (the offset along N drops out), and w_b alike; on an edge, the segment's parameter t, whose
/// rate is zero where it is clamped to a corner. One-sided where the branch changes (a point on
/// the boundary of the triangle's prism, or equidistant from two edges).
inline Vec3 closest_on_triangle_rate(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& vp,
                                     const Vec3& va, const Vec3& vb, const Vec3& vc) {
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 dn = (vb - va).cross(c - a) + (b - a).cross(vc - va);
  const double n2 = n.squaredNorm();
  const Vec3 q = p - (p - a).dot(n) / n2 * n;
  const double wa = (b - q).cross(c - q).dot(n) / n2;
  const double wb = (c - q).cross(a - q).dot(n) / n2;
  const double wc = 1.0 - wa - wb;
  if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) {
    const double dn2 = 2.0 * n.dot(dn);
    // w = F / n2 with F = ((x - p) x (y - p)) . n for the corner opposite x, y.
    auto rate = [&](const Vec3& x, const Vec3& y, const Vec3& vx, const Vec3& vy, double w) {
      const double df = ((vx - vp).cross(y - p) + (x - p).cross(vy - vp)).dot(n) + (x - p).cross(y - p).dot(dn);
      return (df - w * dn2) / n2;
    };
    const double da = rate(b, c, vb, vc, wa), db = rate(c, a, vc, va, wb);
    return {da, db, -da - db};
  }
  double t = 0.0;
  Vec3 best_rate(0, 0, 0);
  double best_d = std::numeric_limits<double>::infinity();
  const std::array<std::array<int, 2>, 3> edges{{{0, 1}, {1, 2}, {2, 0}}};
  const std::array<Vec3, 3> x{a, b, c}, v{va, vb, vc};
  for (const auto& e : edges) {
    const auto i = static_cast<std::size_t>(e[0]), j = static_cast<std::size_t>(e[1]);
    const Vec3 y = closest_on_segment(p, x[i], x[j], t);
    const double d = (y - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_rate = Vec3::Zero();
      const Vec3 ab = x[j] - x[i], dab = v[j] - v[i];
      const double l2 = ab.squaredNorm();
      const double dt =
          t > 0.0 && t < 1.0 ? ((vp - v[i]).dot(ab) + (p - x[i]).dot(dab) - 2.0 * t * ab.dot(dab)) / l2 : 0.0;
      best_rate(e[0]) = -dt;
      best_rate(e[1]) = dt;
    }
  }
  return best_rate;
}

// Master sub-triangles bucketed in a uniform grid (cell size >= the search distance), each in
// every cell its bounding box grown by the search distance overlaps: the triangles within the
// search distance of a point are among its cell's candidates, which are in increasing index
// order (the brute-force scan's order, so ties resolve the same way).
class TriangleGrid {
 public:
  template <class Pos>
  TriangleGrid(const std::vector<std::array<NodeId, 3>>& tris, Pos pos, double search_distance) {
    // Grown a little beyond the search distance: a point at the distance to within round-off
    // stays inside the box (the candidates only grow).
    const double reach = search_distance * (1.0 + 1e-9);
    std::vector<std::pair<Vec3, Vec3>> boxes;  // per triangle: lowest and highest corner
    boxes.reserve(tris.size());
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    double extent = 0.0;
    for (const auto& t : tris) {
      Vec3 tlo = pos(t[0]), thi = tlo;
      for (const NodeId n : t) {
        tlo = tlo.cwiseMin(pos(n));
        thi = thi.cwiseMax(pos(n));
      }
      lo = lo.cwiseMin(tlo);
      extent = std::max(extent, (thi - tlo).maxCoeff());
      boxes.emplace_back(tlo, thi);
    }
    cell_ = std::max({reach, extent, 1e-12});
    origin_ = lo - Vec3::Constant(reach);
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const auto& [tlo, thi] = boxes[i];
      const auto a = cell_of(tlo - Vec3::Constant(reach)), b = cell_of(thi + Vec3::Constant(reach));
      for (std::int64_t x = a[0]; x <= b[0]; ++x)
        for (std::int64_t y = a[1]; y <= b[1]; ++y)
          for (std::int64_t z = a[2]; z <= b[2]; ++z) cells_[key({x, y, z})].push_back(static_cast<int>(i));
    }
  }
  [[nodiscard]] const std::vector<int>& candidates(const Vec3& x) const {
    static const std::vector<int> none;
    const auto it = cells_.find(key(cell_of(x)));
    return it == cells_.end() ? none : it->second;
  }

 private:
  [[nodiscard]] std::array<std::int64_t, 3> cell_of(const Vec3& x) const {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor((x(k) - origin_(k)) / cell_));
    return c;
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    // 21 bits per axis (cells are >= the search distance, so far fewer than 2^21 per axis); an
    // alias (or a point outside the grid) only adds candidates, never hides one.
    auto b = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFFu; };
    return b(c[0]) | (b(c[1]) << 21) | (b(c[2]) << 42);
  }
  double cell_ = 1.0;
  Vec3 origin_ = Vec3::Zero();
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace pkm::fem::contact_geometry
