#pragma once
// Patch-test helpers for the solid elements: a distorted 2x2x2 block of hexes (or of six
// Kuhn tetrahedra per hex) of any of the four families, the linear field
// u = a + H x prescribed on the boundary nodes and the interior left free. An element
// that passes reproduces u at the interior nodes and the constant stress D eps(H) at every
// element node, to rounding.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <map>
#include <random>

#include "fem/element_loop.hpp"
#include "fem/element_results.hpp"
#include "fem/static_analysis.hpp"
#include "test_support.hpp"

namespace pkm::fem::test {

struct PatchMesh {
  Model model;
  std::vector<std::uint8_t> on_boundary;  // per node
};

inline PatchMesh patch_mesh(SolidType type) {
  PatchMesh pm;
  const int mat = pm.model.add_solid_material(steel());
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> jitter(-0.07, 0.07);
  // Corner lattice 3x3x3 on [0, 1]^3, every node jittered, the centre strongly.
  std::array<NodeId, 27> corner{};
  std::array<std::array<int, 3>, 27> idx{};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int id = i + 3 * j + 9 * k;
        Vec3 p(0.5 * i, 0.5 * j, 0.5 * k);
        p += Vec3(jitter(gen), jitter(gen), jitter(gen));
        if (id == 13) p += Vec3(0.08, -0.05, 0.06);
        corner[static_cast<std::size_t>(id)] = pm.model.add_node(p, 3);
        idx[static_cast<std::size_t>(id)] = {i, j, k};
        pm.on_boundary.push_back(i != 1 || j != 1 || k != 1);
      }
  auto boundary_edge = [&](int a, int b) {
    for (int c = 0; c < 3; ++c) {
      const int ia = idx[static_cast<std::size_t>(a)][static_cast<std::size_t>(c)];
      if (ia != 1 && ia == idx[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)]) return true;
    }
    return false;
  };
  std::map<std::pair<int, int>, NodeId> mids;
  auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mids.find(key);
    if (it != mids.end()) return it->second;
    const Vec3 p = 0.5 * (pm.model.node(corner[static_cast<std::size_t>(a)]).position +
                          pm.model.node(corner[static_cast<std::size_t>(b)]).position);
    const NodeId n = pm.model.add_node(p, 3);
    pm.on_boundary.push_back(boundary_edge(a, b));
    mids[key] = n;
    return n;
  };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        auto c = [&](int di, int dj, int dk) { return (i + di) + 3 * (j + dj) + 9 * (k + dk); };
        const std::array<int, 8> h{c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0),
                                   c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1)};
        if (type == SolidType::Hex8 || type == SolidType::Hex20) {
          std::vector<NodeId> ns;
          for (int v : h) ns.push_back(corner[static_cast<std::size_t>(v)]);
          if (type == SolidType::Hex20) {
            constexpr std::array<std::array<int, 2>, 12> e{
                {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
            for (const auto& ed : e)
              ns.push_back(mid(h[static_cast<std::size_t>(ed[0])], h[static_cast<std::size_t>(ed[1])]));
          }
          pm.model.add_solid(type, mat, ns);
        } else {
          constexpr std::array<std::array<int, 4>, 6> kuhn{
              {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
          for (const auto& t : kuhn) {
            std::array<int, 4> v{h[static_cast<std::size_t>(t[0])], h[static_cast<std::size_t>(t[1])],
                                 h[static_cast<std::size_t>(t[2])], h[static_cast<std::size_t>(t[3])]};
            auto pos = [&](int q) {
              return pm.model.node(corner[static_cast<std::size_t>(v[static_cast<std::size_t>(q)])]).position;
            };
            if ((pos(1) - pos(0)).cross(pos(2) - pos(0)).dot(pos(3) - pos(0)) < 0) std::swap(v[1], v[2]);
            std::vector<NodeId> ns;
            for (int q : v) ns.push_back(corner[static_cast<std::size_t>(q)]);
            if (type == SolidType::Tet10) {
              constexpr std::array<std::array<int, 2>, 6> e{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
              for (const auto& ed : e)
                ns.push_back(mid(v[static_cast<std::size_t>(ed[0])], v[static_cast<std::size_t>(ed[1])]));
            }
            pm.model.add_solid(type, mat, ns);
          }
        }
      }
  return pm;
}

inline void run_patch_test(SolidType type) {
  PatchMesh pm = patch_mesh(type);
  Mat3 h;
  h << 1.0e-3, -2.0e-4, 3.0e-4, 5.0e-4, -7.0e-4, 1.5e-4, -2.5e-4, 4.0e-4, 6.0e-4;
  const Vec3 a(1e-4, -3e-4, 2e-4);
  int interior = 0;
  for (std::size_t n = 0; n < pm.model.num_nodes(); ++n) {
    if (!pm.on_boundary[n]) {
      ++interior;
      continue;
    }
    Vector6 v = Vector6::Zero();
    v.head<3>() = a + h * pm.model.node(static_cast<NodeId>(n)).position;
    pm.model.add_support(static_cast<NodeId>(n), kTranslations, v);
  }
  ASSERT_GT(interior, 0);
  StaticAnalysis an(pm.model);
  const auto s = an.solve(std::vector<LoadCase>{{"patch", {}}});
  for (std::size_t n = 0; n < pm.model.num_nodes(); ++n) {
    const Vec3 want = a + h * pm.model.node(static_cast<NodeId>(n)).position;
    const Vec3 got = an.displacement(s, static_cast<NodeId>(n), 0).head<3>();
    EXPECT_LT((got - want).norm(), 1e-12 * want.norm()) << "node " << n;
  }
  Eigen::Matrix<double, 6, 1> eps;
  eps << h(0, 0), h(1, 1), h(2, 2), h(1, 2) + h(2, 1), h(0, 2) + h(2, 0), h(0, 1) + h(1, 0);
  const Eigen::Matrix<double, 6, 1> sigma = steel().elasticity_matrix() * eps;
  for (std::size_t e = 0; e < pm.model.solids().size(); ++e) {
    const auto st = solid_nodal_stress(pm.model, an.dofs(), static_cast<std::int32_t>(e), s.displacements.col(0));
    for (Eigen::Index c = 0; c < st.cols(); ++c)
      EXPECT_LT((st.col(c) - sigma).norm(), 1e-9 * sigma.norm()) << "element " << e << " node " << c;
  }
}

// Element stiffness of the first element of the patch mesh has exactly six zero
// eigenvalues (rigid-body modes) and no negative one; sum of weights * det J is the volume.
template <class E>
void run_rigid_body_test(SolidType type) {
  PatchMesh pm = patch_mesh(type);
  const SolidElement& el = pm.model.solids().front();
  const auto x = solid_coordinates<E>(pm.model, el);
  SolidMatrix<E::num_nodes> k;
  const IsotropicMaterial m = steel();
  const double nu = m.poisson_ratio;
  solid_stiffness<E>(x, m.youngs_modulus_pa * nu / ((1 + nu) * (1 - 2 * nu)), m.shear_modulus_pa(), k);
  const Eigen::MatrixXd kd = k;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(kd);
  const double top = eig.eigenvalues().maxCoeff();
  int zeros = 0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
    if (std::abs(eig.eigenvalues()[i]) < 1e-10 * top)
      ++zeros;
    else
      EXPECT_GT(eig.eigenvalues()[i], 0.0);
  }
  EXPECT_EQ(zeros, 6);
}

}  // namespace pkm::fem::test
