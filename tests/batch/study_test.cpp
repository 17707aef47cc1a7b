// The [study] section and its pose sets: errors that name file, line and key; the grid of
// Eq. 44 against its closed form; random and boundary poses against the feasibility check
// of geometry/; what the content hash covers.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "batch/study_poses.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/units.hpp"
#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/joint_limits.hpp"

namespace {

using namespace pkm;
using core::kPi;

casefile::CaseFile with_study(const std::string& study, const std::vector<std::string>& overrides = {}) {
  return casefile::parse_case(test::config1_with_study(study), "study_test.toml", overrides);
}

std::string error_of(const std::string& study) {
  try {
    (void)with_study(study);
  } catch (const casefile::CaseError& e) {
    return e.what();
  }
  return "";
}

bool feasible(const geometry::LegParameters& p, const geometry::PoseCoordinates& q) {
  const auto st = geometry::try_inverse_kinematics(p, q);
  return st && geometry::first_violation(p, *st).limit == geometry::Limit::none;
}

const std::string kGrid = "[[study.poses]]\nkind = \"subworkspace\"\nconfiguration = \"I\"\ngrid = [3, 5]\n";

TEST(StudySection, ErrorsNameFileLineKeyAndValue) {
  std::string e = error_of("[study]\nmodels = [\"fe_beam\"]\nspeed = 3\n" + kGrid);
  EXPECT_NE(e.find("study_test.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("speed"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  e = error_of("[study]\nmodels = [\"fe_magic\"]\n" + kGrid);
  EXPECT_NE(e.find("fe_magic"), std::string::npos) << e;
  EXPECT_NE(e.find("analytic_consistent"), std::string::npos) << e;  // lists the allowed names
  e = error_of("[study]\nmodels = [\"fe_beam\", \"fe_beam\"]\n" + kGrid);
  EXPECT_NE(e.find("twice"), std::string::npos) << e;
  e = error_of("[study]\nmodels = [\"fe_beam\"]\n");
  EXPECT_NE(e.find("study.poses"), std::string::npos) << e;
  const std::string named = "[[study.poses]]\nname = \"g\"\nkind = \"subworkspace\"\nconfiguration = \"I\"\n";
  e = error_of("[study]\nmodels = [\"fe_beam\"]\n" + named + named);
  EXPECT_NE(e.find("used twice"), std::string::npos) << e;
  e = error_of(
      "[study]\nmodels = [\"fe_beam\"]\n[[study.poses]]\nkind = \"list\"\nconfiguration = \"I\"\n"
      "alpha_deg = [0, 1]\nbeta_deg = [0]\n");
  EXPECT_NE(e.find("beta_deg"), std::string::npos) << e;
  e = error_of(
      "[study]\nmodels = [\"fe_beam\"]\n[[study.poses]]\nkind = \"subworkspace\"\nconfiguration = \"I\"\n"
      "grid = [1, 5]\n");
  EXPECT_NE(e.find("grid"), std::string::npos) << e;
  for (const char* ratio : {"1.05", "3.5", "\"fast\""}) {
    e = error_of(std::string("[study]\nmodels = [\"fe_solid_reduced_extrapolated\"]\nextrapolation_ratio = ") + ratio +
                 "\n" + kGrid);
    EXPECT_NE(e.find("study_test.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("[study] extrapolation_ratio"), std::string::npos) << e;
    EXPECT_NE(e.find(ratio), std::string::npos) << e;
    EXPECT_NE(e.find("[1.1, 3]"), std::string::npos) << e;
  }
  EXPECT_EQ(with_study("[study]\nmodels = [\"fe_solid_reduced_extrapolated\"]\nextrapolation_ratio = 2\n" + kGrid)
                .study->extrapolation_ratio,
            2.0);
  for (const char* band : {"[6, 2]", "[0, 2]", "[1, 2, 3]", "[1, 30]", "4"}) {
    e = error_of(std::string("[study]\nmodels = [\"fe_solid_reduced_extrapolated\"]\nextrapolation_orders = ") + band +
                 "\n" + kGrid);
    EXPECT_NE(e.find("[study] extrapolation_orders"), std::string::npos) << band << ": " << e;
    EXPECT_NE(e.find("0 < min < max <= 20"), std::string::npos) << e;
  }
  const auto orders =
      with_study("[study]\nmodels = [\"fe_solid_reduced_extrapolated\"]\nextrapolation_orders = [1, 5.5]\n" + kGrid)
          .study->extrapolation_orders;
  EXPECT_EQ(orders[0], 1.0);
  EXPECT_EQ(orders[1], 5.5);
  // monte_carlo_samples: an integer in range, and only with the sensitivity and a spread.
  for (const char* samples : {"-1", "1000001", "2.5", "\"many\""}) {
    e = error_of(std::string("[study]\nmodels = [\"analytic_paper\"]\nsensitivity = true\nmonte_carlo_samples = ") +
                 samples + "\n" + kGrid);
    EXPECT_NE(e.find("study_test.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("[study] monte_carlo_samples"), std::string::npos) << e;
    EXPECT_NE(e.find(samples), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 1000000]"), std::string::npos) << e;
  }
  e = error_of("[study]\nmodels = [\"analytic_paper\"]\nmonte_carlo_samples = 100\n" + kGrid);
  EXPECT_NE(e.find("monte_carlo_samples = 100"), std::string::npos) << e;
  EXPECT_NE(e.find("sensitivity = true (here false)"), std::string::npos) << e;
  e = error_of("[study]\nmodels = [\"analytic_paper\"]\nsensitivity = true\nmonte_carlo_samples = 100\n" + kGrid);
  EXPECT_NE(e.find("(here no [sensitivity] section)"), std::string::npos) << e;
  e = error_of("[study]\nmodels = [\"fe_solid\"]\nsensitivity = true\nmonte_carlo_samples = 100\n" + kGrid +
               "[sensitivity.uncertain]\nKsp = { interval = [2e8, 3e8] }\n");
  EXPECT_NE(e.find("samples the models that record their sensitivity, and [study] models has none"), std::string::npos)
      << e;
  EXPECT_EQ(with_study("[study]\nmodels = [\"analytic_paper\"]\nsensitivity = true\nmonte_carlo_samples = 100\n" +
                       kGrid + "[sensitivity.uncertain]\nKsp = { interval = [2e8, 3e8] }\n")
                .study->monte_carlo_samples,
            100);
  // A case without [study] still loads.
  EXPECT_FALSE(casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml").study.has_value());
}

TEST(StudyPoses, SubworkspaceGridIsEquation44) {
  const auto c = with_study("[study]\nmodels = [\"analytic_paper\"]\n" + kGrid);
  const auto poses = batch::study_poses(c);
  ASSERT_EQ(poses.size(), 15U);
  const double b = c.mechanism.end_link_m;
  for (const auto& p : poses) {
    const double alpha = -0.018 * kPi + 0.036 * kPi * p.i1 / 2.0;
    const double beta = -0.09 * kPi + 0.18 * kPi * p.i2 / 4.0;
    EXPECT_NEAR(p.pose.q[0], alpha, 1e-15);
    EXPECT_NEAR(p.pose.q[1], beta, 1e-15);
    EXPECT_NEAR(p.pose.q[2], 0.195 + b - b * std::cos(beta), 1e-15);
    EXPECT_EQ(p.index, static_cast<std::size_t>(p.i1 * 5 + p.i2));
  }
}

TEST(StudyPoses, RandomPosesAreFeasibleAndSeeded) {
  const std::string set = "[[study.poses]]\nkind = \"random\"\nconfiguration = \"III\"\ncount = 12\nseed = ";
  const auto a = batch::study_poses(with_study("[study]\nmodels = [\"analytic_paper\"]\n" + set + "7\n"));
  const auto b = batch::study_poses(with_study("[study]\nmodels = [\"analytic_paper\"]\n" + set + "7\n"));
  const auto c = batch::study_poses(with_study("[study]\nmodels = [\"analytic_paper\"]\n" + set + "8\n"));
  const auto mech = with_study("[study]\nmodels = [\"analytic_paper\"]\n" + set + "7\n").mechanism;
  ASSERT_EQ(a.size(), 12U);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose.configuration, geometry::Configuration::III);
    EXPECT_TRUE(feasible(mech, a[i].pose)) << i;
    EXPECT_EQ(a[i].key, b[i].key);
    keys.insert(a[i].key);
  }
  EXPECT_EQ(keys.size(), 12U);
  EXPECT_NE(a[0].key, c[0].key);
}

TEST(StudyPoses, BoundaryPosesSitOnTheFeasibleEdge) {
  const auto c = with_study(
      "[study]\nmodels = [\"analytic_paper\"]\n[[study.poses]]\nkind = \"boundary\"\n"
      "configuration = \"I\"\ncount = 8\n");
  const auto poses = batch::study_poses(c);
  ASSERT_EQ(poses.size(), 8U);
  const auto home = geometry::home_pose(c.mechanism, geometry::Configuration::I);
  const double q3 = poses[0].pose.q[2];
  const auto box = geometry::default_workspace_box(c.mechanism, geometry::Configuration::I);
  for (const auto& p : poses) {
    EXPECT_TRUE(feasible(c.mechanism, p.pose)) << p.index;
    EXPECT_EQ(p.pose.q[2], q3);                                                     // one slice
    EXPECT_GT(std::hypot(p.pose.q[0] - home.q[0], p.pose.q[1] - home.q[1]), 1e-3);  // not degenerate
    const double d1 = p.pose.q[0] - home.q[0], d2 = p.pose.q[1] - home.q[1];
    const double r = std::hypot(d1, d2);
    ASSERT_GT(r, 0.0);
    geometry::PoseCoordinates out = p.pose;
    out.q[0] += 1e-6 * d1 / r;
    out.q[1] += 1e-6 * d2 / r;
    const bool at_box_edge =
        out.q[0] > box[0][1] || out.q[0] < box[0][0] || out.q[1] > box[1][1] || out.q[1] < box[1][0];
    EXPECT_TRUE(at_box_edge || !feasible(c.mechanism, out)) << p.index;
  }
}

TEST(StudyPoses, BoundarySlicesSpreadOverTheFeasibleRunOfQ3) {
  const std::string head =
      "[study]\nmodels = [\"analytic_paper\"]\n[[study.poses]]\nkind = \"boundary\"\n"
      "configuration = \"I\"\ncount = 6\n";
  const auto one = batch::study_poses(with_study(head));
  const auto c = with_study(head + "slices = 3\n");
  const auto three = batch::study_poses(c);
  ASSERT_EQ(three.size(), 18U);
  std::array<double, 3> q3{};
  for (std::size_t slice = 0; slice < 3; ++slice) {
    q3[slice] = three[slice * 6].pose.q[2];
    for (std::size_t k = 0; k < 6; ++k) {
      const auto& p = three[slice * 6 + k];
      EXPECT_EQ(p.index, slice * 6 + k);
      EXPECT_EQ(p.pose.q[2], q3[slice]) << "slice " << slice;
      EXPECT_TRUE(feasible(c.mechanism, p.pose)) << p.index;
    }
  }
  EXPECT_LT(q3[0], q3[1]);
  EXPECT_LT(q3[1], q3[2]);
  // The middle of three equal parts of the run is the run's middle: the single slice's q3,
  // and the outer slices sit symmetrically about it.
  EXPECT_NEAR(q3[1], one[0].pose.q[2], 1e-15);
  EXPECT_NEAR(q3[2] - q3[1], q3[1] - q3[0], 1e-12);
  // Directions of slice 1 are those of the single slice, so its poses are the same.
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(three[6 + k].pose.q[0], one[k].pose.q[0], 1e-12) << k;
    EXPECT_NEAR(three[6 + k].pose.q[1], one[k].pose.q[1], 1e-12) << k;
  }
  try {
    (void)with_study(head + "slices = 2\nzc_mm = 210.0\n");
    ADD_FAILURE() << "slices with zc_mm accepted";
  } catch (const casefile::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("slices = 2 and zc_mm exclude each other"), std::string::npos) << e.what();
  }
}

TEST(StudyPoses, ContentHashCoversWhatDecidesARecord) {
  const std::string study = "[study]\nmodels = [\"analytic_paper\"]\n" + kGrid;
  const auto base = with_study(study).study->content_hash;
  EXPECT_EQ(with_study(study, {"case.description=\"another text\""}).study->content_hash, base);
  EXPECT_EQ(with_study(study, {"pose.alpha_deg=1.0"}).study->content_hash, base);
  EXPECT_NE(with_study(study, {"physical.youngs_modulus_pa=2.1e11"}).study->content_hash, base);
  EXPECT_NE(with_study(study, {"fe.elements_per_link=4"}).study->content_hash, base);
  EXPECT_NE(with_study(study, {"study.models=[\"analytic_consistent\"]"}).study->content_hash, base);
}

}  // namespace
