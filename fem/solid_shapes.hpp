#pragma once
// Shape functions and quadrature of the isoparametric solids tet4, tet10, hex8, hex20.
// Node orders are those of VTK and Abaqus/CalculiX (C3D4, C3D10, C3D8, C3D20):
//   tet10: corners 0-3, then mid-edge nodes on edges (0,1) (1,2) (2,0) (0,3) (1,3) (2,3);
//   hex20: corners 0-7 (bottom face 0-3 counter-clockwise, top face 4-7), then edges
//          (0,1) (1,2) (2,3) (3,0) (4,5) (5,6) (6,7) (7,4) (0,4) (1,5) (2,6) (3,7).
// Natural coordinates: tets on the unit simplex (L1 = xi, L2 = eta, L3 = zeta),
// hexes on [-1, 1]^3.
#include <Eigen/Core>
#include <array>

namespace pkm::fem {

/// One quadrature point: natural coordinates and weight.
struct QuadraturePoint {
  double xi, eta, zeta, weight;
};

template <int N>
using ShapeValues = Eigen::Matrix<double, N, 1>;
template <int N>
using ShapeGradients = Eigen::Matrix<double, N, 3>;  ///< dN_a / d(xi, eta, zeta)

/// 4-node linear tetrahedron; 1-point rule (exact for constant B).
struct Tet4 {
  static constexpr int num_nodes = 4;
  static constexpr std::array<QuadraturePoint, 1> quadrature{{{0.25, 0.25, 0.25, 1.0 / 6.0}}};
  static std::array<Eigen::Vector3d, 4> node_coordinates();
  static ShapeValues<4> values(const Eigen::Vector3d& xi);
  static ShapeGradients<4> gradients(const Eigen::Vector3d& xi);
};

/// 10-node quadratic tetrahedron; 4-point rule of degree 2 (exact B^T D B for straight
/// edges; the rule CalculiX uses for C3D10).
struct Tet10 {
  static constexpr int num_nodes = 10;
  static constexpr double qa = 0.5854101966249685;
  static constexpr double qb = 0.1381966011250105;
  static constexpr std::array<QuadraturePoint, 4> quadrature{
      {{qb, qb, qb, 1.0 / 24.0}, {qa, qb, qb, 1.0 / 24.0}, {qb, qa, qb, 1.0 / 24.0}, {qb, qb, qa, 1.0 / 24.0}}};
  static std::array<Eigen::Vector3d, 10> node_coordinates();
  static ShapeValues<10> values(const Eigen::Vector3d& xi);
  static ShapeGradients<10> gradients(const Eigen::Vector3d& xi);
};

namespace detail {
inline constexpr double g2 = 0.5773502691896257645;  // 1/sqrt(3)
inline constexpr double g3 = 0.7745966692414833770;  // sqrt(3/5)
template <int M>
constexpr std::array<QuadraturePoint, M * M * M> gauss_cube() {
  std::array<double, 3> p{};
  std::array<double, 3> w{};
  if constexpr (M == 2) {
    p = {-g2, g2, 0.0};
    w = {1.0, 1.0, 0.0};
  } else {
    p = {-g3, 0.0, g3};
    w = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  }
  std::array<QuadraturePoint, M * M * M> q{};
  int n = 0;
  for (int k = 0; k < M; ++k)
    for (int j = 0; j < M; ++j)
      for (int i = 0; i < M; ++i) q[n++] = {p[i], p[j], p[k], w[i] * w[j] * w[k]};
  return q;
}
}  // namespace detail

/// 8-node trilinear hexahedron; 2x2x2 Gauss (full integration; locks in bending).
struct Hex8 {
  static constexpr int num_nodes = 8;
  static constexpr auto quadrature = detail::gauss_cube<2>();
  static std::array<Eigen::Vector3d, 8> node_coordinates();
  static ShapeValues<8> values(const Eigen::Vector3d& xi);
  static ShapeGradients<8> gradients(const Eigen::Vector3d& xi);
};

/// 20-node serendipity hexahedron; 3x3x3 Gauss (full integration, as CalculiX C3D20).
struct Hex20 {
  static constexpr int num_nodes = 20;
  static constexpr auto quadrature = detail::gauss_cube<3>();
  static std::array<Eigen::Vector3d, 20> node_coordinates();
  static ShapeValues<20> values(const Eigen::Vector3d& xi);
  static ShapeGradients<20> gradients(const Eigen::Vector3d& xi);
};

}  // namespace pkm::fem
