// A batch with the Richardson-extrapolated reduced solid leg (fe_solid_reduced_extrapolated)
// beside the reduced solid leg, on coarse tet10 links: each record's levels are the reduced
// legs built here at the three element sizes, its orders and extrapolated eigenvalues are
// fem::richardson of theirs, the finest level is the fe_solid_reduced model of the same pose,
// an extrapolated eigenvalue lies below the finest mesh's (a conforming displacement model is
// too stiff: K_h - K is positive semi-definite, so every lambda_i(K_h) >= lambda_i(K)), and the
// report's summary is that of the records.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "analytic/stiffness_model.hpp"
#include "batch/batch_runner.hpp"
#include "batch/record_check.hpp"
#include "batch/report_data.hpp"
#include "batch/result_store.hpp"
#include "batch/study_evaluation.hpp"
#include "batch_test_support.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "core/matrix6.hpp"
#include "fem/richardson.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"

namespace {

using namespace pkm;
using core::Matrix6;
using core::Vector6;

const std::string kStudy = R"(
[fe]
solid_element = "tet10"
element_size_mm = 3.0

[study]
models = ["fe_beam", "fe_solid_reduced", "fe_solid_reduced_extrapolated"]
check_limits = false
extrapolation_ratio = 1.4
extrapolation_orders = [0.5, 10.0]

[[study.poses]]
name = "grid"
kind = "subworkspace"
configuration = "I"
grid = [2, 2]
)";

TEST(BatchExtrapolated, RecordsAreTheRichardsonExtrapolationOfTheReducedLegsAtThreeSizes) {
  const std::string cache = test::fresh_dir("extrapolated_cache");
  pipeline::use_superelement_folder(cache);
  const auto c = casefile::parse_case(test::config1_with_study(kStudy), "extrapolated_test.toml");
  const std::string dir = test::fresh_dir("extrapolated");
  const auto summary = batch::run_batch(c, dir, {});
  EXPECT_EQ(summary.ok, 4U);
  // Two link bodies (280 and 260 mm) at three sizes; the finest shared with fe_solid_reduced.
  EXPECT_EQ(pipeline::superelement_cache().stats().built, 6);

  const double sizes_m[3] = {3e-3 * 1.4 * 1.4, 3e-3 * 1.4, 3e-3};
  const auto records = test::read_records(dir);
  ASSERT_EQ(records.size(), 4U);
  std::size_t extrapolated = 0;
  double order_max = 0.0;
  for (const auto& [key, r] : records) {
    const auto& m = r["models"]["fe_solid_reduced_extrapolated"];
    const auto& b = m["richardson"];
    for (std::size_t l = 0; l < 3; ++l) EXPECT_NEAR(b["element_sizes_m"][l].get<double>(), sizes_m[l], 1e-15);
    EXPECT_EQ(b["order_band"], nlohmann::json({0.5, 10.0}));

    // The levels, built here: the reduced leg at each size, condensed about the record's
    // reference point and homogenised by a = 0.28 m (the case's convention).
    geometry::PoseCoordinates q;
    q.configuration = geometry::Configuration::I;
    for (std::size_t i = 0; i < 3; ++i) q.q[i] = r["q"][i].get<double>();
    const auto state = geometry::inverse_kinematics(c.mechanism, q);
    const auto& rp = r["convention"]["reference_point_m"];
    analytic::StiffnessMatrix about;  // physical, about the record's point (homogenised below by hand)
    about.reference_point_m = {rp[0].get<double>(), rp[1].get<double>(), rp[2].get<double>()};
    Vector6 h;
    h << 1, 1, 1, 1 / 0.28, 1 / 0.28, 1 / 0.28;
    std::array<Vector6, 3> levels;
    for (std::size_t l = 0; l < 3; ++l) {
      casefile::FeSpec fe = c.fe;
      fe.discretisation = casefile::FeDiscretisation::solid_reduced;
      fe.solid.element_size_m = sizes_m[l];
      const auto ev = pipeline::evaluate_fe(c, fe, state, about);
      const Matrix6 k = h.asDiagonal() * ev->condensation.stiffness * h.asDiagonal();
      levels[l] = test::ascending_eigenvalues(k);
      for (int i = 0; i < 6; ++i) {
        const double recorded = b["eigenvalues"][l][static_cast<std::size_t>(i)].get<double>();
        EXPECT_NEAR(recorded / levels[l][i], 1.0, 1e-9) << key << " level " << l << " lambda" << i + 1;
      }
    }
    // The finest level is the reduced solid leg the same record holds.
    const Vector6 reduced = test::ascending_eigenvalues(test::matrix_of(r["models"]["fe_solid_reduced"]["k"]));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(levels[2][i] / reduced[i], 1.0, 1e-9) << key;

    for (std::size_t i = 0; i < 6; ++i) {
      const auto e = fem::richardson(levels[0][static_cast<Eigen::Index>(i)], levels[1][static_cast<Eigen::Index>(i)],
                                     levels[2][static_cast<Eigen::Index>(i)], 1.4);
      const auto& order = b["eigenvalue_orders"][i];
      ASSERT_EQ(order.is_null(), !e.monotone) << key << " lambda" << i + 1;
      if (!e.monotone) continue;
      EXPECT_NEAR(order.get<double>(), e.order, 1e-6 * std::max(1.0, std::abs(e.order))) << key;
      if (!b["eigenvalue_extrapolated"][i].get<bool>()) continue;
      ++extrapolated;
      order_max = std::max(order_max, e.order);
      const double star = b["extrapolated_eigenvalues"][i].get<double>();
      EXPECT_NEAR(star / e.extrapolated, 1.0, 1e-8) << key << " lambda" << i + 1;
      EXPECT_LE(star, levels[2][static_cast<Eigen::Index>(i)]) << key << " lambda" << i + 1 << ": above the finest";
    }
    EXPECT_GT(b["significant_entries"].get<int>(), 0);
  }
  EXPECT_GT(extrapolated, 0U) << "no eigenvalue in the asymptotic band at any pose";

  // The report summarises the records.
  batch::ReportInput in = test::report_input(dir);
  const auto data = batch::report_data(in);
  const auto& x = data["sets"][0]["extrapolation"];
  EXPECT_EQ(x["poses"].get<int>(), 4);
  std::size_t summarised = 0;
  double summarised_order_max = 0.0;
  for (const auto& e : x["eigenvalues"]) {
    summarised += e["extrapolated"].get<std::size_t>();
    if (e.contains("order_max")) summarised_order_max = std::max(summarised_order_max, e["order_max"].get<double>());
  }
  EXPECT_EQ(summarised, extrapolated);
  EXPECT_NEAR(summarised_order_max, order_max, 1e-6 * order_max);

  // A damaged block is refused when the record is read.
  const auto& [key, good] = *records.begin();
  batch::RecordExpectation expect{key,
                                  good["case_hash"].get<std::string>(),
                                  {"fe_beam", "fe_solid_reduced", "fe_solid_reduced_extrapolated"},
                                  {},
                                  {}};
  EXPECT_EQ(batch::record_defect(good, expect), "");
  auto bad = good;
  bad["models"]["fe_solid_reduced_extrapolated"]["richardson"]["eigenvalue_orders"][0] = "fast";
  EXPECT_NE(batch::record_defect(bad, expect).find("eigenvalue_orders[0]"), std::string::npos);
  bad = good;
  bad["models"]["fe_solid_reduced_extrapolated"].erase("richardson");
  EXPECT_NE(batch::record_defect(bad, expect).find("no \"richardson\""), std::string::npos);
}

TEST(BatchExtrapolated, ALevelTheLinksCannotBeMeshedAtIsRefusedBeforeAnyPose) {
  // 3 mm x 1.7^2 = 8.67 mm, far above the tube's 1.5 mm wall: the coarsest level cannot be meshed.
  const auto c = casefile::parse_case(test::config1_with_study(std::string(kStudy).replace(
                                          kStudy.find("extrapolation_ratio = 1.4"), 25, "extrapolation_ratio = 1.7")),
                                      "coarse.toml");
  try {
    batch::StudyEvaluator evaluator(c);
    FAIL() << "a level that cannot be meshed was accepted";
  } catch (const casefile::CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("coarse.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("element size 8.67 mm (level 1 of 3"), std::string::npos) << m;
    EXPECT_NE(m.find("extrapolation_ratio = 1.7"), std::string::npos) << m;
  }
}

TEST(BatchExtrapolated, AHex20LegIsRefusedBeforeAnyPose) {
  const auto c = casefile::parse_case(
      test::config1_with_study(std::string(kStudy).replace(kStudy.find("\"tet10\""), 7, "\"hex20\"")), "hex20.toml");
  try {
    batch::StudyEvaluator evaluator(c);
    FAIL() << "a hex20 leg was accepted";
  } catch (const casefile::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("hex20.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("solid_element = \"hex20\""), std::string::npos) << e.what();
  }
}

}  // namespace
