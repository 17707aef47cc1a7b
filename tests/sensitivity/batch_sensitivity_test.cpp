// The batch's sensitivity block against the sensitivity command's computation: at a pose of the
// Eq. 44 map, each model's first-order sd and response at the spread's centres equal the
// first-order bands of pipeline::case_uncertainty, and the derivatives equal case_sensitivity's.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "batch/study_evaluation.hpp"
#include "batch/study_poses.hpp"
#include "casefile/case_file.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/case_sensitivity.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm::sensitivity {
namespace {

TEST(BatchSensitivity, TheRecordsBandsAreTheCommandsFirstOrderAtTheSpreadsCentres) {
  auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml");
  const auto poses = batch::study_poses(c);
  ASSERT_GT(poses.size(), 100u);
  const batch::StudyPose& pose = poses[poses.size() / 3];  // away from the grid's centre and edges
  const auto record = batch::to_json(batch::StudyEvaluator(c).evaluate(pose));
  ASSERT_EQ(record["status"], "ok") << record.dump(1);

  auto spec = *c.uncertainty;
  spec.monte_carlo_samples = 0;
  const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
  const auto bands = pipeline::case_uncertainty(c, state, {true, true, true}, spec);
  const auto at_case = pipeline::case_sensitivity(c, state, {true, true, true});
  ASSERT_EQ(bands.size(), 3u);
  const char* record_names[] = {"analytic_paper", "analytic_consistent", "fe_beam"};
  int checked = 0;
  for (std::size_t m = 0; m < 3; ++m) {
    const auto& block = record["models"][record_names[m]]["sensitivity"];
    ASSERT_TRUE(block.contains("first_order_sd")) << record_names[m];
    for (const auto& b : bands[m].bands) {
      if (!block["first_order_sd"].contains(b.name)) continue;
      ++checked;
      // The analytic models are the same arithmetic; the FE leg is solved anew, so its
      // rounding (cond(K) u, ~1e-10 here) separates the two.
      const double tol = m == 2 ? 1e-7 : 1e-12;
      EXPECT_NEAR(block["first_order_sd"][b.name].get<double>(), b.first_order_sd, tol * std::abs(b.first_order_sd))
          << record_names[m] << " " << b.name;
      EXPECT_NEAR(block["first_order_centre"][b.name].get<double>(), b.centre, tol * std::abs(b.centre))
          << record_names[m] << " " << b.name;
    }
    // The derivatives themselves are those at the case's values.
    for (const auto& r : at_case[m].responses) {
      if (!block["derivatives"].contains(r.name) || !r.differentiable) continue;
      for (int k = 0; k < kInputCount; ++k) {
        const double d = r.derivative[static_cast<std::size_t>(k)];
        const double tol = (m == 2 ? 1e-7 : 1e-12) * std::abs(d) + 1e-300;
        EXPECT_NEAR(block["derivatives"][r.name][k].get<double>(), d, tol)
            << record_names[m] << " d" << r.name << "/d" << info(static_cast<Input>(k)).symbol;
      }
    }
  }
  EXPECT_GT(checked, 30);
  // And the centres are not the case's values: Ksp and Krp move K by ~30 % (the band is not
  // about the record's K).
  const double k11 = record["models"]["analytic_paper"]["k"][0][0].get<double>();
  const double centre = record["models"]["analytic_paper"]["sensitivity"]["first_order_centre"]["K11"].get<double>();
  EXPECT_GT(centre / k11, 1.2);
}

TEST(BatchSensitivity, WithBondedJointSolidsTheFeBeamRecordIsTheCommandsAndKspKrpDoNotEnter) {
  // The joints as the [joints] solids on coarse meshes, kept in memory.
  pipeline::use_superelement_folder("");
  auto c = casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml",
                               {"fe.joint_springs=\"bonded_solids\"", "joints.mesh.element_size_mm=3",
                                "joints.mesh.interface_element_size_mm=1.5", "study.models=[\"fe_beam\"]"});
  const auto poses = batch::study_poses(c);
  const batch::StudyPose& pose = poses[poses.size() / 3];
  const auto record = batch::to_json(batch::StudyEvaluator(c).evaluate(pose));
  ASSERT_EQ(record["status"], "ok") << record.dump(1);
  const auto& block = record["models"]["fe_beam"]["sensitivity"];
  const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
  const auto at_case = pipeline::case_sensitivity(c, state, {false, false, true});
  ASSERT_EQ(at_case.size(), 1u);
  int checked = 0;
  for (const auto& r : at_case[0].responses) {
    if (!block["derivatives"].contains(r.name) || !r.differentiable) continue;
    for (Input in : {Input::s_joint_stiffness, Input::r_joint_stiffness})
      EXPECT_EQ(block["derivatives"][r.name][index(in)].get<double>(), 0.0) << r.name << " / " << info(in).symbol;
    for (int k = 0; k < kInputCount; ++k) {
      const double d = r.derivative[static_cast<std::size_t>(k)];
      EXPECT_NEAR(block["derivatives"][r.name][k].get<double>(), d, 1e-7 * std::abs(d) + 1e-300)
          << "d" << r.name << "/d" << info(static_cast<Input>(k)).symbol;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace pkm::sensitivity
