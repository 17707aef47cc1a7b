// The expected agreements of FE and analytic models (issue 5), through the same pipeline
// that `pkmfem compare` runs: case file -> pose -> analytic model and FE model -> one convention.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/stiffness_model.hpp"
#include "cases/case_file.hpp"
#include "cases/leg_evaluation.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/workspace.hpp"
#include "postproc/stiffness_comparison.hpp"

namespace pkm {
namespace {

cases::CaseFile shipped(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return cases::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + name, overrides);
}

// FE (Euler-Bernoulli, springs along the link) and the consistent analytic model in the
// case's convention, compared entry by entry.
postproc::StiffnessComparison compare_consistent(const cases::CaseFile& c, const geometry::LegState& st) {
  analytic::ModelOptions o = c.analytic;
  o.model = analytic::ModelKind::consistent;
  o.section = analytic::LinkSection::exact_tube;  // the FE tube
  o.actuation_combination = analytic::ActuationCombination::series;
  o.drive_compliance_sign = analytic::DriveComplianceSign::signed_projection;
  o.actuation_row_scaling = analytic::ActuationRowScaling::inverse_projection;
  const auto an = analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m), st);
  cases::FeSpec fe = c.fe;
  fe.beam_theory = fem::BeamTheory::EulerBernoulli;
  fe.joint_springs = mesh::JointSpringDirections::along_link;
  const auto r = cases::evaluate_fe(c, fe, st, an.stiffness.reference_point_m);
  const auto k = analytic::homogenise(r->condensation.stiffness, an.stiffness.homogenisation,
                                      an.stiffness.characteristic_length_m);
  postproc::ComparisonOptions co;
  co.relative_tolerance = 1e-6;
  co.significance = 1e-6;
  return postproc::compare_stiffness(k, an.stiffness.k, co);
}

void expect_agreement(const postproc::StiffnessComparison& cmp, const std::string& where) {
  EXPECT_TRUE(cmp.all_agree()) << where << ": " << cmp.disagreeing_entries << " entries differ, largest "
                               << cmp.max_relative_difference;
  EXPECT_LT(cmp.max_relative_difference, 1e-6) << where;
  EXPECT_GT(cmp.significant_entries, 6) << where;
  EXPECT_GT(cmp.fe_min_eigenvalue, 0.0) << where;  // positive definite
  // K = C^-1 of a compliance whose condition number reaches ~1e5 here: round-off asymmetry
  // of ~1e-11 is expected; 1e-9 is three decades below the 1e-6 agreement asked for.
  EXPECT_LT(cmp.fe_symmetry_error, 1e-9) << where;
}

TEST(FeVsAnalytic, EulerBernoulliBeamModelIsTheConsistentModelAtBothHomes) {
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    for (const char* ref : {"origin", "platform_centre", "end_link_tip"}) {
      const auto c = shipped(name, {std::string("analytic.reference_point=\"") + ref + "\""});
      const auto st = geometry::inverse_kinematics(c.mechanism, cases::resolve_pose(c));
      expect_agreement(compare_consistent(c, st), std::string(name) + " about " + ref);
    }
  }
}

TEST(FeVsAnalytic, EulerBernoulliBeamModelIsTheConsistentModelAtRandomFeasiblePoses) {
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    const auto c = shipped(name);
    geometry::WorkspaceOptions w;
    w.configuration = c.pose.configuration;
    w.samples = 200000;
    w.seed = 17;
    w.box = geometry::default_workspace_box(c.mechanism, w.configuration);
    const auto ws = geometry::sample_workspace(c.mechanism, w);
    ASSERT_GE(ws.points.size(), 20U);
    for (std::size_t i = 0; i < 20; ++i) {
      const auto st = geometry::inverse_kinematics(c.mechanism, {c.pose.configuration, ws.points[i * (ws.points.size() / 20)].q});
      expect_agreement(compare_consistent(c, st), std::string(name) + " random pose " + std::to_string(i));
    }
  }
}

}  // namespace
}  // namespace pkm
