// Which figures of postproc/report_plots.py the batch report places under a pose set: the
// kinds the script draws per set, and the longest set name that claims a file.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "postproc/report_figures.hpp"

namespace pkm::postproc {
namespace {

TEST(ReportFigures, ASetTakesTheFiguresDrawnForItAndNoOtherSets) {
  const std::vector<std::string> sets = {"a", "a_b", "pose", "grid"};
  for (const char* f : {"a_stiffness.png", "a_reldiff_fe_beam_vs_analytic_paper.png", "a_fediff_x_vs_y.png",
                        "a_diagonal.png", "a_dominant_fe_beam.png", "a_elasticity_fe_beam.png", "a_band_fe_beam.png",
                        "a_band_sections_fe_beam.png", "a_extrapolation.png"}) {
    EXPECT_TRUE(is_set_figure(f, "a", sets)) << f;
  }
  // Set "a_b"'s figure belongs to it alone; the chosen poses' and the convergence figures to no set.
  EXPECT_TRUE(is_set_figure("a_b_stiffness.png", "a_b", sets));
  EXPECT_FALSE(is_set_figure("a_b_stiffness.png", "a", sets));
  for (const char* f : {"pose_grid_4.png", "pose_a_0.png", "convergence_1.png"}) {
    for (const auto& s : sets) EXPECT_FALSE(is_set_figure(f, s, sets)) << f << " under set " << s;
  }
  EXPECT_TRUE(is_set_figure("pose_stiffness.png", "pose", sets));
  EXPECT_FALSE(is_set_figure("grid.png", "grid", sets));
  EXPECT_FALSE(is_set_figure("gridx_stiffness.png", "grid", sets));
}

}  // namespace
}  // namespace pkm::postproc
