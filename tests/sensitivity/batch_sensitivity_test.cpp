// The batch's sensitivity block against the sensitivity command's computation: at a pose of the
// Eq. 44 map, each model's first-order sd and response at the spread's centres equal the
// first-order bands of pipeline::case_uncertainty, and the derivatives equal case_sensitivity's
// (the analytic models, the FE beam leg, the reduced solid leg); with the joints as their bonded
// solids, the joint solids' own inputs against the command's and against central differences of
// the batch's K; the Monte Carlo of the analytic models is the command's, and over a map it
// agrees with the first order for a small spread and not for a large one.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "batch/pose_record.hpp"
#include "batch/record_check.hpp"
#include "batch/report_sensitivity.hpp"
#include "batch/study_evaluation.hpp"
#include "batch/study_poses.hpp"
#include "casefile/case_error.hpp"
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

// The joints as the [joints] solids on coarse meshes, kept in memory: bonded, and their contact
// tangents (every input differentiated in either).
class BatchJointSolids : public ::testing::TestWithParam<const char*> {};

TEST_P(BatchJointSolids, TheFeBeamRecordIsTheCommandsAndKspKrpDoNotEnter) {
  pipeline::use_superelement_folder("");
  auto c = casefile::load_case(
      std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml",
      {fmt::format("fe.joint_springs=\"{}\"", GetParam()), "joints.mesh.element_size_mm=3",
       "joints.mesh.interface_element_size_mm=1.5", "joints.contact.level=0", "study.models=[\"fe_beam\"]"});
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
  // The joint solids' own inputs too, the command's derivatives (an input the model does not
  // differentiate would be null: none, with the housing along the stud).
  ASSERT_TRUE(block.contains("joint_inputs"));
  const auto& joints = block["joint_inputs"];
  const auto& command = at_case[0].joint_inputs;
  ASSERT_EQ(joints["inputs"].size(), command.size());
  int joint_checked = 0, nulls = 0;
  for (std::size_t i = 0; i < command.size(); ++i) {
    EXPECT_EQ(joints["inputs"][i], command[i].input.key);
    EXPECT_EQ(joints["input_values"][i].get<double>(), command[i].input.value_si) << command[i].input.key;
    for (std::size_t r = 0; r < at_case[0].responses.size(); ++r) {
      const auto& resp = at_case[0].responses[r];
      if (!joints["derivatives"].contains(resp.name) || !resp.differentiable) continue;
      const auto& recorded = joints["derivatives"][resp.name][i];
      ++joint_checked;
      if (!command[i].input.differentiated) {
        EXPECT_TRUE(recorded.is_null()) << command[i].input.key << " " << resp.name;
        ++nulls;
        continue;
      }
      ASSERT_TRUE(recorded.is_number()) << command[i].input.key << " " << resp.name;
      const double d = command[i].derivative[r];
      EXPECT_NEAR(recorded.get<double>(), d, 1e-7 * std::abs(d) + 1e-300) << command[i].input.key << " " << resp.name;
    }
  }
  EXPECT_GT(joint_checked, 24 * 10);
  EXPECT_EQ(nulls, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Joints, BatchJointSolids, ::testing::Values("bonded_solids", "contact_tangent_solids"),
                         [](const auto& p) { return std::string(p.param); });

// The study's models with the joints as their bonded solids record the joint solids' inputs,
// checked against central differences of the batch's own K with the case's [joints] key changed
// (the joint superelements condensed anew): a part's E and nu, for the beam and the reduced solid
// leg. The record reads back as written, and the store's check refuses one without the block.
TEST(BatchSensitivity, TheJointSolidModelsRecordTheJointInputsAsCentralDifferencesOfTheBatchsK) {
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml";
  const std::vector<std::string> options{"joints.mesh.element_size_mm=3", "joints.mesh.interface_element_size_mm=1.5",
                                         "fe.element_size_mm=4",
                                         "study.models=[\"fe_beam_joint_solids\", \"fe_solid_reduced_joint_solids\"]"};
  const auto c = casefile::load_case(path, options);
  const auto poses = batch::study_poses(c);
  const batch::StudyPose& pose = poses[poses.size() / 3];
  const batch::PoseRecord evaluated = batch::StudyEvaluator(c).evaluate(pose);
  const auto record = batch::to_json(evaluated);
  ASSERT_EQ(record["status"], "ok") << record.dump(1);
  const std::vector<std::string> models{"fe_beam_joint_solids", "fe_solid_reduced_joint_solids"};

  // K of each model with `key` at `value` (SI), from a batch of the changed case.
  const auto k_at = [&](const std::string& key, double value) {
    auto o = options;
    o.push_back(fmt::format("{}={:.17g}", key, value));
    const auto r = batch::StudyEvaluator(casefile::load_case(path, o)).evaluate(pose);
    std::map<std::string, core::Matrix6> k;
    for (const auto& m : models) k[m] = r.models.at(m).k;
    return k;
  };
  int checked = 0, moved = 0;
  double worst = 0.0;  // over the entries that move, |recorded - fd| / |recorded|
  for (const std::string key : {"joints.revolute.eye_youngs_modulus_pa", "joints.spherical.stud_youngs_modulus_pa",
                                "joints.revolute.eye_poisson_ratio"}) {
    const auto& keys = record["models"][models[0]]["sensitivity"]["joint_inputs"]["inputs"];
    const auto at = std::find(keys.begin(), keys.end(), key);
    ASSERT_NE(at, keys.end()) << key;
    const auto i = static_cast<std::size_t>(at - keys.begin());
    const double p = record["models"][models[0]]["sensitivity"]["joint_inputs"]["input_values"][i].get<double>();
    const double h = 1e-4 * p;
    const auto plus = k_at(key, p + h), minus = k_at(key, p - h);
    for (const auto& m : models) {
      const auto& model = record["models"][m];
      const auto& eig = model["indices"]["eigenvalues"];
      const double kmax = std::abs(eig[5].get<double>()), cond = kmax / std::abs(eig[0].get<double>());
      for (int d = 0; d < 6; ++d) {
        const std::string name = fmt::format("K{0}{0}", d + 1);
        const double recorded = model["sensitivity"]["joint_inputs"]["derivatives"][name][i].get<double>();
        const double fd = (plus.at(m)(d, d) - minus.at(m)(d, d)) / (2 * h);
        // 1e-6 of the derivative plus the central difference's rounding: the FE K carries
        // eps cond(K) ||K|| (sensitivity_fd.hpp), divided by h.
        const double tol = 1e-6 * std::abs(recorded) + 1.1e-16 * cond * kmax / h;
        EXPECT_NEAR(recorded, fd, tol) << m << " d" << name << "/d " << key;
        if (std::abs(recorded) * p / std::abs(model["k"][d][d].get<double>()) > 1e-5) {
          ++moved;
          worst = std::max(worst, std::abs(recorded - fd) / std::abs(recorded));
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 36);
  EXPECT_GE(moved, 30);  // elasticities above 1e-5: the checks are of derivatives that move K
  std::cout << "joint inputs in the batch record vs central differences of its K: " << moved << " of " << checked
            << " entries moved (elasticity > 1e-5), worst relative difference " << worst << "\n";

  // The report's maps carry the joint inputs after the case's, with the recorded elasticities.
  const auto maps =
      batch::sensitivity_map_data(nlohmann::json::array({{{"key", pose.key}}}), {{pose.key, evaluated}}, models);
  for (const auto& m : models) {
    const auto& map = maps.at(m);
    ASSERT_EQ(map["joint_inputs_from"].get<std::size_t>(), static_cast<std::size_t>(kInputCount)) << m;
    ASSERT_EQ(map["inputs"].size(), static_cast<std::size_t>(kInputCount) + 24) << m;
    const auto& joints = record["models"][m]["sensitivity"]["joint_inputs"];
    for (std::size_t i = 0; i < 24; ++i) {
      EXPECT_EQ(map["inputs"][kInputCount + i], joints["symbols"][i]) << m;
      const auto& v = joints["derivatives"]["K66"][i];
      const double expected =
          v.get<double>() * joints["input_values"][i].get<double>() / record["models"][m]["k"][5][5].get<double>();
      EXPECT_DOUBLE_EQ(map["elasticity"][5][kInputCount + i][0].get<double>(), expected) << m << " " << i;
    }
  }

  // Read back as written; the store's check wants the block exactly where the store records it.
  EXPECT_EQ(batch::to_json(batch::pose_record_from_json(record)).dump(), record.dump());
  const batch::RecordExpectation expected{pose.key, record["case_hash"].get<std::string>(), models, models, models};
  EXPECT_EQ(batch::record_defect(record, expected), "");
  auto without = record;
  without["models"]["fe_beam_joint_solids"]["sensitivity"].erase("joint_inputs");
  EXPECT_NE(
      batch::record_defect(without, expected).find("models.fe_beam_joint_solids.sensitivity has no \"joint_inputs\""),
      std::string::npos)
      << batch::record_defect(without, expected);
  auto renamed = record;
  renamed["models"]["fe_beam_joint_solids"]["sensitivity"]["joint_inputs"]["inputs"][3] = "joints.spherical.x_mm";
  EXPECT_NE(batch::record_defect(renamed, expected).find("joint_inputs.inputs[3]"), std::string::npos)
      << batch::record_defect(renamed, expected);
  auto damaged = record;
  damaged["models"]["fe_solid_reduced_joint_solids"]["sensitivity"]["joint_inputs"]["derivatives"]["K11"][5] = "x";
  EXPECT_NE(batch::record_defect(damaged, expected).find("joint_inputs.derivatives.K11 holds \"x\""), std::string::npos)
      << batch::record_defect(damaged, expected);
}

TEST(BatchSensitivity, TheReducedSolidLegsRecordIsTheCommandsWithEitherFaceCoupling) {
  // The links as superelements of 4 mm tet10 tubes, kept in memory. Rigid and distributing
  // faces: every input differentiated, none null, the record's derivatives the command's.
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
    // The report's maps name no input as not differentiated.
    const auto maps = batch::sensitivity_map_data(nlohmann::json::array({{{"key", pose.key}}}), {{pose.key, evaluated}},
                                                  {"fe_solid_reduced"});
    const auto& m = maps["fe_solid_reduced"];
    EXPECT_EQ(m["not_differentiated"], nlohmann::json::array()) << faces;
    const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
    const pipeline::SensitivityModels reduced{false, false, false, PoseHold::coordinates, true};
    const auto at_case = pipeline::case_sensitivity(c, state, reduced).at(0);
    int checked = 0;
    for (const auto& r : at_case.responses) {
      if (!block["derivatives"].contains(r.name) || !r.differentiable) continue;
      for (int k = 0; k < kInputCount; ++k) {
        const auto& recorded = block["derivatives"][r.name][k];
        ASSERT_TRUE(recorded.is_number()) << faces << ": " << r.name << " / " << info(static_cast<Input>(k)).symbol;
        const double d = r.derivative[static_cast<std::size_t>(k)];
        EXPECT_NEAR(recorded.get<double>(), d, 1e-9 * std::abs(d) + 1e-300)
            << faces << ": d" << r.name << "/d" << info(static_cast<Input>(k)).symbol;
      }
      ++checked;
    }
    EXPECT_GT(checked, 10);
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

// A record's Monte Carlo statistics of one response against the command's band `b`, each to
// `relative` of the command's value.
void expect_monte_carlo_statistics(const nlohmann::json& recorded, const ResponseBand& b, double relative,
                                   const std::string& what) {
  for (const auto& [field, expected] : {std::pair{"mean", b.mc_mean}, std::pair{"sd", b.mc_sd},
                                        std::pair{"p025", b.mc_p025}, std::pair{"p975", b.mc_p975}}) {
    EXPECT_NEAR(recorded[field].get<double>(), expected, relative * std::abs(expected) + 1e-300)
        << what << " " << field;
  }
}

// A record's Monte Carlo block of a leg that drew `samples` samples, none failed, against the
// command's bands of the same model: each response's statistics to `relative`; returns how many
// responses were compared.
int expect_drawn_monte_carlo(const nlohmann::json& record, const std::string& model,
                             const std::vector<ResponseBand>& command, int samples, double relative) {
  const auto& mc = record["models"][model]["sensitivity"]["monte_carlo"];
  EXPECT_TRUE(mc.is_object()) << record.dump(1);
  if (!mc.is_object()) return 0;
  EXPECT_EQ(mc["samples"], samples) << model;
  EXPECT_EQ(mc["failed_samples"], 0) << model;
  int checked = 0;
  for (const auto& b : command) {
    if (!mc["responses"].contains(b.name)) continue;
    EXPECT_EQ(b.samples, samples) << model << " " << b.name;
    expect_monte_carlo_statistics(mc["responses"][b.name], b, relative, model + " " + b.name);
    ++checked;
  }
  return checked;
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
        expect_monte_carlo_statistics(mc["responses"][b.name], b, 1e-10,
                                      fmt::format("pose {} {} {}", at, record_names[m], b.name));
      }
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(BatchSensitivity, ASpreadOfTheJointSolidsInputsGivesTheJointSolidLegsFirstOrderBandsAsTheCommand) {
  // The R eye's E and the S stud length uncertain (coarse joints, in memory): the record of
  // fe_beam_joint_solids holds the first-order sd and the responses at the spread's centres of
  // pipeline::case_uncertainty at the pose (the case with [joints] at the centres); it draws no
  // Monte Carlo sample without [sensitivity] solid_monte_carlo_samples, and a study of that leg
  // alone with monte_carlo_samples is then refused naming the keys. The analytic paper model, which the joint solids do
  // not enter, has no band from them (sd 0).
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml";
  const std::vector<std::string> options{"joints.mesh.element_size_mm=3", "joints.mesh.interface_element_size_mm=1.5",
                                         "study.models=[\"analytic_paper\", \"fe_beam_joint_solids\"]",
                                         "study.monte_carlo_samples=0",
                                         "sensitivity.uncertain={\"R E_eye\"={interval=[2.0e11, 2.3e11]}, "
                                         "\"joints.spherical.stud_length_mm\"={normal=[12.2, 0.05]}}"};
  const auto c = casefile::load_case(path, options);
  const auto poses = batch::study_poses(c);
  const batch::StudyPose& pose = poses[poses.size() / 2];
  const auto record = batch::to_json(batch::StudyEvaluator(c).evaluate(pose));
  ASSERT_EQ(record["status"], "ok") << record.dump(1);
  const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
  auto joint_solids = c;
  joint_solids.fe.joint_springs = mesh::JointRepresentation::bonded_solids;
  const auto bands = pipeline::case_uncertainty(joint_solids, state, {false, false, true}, *c.uncertainty);
  const auto& block = record["models"]["fe_beam_joint_solids"]["sensitivity"];
  ASSERT_TRUE(block.contains("first_order_sd")) << block.dump();
  int checked = 0;
  for (const auto& b : bands.at(0).bands) {
    if (!block["first_order_sd"].contains(b.name)) continue;
    EXPECT_NEAR(block["first_order_sd"][b.name].get<double>(), b.first_order_sd, 1e-9 * b.first_order_sd) << b.name;
    EXPECT_NEAR(block["first_order_centre"][b.name].get<double>(), b.centre, 1e-9 * std::abs(b.centre)) << b.name;
    EXPECT_GT(b.first_order_sd, 0.0) << b.name;
    ++checked;
  }
  EXPECT_GE(checked, 8);
  EXPECT_FALSE(block.contains("monte_carlo"));
  for (const auto& [name, sd] : record["models"]["analytic_paper"]["sensitivity"]["first_order_sd"].items())
    EXPECT_EQ(sd.get<double>(), 0.0) << name;
  auto sampled = options;
  sampled.emplace_back("study.monte_carlo_samples=100");
  const auto cs = casefile::load_case(path, sampled);
  EXPECT_NE(batch::why_no_monte_carlo(cs, casefile::StudyModel::fe_beam_joint_solids)
                .find("joints.revolute.eye_youngs_modulus_pa, joints.spherical.stud_length_mm change its joint solids"),
            std::string::npos)
      << batch::why_no_monte_carlo(cs, casefile::StudyModel::fe_beam_joint_solids);
  // The spread is the joint solids' alone: the analytic model, which they do not enter, draws
  // none either (every sample would be the same model).
  EXPECT_NE(batch::why_no_monte_carlo(cs, casefile::StudyModel::analytic_paper)
                .find("enter only the FE legs whose joints are the joint solids"),
            std::string::npos)
      << batch::why_no_monte_carlo(cs, casefile::StudyModel::analytic_paper);
  sampled.emplace_back("study.models=[\"fe_beam_joint_solids\"]");
  try {
    (void)batch::StudyEvaluator(casefile::load_case(path, sampled));
    ADD_FAILURE() << "a study of the joint-solid leg alone would sample its joints";
  } catch (const casefile::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("would draw no sample"), std::string::npos) << e.what();
  }
  // With [sensitivity] solid_monte_carlo_samples = 3 that study draws the first 3 samples, each
  // with its joints formed anew (once for every pose), and its record's Monte Carlo is the
  // command's at the pose: the same samples through the command's path.
  sampled.emplace_back("sensitivity.solid_monte_carlo_samples=3");
  const auto cj = casefile::load_case(path, sampled);
  EXPECT_TRUE(batch::draws_monte_carlo(cj, casefile::StudyModel::fe_beam_joint_solids))
      << batch::why_no_monte_carlo(cj, casefile::StudyModel::fe_beam_joint_solids);
  const auto sampled_record = batch::to_json(batch::StudyEvaluator(cj).evaluate(pose));
  ASSERT_EQ(sampled_record["status"], "ok") << sampled_record.dump(1);
  auto cj_joint_solids = cj;
  cj_joint_solids.fe.joint_springs = mesh::JointRepresentation::bonded_solids;
  const auto command = pipeline::case_uncertainty(cj_joint_solids, state, {false, false, true}, *cj.uncertainty);
  EXPECT_GE(expect_drawn_monte_carlo(sampled_record, "fe_beam_joint_solids", command.at(0).bands, 3, 1e-9), 8);
}

TEST(BatchSensitivity, TheFeLegsMonteCarloIsTheCommandsAndTheReducedLegsOnlyWhenTheSpreadLeavesItsLinksAlone) {
  // Ksp and Krp uncertain: the beam leg's samples are meshed and solved anew, the reduced solid
  // leg's reuse the links' superelements (4 mm tet10, in memory), and each record's Monte Carlo
  // is pipeline::case_uncertainty's with the same seed (the case rebuilt per sample through the
  // command's path); the beam leg with bonded joint solids, which they do not enter, draws none.
  // With E uncertain each reduced sample would condense the links anew: without [sensitivity]
  // solid_monte_carlo_samples its record has the first order only while the beam leg still
  // samples, and a study of reduced legs alone refuses the key; with it, it draws its first
  // samples as the command does.
  pipeline::use_superelement_folder("");
  const std::string path = std::string(PKM_SOURCE_DIR) + "/cases/config1_sensitivity.toml";
  const std::vector<std::string> options{
      "fe.element_size_mm=4", "joints.mesh.element_size_mm=3", "joints.mesh.interface_element_size_mm=1.5",
      "study.models=[\"fe_beam\", \"fe_solid_reduced\", \"fe_beam_joint_solids\"]", "study.monte_carlo_samples=200"};
  const auto c = casefile::load_case(path, options);
  EXPECT_TRUE(batch::draws_monte_carlo(c, casefile::StudyModel::fe_beam));
  EXPECT_TRUE(batch::draws_monte_carlo(c, casefile::StudyModel::fe_solid_reduced));
  EXPECT_FALSE(batch::draws_monte_carlo(c, casefile::StudyModel::fe_solid));
  EXPECT_FALSE(batch::draws_monte_carlo(c, casefile::StudyModel::fe_beam_joint_solids));
  EXPECT_NE(batch::why_no_monte_carlo(c, casefile::StudyModel::fe_beam_joint_solids).find("joint solids"),
            std::string::npos);
  // A study of that leg alone would draw nothing: refused, naming the model and the keys.
  {
    auto alone = options;
    alone.emplace_back("study.models=[\"fe_beam_joint_solids\"]");
    try {
      (void)batch::StudyEvaluator(casefile::load_case(path, alone));
      ADD_FAILURE() << "a study of the joint-solid leg alone sampled Ksp and Krp, which do not enter it";
    } catch (const casefile::CaseError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("monte_carlo_samples = 200 would draw no sample"), std::string::npos) << what;
      EXPECT_NE(what.find("fe_beam_joint_solids: its joints are joint solids"), std::string::npos) << what;
      EXPECT_NE(what.find(info(Input::s_joint_stiffness).key), std::string::npos) << what;
      EXPECT_NE(what.find(info(Input::r_joint_stiffness).key), std::string::npos) << what;
    }
  }
  const auto poses = batch::study_poses(c);
  const batch::StudyPose& pose = poses[poses.size() / 3];
  const auto record = batch::to_json(batch::StudyEvaluator(c).evaluate(pose));
  ASSERT_EQ(record["status"], "ok") << record.dump(1);
  auto spec = *c.uncertainty;
  spec.monte_carlo_samples = 200;
  const auto state = geometry::inverse_kinematics(c.mechanism, pose.pose);
  const pipeline::SensitivityModels fe_legs{false, false, true, PoseHold::coordinates, true, false};
  const auto command = pipeline::case_uncertainty(c, state, fe_legs, spec);
  ASSERT_EQ(command.size(), 2u);
  const char* record_names[] = {"fe_beam", "fe_solid_reduced"};
  for (std::size_t m = 0; m < 2; ++m) {
    const auto& mc = record["models"][record_names[m]]["sensitivity"]["monte_carlo"];
    ASSERT_TRUE(mc.is_object()) << record_names[m];
    EXPECT_EQ(mc["samples"], 200);
    EXPECT_EQ(mc["failed_samples"], 0);
    int checked = 0;
    for (const auto& b : command[m].bands) {
      if (!mc["responses"].contains(b.name)) continue;
      ASSERT_EQ(b.samples, 200) << record_names[m] << " " << b.name;
      // The same legs solved anew: the two paths agree to the FE legs' rounding.
      expect_monte_carlo_statistics(mc["responses"][b.name], b, 1e-8, fmt::format("{} {}", record_names[m], b.name));
      ++checked;
    }
    EXPECT_GT(checked, 10) << record_names[m];
  }
  // Ksp and Krp do not enter the leg with bonded joint solids: a zero band, and no samples of
  // the same leg.
  const auto& joints = record["models"]["fe_beam_joint_solids"]["sensitivity"];
  EXPECT_FALSE(joints.contains("monte_carlo"));
  ASSERT_TRUE(joints["first_order_sd"].contains("K11"));
  for (const auto& [name, sd] : joints["first_order_sd"].items()) EXPECT_EQ(sd.get<double>(), 0.0) << name;

  // E, nu and l1 uncertain too: each beam sample has its own material and geometry, and the
  // pose solved again; the reduced leg's links would change.
  auto o = options;
  o.emplace_back("sensitivity.uncertain.E={interval=[2.0e11, 2.1e11]}");
  o.emplace_back("sensitivity.uncertain.nu={interval=[0.26, 0.32]}");
  o.emplace_back("sensitivity.uncertain.l1={interval=[279.5, 280.5]}");
  const auto with_e = casefile::load_case(path, o);
  EXPECT_TRUE(batch::draws_monte_carlo(with_e, casefile::StudyModel::fe_beam));
  EXPECT_FALSE(batch::draws_monte_carlo(with_e, casefile::StudyModel::fe_solid_reduced));
  const auto first_order = batch::to_json(batch::StudyEvaluator(with_e).evaluate(pose));
  ASSERT_EQ(first_order["status"], "ok") << first_order.dump(1);
  EXPECT_TRUE(first_order["models"]["fe_solid_reduced"]["sensitivity"].contains("first_order_sd"));
  EXPECT_FALSE(first_order["models"]["fe_solid_reduced"]["sensitivity"].contains("monte_carlo"));
  const auto& beam_mc = first_order["models"]["fe_beam"]["sensitivity"]["monte_carlo"];
  ASSERT_TRUE(beam_mc.is_object());
  auto spread = *with_e.uncertainty;
  spread.monte_carlo_samples = 200;
  const pipeline::SensitivityModels beam_only{false, false, true, PoseHold::coordinates, false, false};
  int beam_checked = 0;
  for (const auto& b : pipeline::case_uncertainty(with_e, state, beam_only, spread).at(0).bands) {
    if (!beam_mc["responses"].contains(b.name)) continue;
    expect_monte_carlo_statistics(beam_mc["responses"][b.name], b, 1e-8, "E, nu, l1: fe_beam " + b.name);
    ++beam_checked;
  }
  EXPECT_GT(beam_checked, 10);
  o.emplace_back("study.models=[\"fe_solid_reduced\"]");
  try {
    (void)batch::StudyEvaluator(casefile::load_case(path, o));
    ADD_FAILURE() << "a study of reduced legs alone sampled a spread that changes their links";
  } catch (const casefile::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("monte_carlo_samples = 200"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fe_solid_reduced: the uncertain inputs physical.youngs_modulus_pa"),
              std::string::npos)
        << e.what();
  }
  // With [sensitivity] solid_monte_carlo_samples = 2 that study draws the first 2 samples, each
  // with its link bodies condensed anew for their stiffness, and its record's Monte Carlo is the
  // command's at the pose.
  o.emplace_back("sensitivity.solid_monte_carlo_samples=2");
  const auto with_solids = casefile::load_case(path, o);
  EXPECT_TRUE(batch::draws_monte_carlo(with_solids, casefile::StudyModel::fe_solid_reduced))
      << batch::why_no_monte_carlo(with_solids, casefile::StudyModel::fe_solid_reduced);
  const auto sampled = batch::to_json(batch::StudyEvaluator(with_solids).evaluate(pose));
  ASSERT_EQ(sampled["status"], "ok") << sampled.dump(1);
  const pipeline::SensitivityModels reduced_only{false, false, false, PoseHold::coordinates, true, false};
  const auto reduced_command =
      pipeline::case_uncertainty(with_solids, state, reduced_only, *with_solids.uncertainty).at(0).bands;
  EXPECT_GT(expect_drawn_monte_carlo(sampled, "fe_solid_reduced", reduced_command, 2, 1e-8), 10);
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
