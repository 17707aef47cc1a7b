// The batch's sensitivity block against the sensitivity command's computation: at a pose of the
// Eq. 44 map, each model's first-order sd and response at the spread's centres equal the
// first-order bands of pipeline::case_uncertainty, and the derivatives equal case_sensitivity's
// (the analytic models, the FE beam leg, the reduced solid leg); the Monte Carlo of the analytic
// models is the command's, and over a map it agrees with the first order for a small spread and
// not for a large one.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "batch/report_sensitivity.hpp"
#include "batch/study_evaluation.hpp"
#include "batch/study_poses.hpp"
#include "casefile/case_file.hpp"
#include "core/hash.hpp"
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

TEST(BatchSensitivity, TheReducedSolidLegsRecordIsTheCommandsWithTheUndifferentiatedInputsNull) {
  // The links as superelements of 4 mm tet10 tubes, kept in memory. Rigid faces: every input
  // differentiated; distributing faces: D and d null.
  pipeline::use_superelement_folder("");
  for (const std::string faces : {"rigid", "distributing"}) {
    const auto c = casefile::load_case(
        std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml",
        {"fe.element_size_mm=4", "study.models=[\"fe_solid_reduced\"]", "fe.face_coupling=\"" + faces + "\""});
    const auto poses = batch::study_poses(c);
    const batch::StudyPose& pose = poses[poses.size() / 3];
    const batch::PoseRecord evaluated = batch::StudyEvaluator(c).evaluate(pose);
    const auto record = batch::to_json(evaluated);
    ASSERT_EQ(record["status"], "ok") << record.dump(1);
    const auto& block = record["models"]["fe_solid_reduced"]["sensitivity"];
    // The report's maps name the inputs not differentiated and choose the dominant input among
    // the others.
    const auto maps = batch::sensitivity_map_data(nlohmann::json::array({{{"key", pose.key}}}), {{pose.key, evaluated}},
                                                  {"fe_solid_reduced"});
    const auto& m = maps["fe_solid_reduced"];
    EXPECT_EQ(m["not_differentiated"],
              faces == "distributing" ? nlohmann::json::array({"D", "d"}) : nlohmann::json::array())
        << faces;
    for (const auto& row : m["dominant"]) {
      for (const auto& input : row) {
        if (faces == "distributing" && input.is_number()) {
          EXPECT_NE(input.get<int>(), index(Input::link_outer_diameter));
          EXPECT_NE(input.get<int>(), index(Input::link_inner_diameter));
        }
      }
    }
    const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
    const pipeline::SensitivityModels reduced{false, false, false, PoseHold::coordinates, true};
    const auto at_case = pipeline::case_sensitivity(c, state, reduced).at(0);
    int checked = 0, nulls = 0;
    for (const auto& r : at_case.responses) {
      if (!block["derivatives"].contains(r.name) || !r.differentiable) continue;
      for (int k = 0; k < kInputCount; ++k) {
        const auto& recorded = block["derivatives"][r.name][k];
        if (!at_case.differentiated[static_cast<std::size_t>(k)]) {
          EXPECT_TRUE(recorded.is_null()) << r.name << " / " << info(static_cast<Input>(k)).symbol;
          ++nulls;
          continue;
        }
        const double d = r.derivative[static_cast<std::size_t>(k)];
        EXPECT_NEAR(recorded.get<double>(), d, 1e-9 * std::abs(d) + 1e-300)
            << faces << ": d" << r.name << "/d" << info(static_cast<Input>(k)).symbol;
      }
      ++checked;
    }
    EXPECT_GT(checked, 10);
    EXPECT_EQ(nulls > 0, faces == "distributing") << faces;
    // The band at the spread's centres (Ksp and Krp, both differentiated) is the command's.
    auto spec = *c.uncertainty;
    spec.monte_carlo_samples = 0;
    const auto bands = pipeline::case_uncertainty(c, state, reduced, spec).at(0).bands;
    int banded = 0;
    for (const auto& b : bands) {
      if (!block["first_order_sd"].contains(b.name)) continue;
      EXPECT_NEAR(block["first_order_sd"][b.name].get<double>(), b.first_order_sd, 1e-9 * b.first_order_sd)
          << faces << ": " << b.name;
      ++banded;
    }
    EXPECT_GT(banded, 10);
  }
}

// The analytic models of the Eq. 44 map with [study] monte_carlo_samples and the spread `spread`
// ("sensitivity.uncertain.<input>={...}" overrides) over a coarse grid.
casefile::CaseFile monte_carlo_case(std::int64_t samples, const std::vector<std::string>& spread,
                                    const std::string& grid = "[37, 73]") {
  std::vector<std::string> o{"study.models=[\"analytic_paper\", \"analytic_consistent\"]",
                             fmt::format("study.monte_carlo_samples={}", samples),
                             fmt::format("study.poses=[{{name=\"fig8\", kind=\"subworkspace\", configuration=\"I\", "
                                         "grid={}}}]",
                                         grid)};
  if (!spread.empty()) o.emplace_back("sensitivity.uncertain={}");
  for (const auto& s : spread) o.push_back(s);
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml", o);
}

TEST(BatchSensitivity, APosesMonteCarloIsTheCommandsAndEveryPoseDrawsTheSameLegs) {
  // The record's Monte Carlo against pipeline::case_uncertainty (the `pkmfem sensitivity`
  // path: the case rebuilt per sample, each model through its derivatives) with the case's
  // seed, at two poses: the same draws through another code path, and the same at every pose.
  const auto c = monte_carlo_case(500, {});
  const auto poses = batch::study_poses(c);
  const batch::StudyEvaluator ev(c);
  auto spec = *c.uncertainty;
  spec.monte_carlo_samples = 500;
  int checked = 0;
  for (const std::size_t at : {poses.size() / 3, poses.size() / 3 + 40}) {
    const batch::StudyPose& pose = poses[at];
    auto record = batch::to_json(ev.evaluate(pose));
    ASSERT_EQ(record["status"], "ok") << record.dump(1);
    auto rerun = batch::to_json(ev.evaluate(pose));
    record.erase("timings"), rerun.erase("timings");
    EXPECT_EQ(rerun, record);  // a rerun draws the same samples

    const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
    const auto bands = pipeline::case_uncertainty(c, state, {true, true, false}, spec);
    ASSERT_EQ(bands.size(), 2u);
    const char* record_names[] = {"analytic_paper", "analytic_consistent"};
    for (std::size_t m = 0; m < 2; ++m) {
      const auto& mc = record["models"][record_names[m]]["sensitivity"]["monte_carlo"];
      ASSERT_TRUE(mc.is_object()) << record_names[m];
      EXPECT_EQ(mc["samples"], 500);
      EXPECT_EQ(mc["failed_samples"], 0);
      EXPECT_EQ(mc["seed"], core::hex64(spec.seed));
      for (const auto& b : bands[m].bands) {
        if (!mc["responses"].contains(b.name)) continue;
        ++checked;
        const auto& r = mc["responses"][b.name];
        for (const auto& [field, expected] : {std::pair{"mean", b.mc_mean}, std::pair{"sd", b.mc_sd},
                                              std::pair{"p025", b.mc_p025}, std::pair{"p975", b.mc_p975}}) {
          EXPECT_NEAR(r[field].get<double>(), expected, 1e-10 * std::abs(expected) + 1e-300)
              << "pose " << at << " " << record_names[m] << " " << b.name << " " << field;
        }
      }
    }
  }
  EXPECT_GT(checked, 40);
}

// The report data of the map over every pose of `c`.
nlohmann::json map_data(const casefile::CaseFile& c) {
  const auto poses = batch::study_poses(c);
  const batch::StudyEvaluator ev(c);
  std::map<std::string, batch::PoseRecord> records;
  nlohmann::json set = nlohmann::json::array();
  for (const auto& p : poses) {
    records.emplace(p.key, ev.evaluate(p));
    set.push_back({{"key", p.key}});
  }
  return batch::sensitivity_map_data(set, records, {"analytic_paper", "analytic_consistent"});
}

TEST(BatchSensitivity, TheMapsMonteCarloIsTheFirstOrderForASmallSpreadAndNotForALargeOne) {
  // N samples per pose: a sample sd's relative standard error is about 1/sqrt(2N) for a normal
  // response (less for these uniform inputs, whose kurtosis is below 3) and the mean's is
  // sd/sqrt(N). A small spread (+-0.2 % on Ksp and Krp, +-0.02 mm on l1) leaves every diagonal
  // entry linear to ~1e-6: ratio 1 and shift 0 within 5 standard errors at every pose. The
  // paper's Ksp and Krp up to the bonded extraction's: ka = 1/(C' + 1/Ksp + 1/Krp) is concave,
  // and the mean of every entry they move falls below K at the centres by more than 10
  // standard errors at every pose.
  const int n = 4000;
  const auto small = map_data(monte_carlo_case(n,
                                               {"sensitivity.uncertain.Ksp={interval=[2.495e8, 2.505e8]}",
                                                "sensitivity.uncertain.Krp={interval=[0.7984e8, 0.8016e8]}",
                                                "sensitivity.uncertain.l1={interval=[279.98, 280.02]}"},
                                               "[3, 3]"));
  const auto large = map_data(monte_carlo_case(n,
                                               {"sensitivity.uncertain.Ksp={interval=[2.5e8, 5.171e8]}",
                                                "sensitivity.uncertain.Krp={interval=[0.8e8, 4.769e8]}"},
                                               "[3, 3]"));
  for (const char* model : {"analytic_paper", "analytic_consistent"}) {
    const auto& s = small.at(model).at("monte_carlo");
    const auto& l = large.at(model).at("monte_carlo");
    EXPECT_EQ(s["samples"], n);
    double worst_ratio = 0.0, worst_shift = 0.0, largest_shift = 0.0;
    int checked = 0;
    for (std::size_t d = 0; d < 6; ++d) {
      for (std::size_t p = 0; p < 9; ++p) {
        ASSERT_TRUE(s["sd_ratio"][d][p].is_number()) << model << " K" << d + 1 << d + 1 << " pose " << p;
        worst_ratio = std::max(worst_ratio, std::abs(s["sd_ratio"][d][p].get<double>() - 1.0));
        worst_shift = std::max(worst_shift, std::abs(s["mean_shift"][d][p].get<double>()));
        // kx..kv (kw does not depend on Ksp or Krp): below K at the centres at every pose.
        if (d < 5) {
          ASSERT_TRUE(l["mean_shift"][d][p].is_number()) << model << " K" << d + 1 << d + 1 << " pose " << p;
          const double below = -l["mean_shift"][d][p].get<double>();
          EXPECT_GT(below, 10.0 / std::sqrt(double(n))) << model << " K" << d + 1 << d + 1 << " pose " << p;
          largest_shift = std::max(largest_shift, below);
        }
        ++checked;
      }
    }
    std::cout << fmt::format(
        "[ figures  ] {}: small spread, largest |MC sd / first-order sd - 1| {:.2e} (bar {:.2e}), |mean shift| "
        "{:.2e} sd (bar {:.2e}); large spread, largest mean shift below K(centres) {:.3f} sd ({:.1f} standard "
        "errors)\n",
        model, worst_ratio, 5.0 / std::sqrt(2.0 * n), worst_shift, 5.0 / std::sqrt(double(n)), largest_shift,
        largest_shift * std::sqrt(double(n)));
    EXPECT_EQ(checked, 54);
    EXPECT_LT(worst_ratio, 5.0 / std::sqrt(2.0 * n)) << model;
    EXPECT_LT(worst_shift, 5.0 / std::sqrt(double(n))) << model;
  }
}

}  // namespace
}  // namespace pkm::sensitivity
