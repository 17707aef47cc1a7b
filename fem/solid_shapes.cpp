#include "fem/solid_shapes.hpp"

namespace pkm::fem {
namespace {
using V3 = Eigen::Vector3d;
constexpr std::array<std::array<int, 2>, 6> kTetEdges{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
constexpr std::array<std::array<int, 2>, 12> kHexEdges{
    {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
std::array<V3, 8> hex_corners() {
  return {V3(-1, -1, -1), V3(1, -1, -1), V3(1, 1, -1), V3(-1, 1, -1),
          V3(-1, -1, 1),  V3(1, -1, 1),  V3(1, 1, 1),  V3(-1, 1, 1)};
}
}  // namespace

std::array<V3, 4> Tet4::node_coordinates() {
  return {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1)};
}
ShapeValues<4> Tet4::values(const V3& x) {
  return ShapeValues<4>(1.0 - x.x() - x.y() - x.z(), x.x(), x.y(), x.z());
}
ShapeGradients<4> Tet4::gradients(const V3&) {
  ShapeGradients<4> g;
  g << -1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  return g;
}

std::array<V3, 10> Tet10::node_coordinates() {
  const auto c = Tet4::node_coordinates();
  std::array<V3, 10> out{};
  for (int i = 0; i < 4; ++i) out[i] = c[i];
  for (int e = 0; e < 6; ++e) out[4 + e] = 0.5 * (c[kTetEdges[e][0]] + c[kTetEdges[e][1]]);
  return out;
}
ShapeValues<10> Tet10::values(const V3& x) {
  const ShapeValues<4> l = Tet4::values(x);
  ShapeValues<10> n;
  for (int i = 0; i < 4; ++i) n[i] = l[i] * (2.0 * l[i] - 1.0);
  for (int e = 0; e < 6; ++e) n[4 + e] = 4.0 * l[kTetEdges[e][0]] * l[kTetEdges[e][1]];
  return n;
}
ShapeGradients<10> Tet10::gradients(const V3& x) {
  const ShapeValues<4> l = Tet4::values(x);
  const ShapeGradients<4> dl = Tet4::gradients(x);
  ShapeGradients<10> g;
  for (int i = 0; i < 4; ++i) g.row(i) = (4.0 * l[i] - 1.0) * dl.row(i);
  for (int e = 0; e < 6; ++e) {
    const int a = kTetEdges[e][0];
    const int b = kTetEdges[e][1];
    g.row(4 + e) = 4.0 * (l[a] * dl.row(b) + l[b] * dl.row(a));
  }
  return g;
}

std::array<V3, 8> Hex8::node_coordinates() {
  return hex_corners();
}
ShapeValues<8> Hex8::values(const V3& x) {
  const auto c = hex_corners();
  ShapeValues<8> n;
  for (int i = 0; i < 8; ++i) n[i] = 0.125 * (1 + x.x() * c[i].x()) * (1 + x.y() * c[i].y()) * (1 + x.z() * c[i].z());
  return n;
}
ShapeGradients<8> Hex8::gradients(const V3& x) {
  const auto c = hex_corners();
  ShapeGradients<8> g;
  for (int i = 0; i < 8; ++i) {
    const double a = 1 + x.x() * c[i].x();
    const double b = 1 + x.y() * c[i].y();
    const double d = 1 + x.z() * c[i].z();
    g.row(i) << 0.125 * c[i].x() * b * d, 0.125 * a * c[i].y() * d, 0.125 * a * b * c[i].z();
  }
  return g;
}

std::array<V3, 20> Hex20::node_coordinates() {
  const auto c = hex_corners();
  std::array<V3, 20> out{};
  for (int i = 0; i < 8; ++i) out[i] = c[i];
  for (int e = 0; e < 12; ++e) out[8 + e] = 0.5 * (c[kHexEdges[e][0]] + c[kHexEdges[e][1]]);
  return out;
}
ShapeValues<20> Hex20::values(const V3& x) {
  const auto p = node_coordinates();
  ShapeValues<20> n;
  for (int i = 0; i < 20; ++i) {
    const V3& q = p[i];
    if (i < 8) {
      n[i] = 0.125 * (1 + x.x() * q.x()) * (1 + x.y() * q.y()) * (1 + x.z() * q.z()) *
             (x.x() * q.x() + x.y() * q.y() + x.z() * q.z() - 2.0);
    } else {
      // One natural coordinate of a mid-edge node is 0: N = 1/4 (1 - s^2)(1 + t t_i)(1 + r r_i).
      double v = 0.25;
      for (int k = 0; k < 3; ++k) v *= (q[k] == 0.0) ? (1 - x[k] * x[k]) : (1 + x[k] * q[k]);
      n[i] = v;
    }
  }
  return n;
}
ShapeGradients<20> Hex20::gradients(const V3& x) {
  const auto p = node_coordinates();
  ShapeGradients<20> g;
  for (int i = 0; i < 20; ++i) {
    const V3& q = p[i];
    if (i < 8) {
      const double a = 1 + x.x() * q.x();
      const double b = 1 + x.y() * q.y();
      const double d = 1 + x.z() * q.z();
      const double s = x.x() * q.x() + x.y() * q.y() + x.z() * q.z();
      g.row(i) << 0.125 * q.x() * b * d * (s - 2.0 + a), 0.125 * q.y() * a * d * (s - 2.0 + b),
          0.125 * q.z() * a * b * (s - 2.0 + d);
    } else {
      std::array<double, 3> f{};
      std::array<double, 3> df{};
      for (int k = 0; k < 3; ++k) {
        if (q[k] == 0.0) {
          f[k] = 1 - x[k] * x[k];
          df[k] = -2.0 * x[k];
        } else {
          f[k] = 1 + x[k] * q[k];
          df[k] = q[k];
        }
      }
      g.row(i) << 0.25 * df[0] * f[1] * f[2], 0.25 * f[0] * df[1] * f[2], 0.25 * f[0] * f[1] * df[2];
    }
  }
  return g;
}

}  // namespace pkm::fem
