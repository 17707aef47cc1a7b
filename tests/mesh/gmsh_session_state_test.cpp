// What one Gmsh session leaves behind does not reach the next: after a session that ends in an
// error (a tube too coarse for its 1.5 mm wall to be tetrahedralised), and after one that set
// meshing options (as the joint mesher does), the same tube is the same mesh as before, so a
// failure at one pose of a batch does not spoil the next pose, and a link body's mesh does not
// depend on what the process meshed first. Slow: Gmsh's mesher leaks on its error path, which
// LeakSanitizer would report.
#include <gmsh.h>
#include <gtest/gtest.h>

#include "mesh/gmsh_session.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {
namespace {

TubeMeshOptions tube() {
  TubeMeshOptions o;
  o.element_size_m = 3e-3;
  return o;
}

void expect_same_mesh(const TubeMesh& a, const TubeMesh& b) {
  ASSERT_EQ(a.mesh.nodes.size(), b.mesh.nodes.size());
  ASSERT_EQ(a.mesh.elements.size(), b.mesh.elements.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < a.mesh.nodes.size(); ++i)
    moved = std::max(moved, (a.mesh.nodes[i] - b.mesh.nodes[i]).norm());
  EXPECT_EQ(moved, 0.0);
  EXPECT_EQ(a.mesh.elements, b.mesh.elements);
}

TEST(GmshSessionState, AFailedMeshDoesNotSpoilTheNextSession) {
  const TubeMesh before = mesh_tube(tube());
  TubeMeshOptions coarse = tube();
  coarse.element_size_m = 9e-3;
  EXPECT_THROW((void)mesh_tube(coarse), GmshError);
  expect_same_mesh(mesh_tube(tube()), before);
}

TEST(GmshSessionState, OneMeshersOptionsDoNotReachTheNextSession) {
  const TubeMesh before = mesh_tube(tube());
  {
    // What the joint mesher sets and the tube mesher leaves at Gmsh's defaults.
    GmshSession session;
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  }
  expect_same_mesh(mesh_tube(tube()), before);
}

}  // namespace
}  // namespace pkm::mesh
