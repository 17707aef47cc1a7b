// A Gmsh session that ends in an error (a tube too coarse for its 1.5 mm wall to be
// tetrahedralised) leaves Gmsh as a fresh one for the next session: the same tube meshed before
// and after the failure is the same mesh, and a failure at one pose of a batch does not make the
// next pose's meshes fail. Slow: Gmsh's mesher leaks on its error path, which LeakSanitizer
// would report.
#include <gtest/gtest.h>

#include "mesh/gmsh_session.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {
namespace {

TEST(GmshFailure, AFailedMeshDoesNotSpoilTheNextSession) {
  TubeMeshOptions good;
  good.element_size_m = 3e-3;
  const TubeMesh before = mesh_tube(good);
  TubeMeshOptions coarse = good;
  coarse.element_size_m = 9e-3;
  EXPECT_THROW((void)mesh_tube(coarse), GmshError);
  const TubeMesh after = mesh_tube(good);
  ASSERT_EQ(after.mesh.nodes.size(), before.mesh.nodes.size());
  ASSERT_EQ(after.mesh.elements.size(), before.mesh.elements.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < before.mesh.nodes.size(); ++i)
    moved = std::max(moved, (after.mesh.nodes[i] - before.mesh.nodes[i]).norm());
  EXPECT_EQ(moved, 0.0);
  EXPECT_EQ(after.mesh.elements, before.mesh.elements);
}

}  // namespace
}  // namespace pkm::mesh
