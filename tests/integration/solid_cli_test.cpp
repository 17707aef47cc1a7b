// The solid legs' inputs through the program. Slow: Gmsh meshes, and libgmsh's own leaks after a
// failed mesh trip LeakSanitizer, so the sanitizer build's fast set leaves these out.
#include <gtest/gtest.h>

#include <string>

#include "pkmfem_run.hpp"
#include "tests/support/temp_folder.hpp"

namespace {

TEST(SolidCli, ALinkTubeGmshCannotMeshIsAnInputErrorNamingTheSize) {
  // tet10 elements of 8 mm on a tube with a 1.5 mm wall: Gmsh's surface and volume meshes of
  // the link do not fit, for the full solid leg and for the links condensed into superelements.
  const std::string out = pkm::testing::fresh_temp_path("solid-cli").string();
  const std::string cache = pkm::testing::fresh_temp_path("solid-cli-cache").string();
  const std::string c = pkm::testing::shipped_case("default.toml");
  for (const std::string& fe : {std::string("solid"), "solid_reduced --superelement-cache " + cache}) {
    const auto r = pkm::testing::run_pkmfem(
        "compare " + c + " --fe " + fe + " --no-chain --set fe.element_size_mm=8 --out " + out, true);
    EXPECT_EQ(r.exit_code, 1) << fe << "\n" << r.out;
    EXPECT_NE(
        r.out.find("pkmfem: input error: " + c +
                   ": [fe] element_size_mm = 8: the tube (outer diameter 10 mm, "
                   "inner 7 mm: a wall of 1.5 mm; length 280 mm) cannot be meshed with tet elements of size 8 mm"),
        std::string::npos)
        << fe << "\n"
        << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << fe << "\n" << r.out;
  }
}

}  // namespace
