// A batch with the reduced solid leg (fe_solid_reduced) beside the per-pose solid leg and the
// beam leg, on coarse tet10 links: the reduced leg gives the solid leg's stiffness at every
// pose (same meshes, condensation exact), its superelements are built once into the cache
// folder, and the report's FE-vs-FE statistics are those of the records.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "batch/batch_runner.hpp"
#include "batch/report_data.hpp"
#include "batch/result_store.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_file.hpp"
#include "pipeline/superelement_store.hpp"

namespace {

using namespace pkm;

// The <Piece NumberOfPoints=".." NumberOfCells=".."> line of a VTK XML file.
std::string piece_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find("<Piece");
    if (at != std::string::npos) return line.substr(at, line.find('>', at) - at);
  }
  return "";
}

const std::string kStudy = R"(
[fe]
solid_element = "tet10"
element_size_mm = 6.0

[study]
models = ["fe_beam", "fe_solid", "fe_solid_reduced"]
check_limits = false

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [2, 3]

[study.outputs]
vtk = true
solid_reduced_vtk_stride = 2
)";

TEST(BatchReduced, ReducedSolidLegEqualsTheSolidLegAtEveryPoseAndTheReportSaysHowFarTheBeamIs) {
  const std::string cache = test::fresh_dir("reduced_cache");
  pipeline::use_superelement_folder(cache);
  const auto c = casefile::parse_case(test::config1_with_study(kStudy), "reduced_test.toml");
  const std::string dir = test::fresh_dir("reduced");
  const auto summary = batch::run_batch(c, dir, {});
  EXPECT_EQ(summary.ok, 6U);
  EXPECT_EQ(pipeline::superelement_cache().stats().built, 2);  // the 280 mm and 260 mm links
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(cache), std::filesystem::directory_iterator()), 4)
      << "two .pkmse files and their two lock files";
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 6U);
  for (const auto& [key, r] : records) {
    const auto& solid = r["models"]["fe_solid"]["k"];
    const auto& reduced = r["models"]["fe_solid_reduced"]["k"];
    for (int i = 0; i < 6; ++i) {
      const double d = solid[i][i].get<double>();
      EXPECT_NEAR(reduced[i][i].get<double>() / d, 1.0, 1e-7) << key << " K" << i + 1 << i + 1;
      for (int j = 0; j < 6; ++j) {
        const double scale = std::sqrt(std::abs(d * solid[j][j].get<double>()));
        EXPECT_LT(std::abs(reduced[i][j].get<double>() - solid[i][j].get<double>()), 1e-7 * scale) << key;
      }
    }
    EXPECT_LT(r["models"]["fe_solid_reduced"]["dofs"].get<int>(), 200) << "a beam-sized model";
  }

  batch::ReportInput in = test::report_input(dir);
  const auto data = batch::report_data(in);
  ASSERT_EQ(data["fe_pairs"].size(), 3U);
  const auto& set = data["sets"][0];
  // Recompute the largest |solid_reduced - beam| / |beam| of K33 from the records.
  double expected = 0.0;
  for (const auto& [key, r] : records) {
    const double a = r["models"]["fe_solid_reduced"]["k"][2][2].get<double>();
    const double b = r["models"]["fe_beam"]["k"][2][2].get<double>();
    expected = std::max(expected, std::abs(a - b) / std::abs(b));
  }
  const auto& st = set["fe_statistics"]["fe_solid_reduced:fe_beam"][2];
  EXPECT_DOUBLE_EQ(st["max_abs"].get<double>(), expected);
  EXPECT_EQ(st["n"].get<int>(), 6);
  EXPECT_LT(set["fe_statistics"]["fe_solid_reduced:fe_solid"][2]["max_abs"].get<double>(), 1e-7);

  // VTK: the reduced legs drawn as full solids, one .pvd over the poses beside the others.
  for (const char* pvd : {"grid.pvd", "grid.solid.pvd", "grid.solid_reduced.pvd"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/vtk/" + pvd)) << pvd;
  // solid_reduced_vtk_stride = 2: drawn at the poses of index 0, 2 and 4 only.
  int drawn = 0;
  for (const auto& [key, r] : records) {
    const auto reduced_vtu = dir + "/vtk/" + key + ".solid_reduced.vtu";
    if (!std::filesystem::exists(reduced_vtu)) continue;
    ++drawn;
    // The same points and cells as the per-pose solid leg's file (the XML header says).
    const auto solid_vtu = dir + "/vtk/" + key + ".solid.vtu";
    EXPECT_EQ(piece_header(reduced_vtu), piece_header(solid_vtu)) << key;
    EXPECT_NE(piece_header(reduced_vtu).find("NumberOfCells"), std::string::npos);
  }
  EXPECT_EQ(drawn, 3);

  // A rerun evaluates nothing; a new store reads the superelements instead of building them.
  EXPECT_EQ(batch::run_batch(c, dir, {}).evaluated, 0U);
}

}  // namespace
