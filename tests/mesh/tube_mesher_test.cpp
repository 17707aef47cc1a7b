// The Gmsh tube mesher: node-order conversion against Gmsh's documented orders, mesh
// validity (positive Jacobians via a successful assembly), the volume of the tube, and the
// conversion of Gmsh's errors.
#include "mesh/tube_mesher.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <numbers>

#include "fem/element_loop.hpp"
#include "fem/solid_kernel.hpp"
#include "mesh/gmsh_session.hpp"

namespace pkm::mesh {
namespace {

TEST(GmshNodeOrder, MatchesTheDocumentedPermutations) {
  GmshSession session;
  // Gmsh's tet10 puts edge (2,3) at 8 and (1,3) at 9; VTK/Abaqus/pkm swap them.
  EXPECT_EQ(gmsh_to_pkm_order(11), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 9, 8}));
  EXPECT_EQ(gmsh_to_pkm_order(4), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(gmsh_to_pkm_order(5), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  // Gmsh hex20 edges: 8(0,1) 9(0,3) 10(0,4) 11(1,2) 12(1,5) 13(2,3) 14(2,6) 15(3,7)
  // 16(4,5) 17(4,7) 18(5,6) 19(6,7); pkm: (0,1)(1,2)(2,3)(3,0)(4,5)(5,6)(6,7)(7,4)(0,4)(1,5)(2,6)(3,7).
  EXPECT_EQ(gmsh_to_pkm_order(17),
            (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 16, 18, 19, 17, 10, 12, 14, 15}));
}

TEST(GmshSession, ErrorsAreTypedAndSessionsDoNotNest) {
  GmshSession session;
  EXPECT_THROW(GmshSession second, GmshError);
  EXPECT_THROW(gmsh_call("bad element type",
                         [] {
                           std::string name;
                           int d, o, n, p;
                           std::vector<double> c;
                           gmsh::model::mesh::getElementProperties(9999, name, d, o, n, c, p);
                         }),
               GmshError);
}

double mesh_volume(const TubeMesh& t) {
  fem::Model m;
  const int mat = m.add_solid_material({2.03e11, 0.3});
  add_to_model(t.mesh, m, mat);
  double v = 0.0;
  for (const fem::SolidElement& e : m.solids()) {
    auto vol = [&]<class E>() {
      const auto x = fem::solid_coordinates<E>(m, e);
      fem::ShapeGradients<E::num_nodes> g;
      double s = 0.0;
      for (const auto& q : E::quadrature)
        s += q.weight * fem::cartesian_gradients<E>(x, Eigen::Vector3d(q.xi, q.eta, q.zeta), g);
      return s;
    };
    v +=
        e.type == fem::SolidType::Tet10 ? vol.template operator()<fem::Tet10>() : vol.template operator()<fem::Hex20>();
  }
  return v;
}

TEST(TubeMesher, QuadraticMeshesHaveTheTubeVolume) {
  const double exact = std::numbers::pi / 4 * (1e-4 - 49e-6) * 0.28;
  TubeMeshOptions o;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = 1.5e-3;
  const TubeMesh tet = mesh_tube(o);
  EXPECT_GT(tet.root_nodes.size(), 10u);
  EXPECT_GT(tet.tip_nodes.size(), 10u);
  // Curved quadratic boundary: the polygon error of the circle is O(h^4) in area.
  EXPECT_LT(std::abs(mesh_volume(tet) - exact) / exact, 1e-4);
  o.element = fem::SolidType::Hex20;
  o.axial_divisions = 20;
  const TubeMesh hex = mesh_tube(o);
  EXPECT_EQ(hex.mesh.elements.size(), 16u * 2u * 20u);
  EXPECT_LT(std::abs(mesh_volume(hex) - exact) / exact, 1e-4);
}

TEST(TubeMesher, InvalidOptionsThrow) {
  TubeMeshOptions o;
  o.inner_diameter_m = 0.02;
  EXPECT_THROW(mesh_tube(o), GmshError);
  o = TubeMeshOptions{};
  o.circumferential_divisions = 6;
  EXPECT_THROW(mesh_tube(o), GmshError);
}

}  // namespace
}  // namespace pkm::mesh

// LeakSanitizer (the CI's ASan run of the fast tests): Gmsh 4.8 itself leaks a few
// allocations in its OCC extrusion and surface meshers; those are not ours.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libgmsh.so\n";
}
