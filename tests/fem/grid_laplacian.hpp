#pragma once
// Test matrix of the linear-solver and active-set tests: the 7-point graph Laplacian of an
// n x n x n grid with unit edge weights (both triangles stored), positive semi-definite
// (constants are its null space); `grounded` adds I on the z = 0 layer, which makes it positive
// definite. Node (i, j, k) is row i + n (j + n k).
#include <array>
#include <vector>

#include "fem/assembly.hpp"

namespace pkm::fem::test {

inline SparseMatrix grid_laplacian(int n, bool grounded) {
  std::vector<Eigen::Triplet<double, int>> t;
  auto id = [n](int i, int j, int k) { return i + n * (j + n * k); };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = id(i, j, k);
        if (grounded && k == 0) t.emplace_back(a, a, 1.0);
        const std::array<std::array<int, 3>, 3> next{{{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}}};
        for (const auto& q : next) {
          if (q[0] >= n || q[1] >= n || q[2] >= n) continue;
          const int b = id(q[0], q[1], q[2]);
          t.emplace_back(a, a, 1.0);
          t.emplace_back(b, b, 1.0);
          t.emplace_back(a, b, -1.0);
          t.emplace_back(b, a, -1.0);
        }
      }
  SparseMatrix k(n * n * n, n * n * n);
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

}  // namespace pkm::fem::test
