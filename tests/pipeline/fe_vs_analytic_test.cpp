// The expected agreements of FE and analytic models, through the same pipeline
// that `pkmfem compare` runs: case file -> pose -> analytic model and FE model -> one convention.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/stiffness_model.hpp"
#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/workspace.hpp"
#include "mesh/joint_superelement.hpp"
#include "pipeline/assumption_chain.hpp"
#include "pipeline/joint_solids.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/pose_evaluation.hpp"
#include "postproc/stiffness_comparison.hpp"

namespace pkm {
namespace {

casefile::CaseFile shipped(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + name, overrides);
}

// FE (Euler-Bernoulli, springs along the link) and the consistent analytic model in the
// case's convention, compared entry by entry.
postproc::StiffnessComparison compare_consistent(const casefile::CaseFile& c, const geometry::LegState& st) {
  analytic::ModelOptions o = c.analytic;
  o.model = analytic::ModelKind::consistent;
  o.section = analytic::LinkSection::exact_tube;  // the FE tube
  o.actuation_combination = analytic::ActuationCombination::series;
  o.drive_compliance_sign = analytic::DriveComplianceSign::signed_projection;
  o.actuation_row_scaling = analytic::ActuationRowScaling::inverse_projection;
  const auto an =
      analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m), st);
  casefile::FeSpec fe = c.fe;
  fe.beam_theory = fem::BeamTheory::EulerBernoulli;
  fe.joint_springs = mesh::JointRepresentation::along_link;
  const auto r = pipeline::evaluate_fe(c, fe, st, an.stiffness);
  EXPECT_LT(r->condensation.symmetry_error, 1e-12);  // the compliance the six solves produce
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
  // K = C^-1: inverting a compliance of condition number kappa turns its round-off
  // asymmetry (~1e-16) into ~kappa * 1e-16 in K; allow a thousand times that.
  const double kappa = cmp.eigen.fe_values.maxCoeff() / cmp.eigen.fe_values.minCoeff();
  EXPECT_LT(cmp.fe_symmetry_error, 1e-13 * kappa) << where << " (condition number " << kappa << ")";
}

TEST(FeVsAnalytic, EulerBernoulliBeamModelIsTheConsistentModelAtBothHomes) {
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    for (const char* ref : {"origin", "platform_centre", "end_link_tip"}) {
      const auto c = shipped(name, {std::string("analytic.reference_point=\"") + ref + "\""});
      const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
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
      const auto st =
          geometry::inverse_kinematics(c.mechanism, {c.pose.configuration, ws.points[i * (ws.points.size() / 20)].q});
      expect_agreement(compare_consistent(c, st), std::string(name) + " random pose " + std::to_string(i));
    }
  }
}

TEST(FeVsAnalytic, EvaluatePoseGivesEveryFeLegInTheAnalyticModelsConvention) {
  // config1_home: homogenised by division about the case's reference point. Each FE leg's K is
  // its physical condensation homogenised here by hand; the consistent model agrees with the
  // Euler-Bernoulli leg.
  const auto c = shipped("config1_home.toml");
  const auto st = casefile::resolve_state(c);
  pipeline::PoseModels models{c.analytic, {c.fe, c.fe}};
  models.analytic.model = analytic::ModelKind::consistent;
  models.analytic.actuation_combination = analytic::ActuationCombination::series;
  models.analytic.drive_compliance_sign = analytic::DriveComplianceSign::signed_projection;
  models.analytic.actuation_row_scaling = analytic::ActuationRowScaling::inverse_projection;
  models.fe[0].beam_theory = fem::BeamTheory::EulerBernoulli;
  models.fe[0].joint_springs = mesh::JointRepresentation::along_link;
  models.fe[1].beam_theory = fem::BeamTheory::Timoshenko;
  const auto pose = pipeline::evaluate_pose(c, st, models);
  ASSERT_EQ(pose.fe.size(), 2U);
  ASSERT_EQ(pose.convention().homogenisation, analytic::Homogenisation::divide);  // by hand below
  for (const auto& ev : pose.fe) {
    EXPECT_TRUE(analytic::same_convention(ev->stiffness, pose.convention()));
    const double a = pose.convention().characteristic_length_m;
    core::Matrix6 by_hand = ev->condensation.stiffness;
    by_hand.topRightCorner<3, 3>() /= a;
    by_hand.bottomLeftCorner<3, 3>() /= a;
    by_hand.bottomRightCorner<3, 3>() /= a * a;
    EXPECT_LE((ev->stiffness.k - by_hand).cwiseAbs().maxCoeff(), 1e-15 * by_hand.cwiseAbs().maxCoeff());
  }
  postproc::ComparisonOptions co;
  co.relative_tolerance = 1e-6;
  co.significance = 1e-6;
  expect_agreement(postproc::compare_stiffness(pose.fe[0]->stiffness, pose.analytic.stiffness, co), "config1_home");
  // The FE legs cannot be compared in millimetre lengths: refused before any FE solve.
  models.analytic.units = analytic::UnitReading::millimetre_lengths;
  EXPECT_THROW((void)pipeline::evaluate_pose(c, st, models), casefile::CaseError);
}

TEST(FeVsAnalytic, TheAssumptionChainLinksThePaperModelToTheFeModelStepByStep) {
  // At the configuration-I home: the analytic end of the chain (consistent) and the FE
  // Euler-Bernoulli step are the same mechanics (1e-6); the drive mapping step is small
  // (C is ~1e-4 of the axial compliance); and the row-scaling step divides each limb's
  // actuation part by 1/(k.s1)^2, checked on K33 against the paper model's own per-limb
  // springs (K33 = sum_i Ka_i (k_i.z)^2 / (k_i.s1_i)^2 + constraint terms without z).
  const auto c = shipped("config1_home.toml");
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  const auto chain = pipeline::assumption_chain(c, st);
  ASSERT_EQ(chain.size(), 6U);
  EXPECT_EQ(chain[0].label, "paper");
  EXPECT_EQ(chain[3].label, "fe_beam_euler_bernoulli");
  const auto same = postproc::compare_stiffness(chain[3].stiffness, chain[2].stiffness);
  EXPECT_TRUE(same.all_agree()) << same.max_relative_difference;
  postproc::ComparisonOptions loose;
  loose.relative_tolerance = 1e-3;
  EXPECT_TRUE(postproc::compare_stiffness(chain[2].stiffness, chain[1].stiffness, loose).all_agree());

  analytic::ModelOptions o = c.analytic;
  o.model = analytic::ModelKind::paper;
  const auto paper =
      analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, o, c.mechanism.platform_side_m), st);
  double scaled = 0.0, unscaled = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double kz = st.limbs[i].link_axis.z(), ks1 = paper.limbs[i].actuator_projection;
    scaled += paper.limbs[i].actuation_stiffness_n_per_m * kz * kz / (ks1 * ks1);
    unscaled += paper.limbs[i].actuation_stiffness_n_per_m * kz * kz;
  }
  EXPECT_NEAR(chain[0].stiffness(2, 2), scaled, 1e-9 * scaled);
  EXPECT_NEAR(chain[1].stiffness(2, 2), unscaled, 1e-9 * unscaled);
  EXPECT_GT(scaled / unscaled, 5.0);  // the paper's K33 is over five times the physical one
}

// The consistent model fed with joint compliances (Kc in series with the S and R joints across
// the limb plane, the R joint's tilt clamp and its force-tilt coupling) against the Euler-
// Bernoulli beam leg with joint matrices that hold exactly those terms: the same mechanics, so
// they agree to 1e-6. The matrices are made up (distinct entries, a coupling of either sign), so
// a wrong index, axis or sign in the mapping from the joint frames to s2 shows.
TEST(FeVsAnalytic, TheConsistentModelWithJointCompliancesIsTheBeamLegWithThoseJointMatrices) {
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    for (double coupling : {+4.0e5, -7.0e5}) {
      const auto c = shipped(name);
      const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
      pipeline::JointSolids j;
      j.s_matrix.diagonal() << 4.1e8, 6.3e8, 5.2e8, 0, 0, 0;
      j.r_matrix.diagonal() << 3.7e8, 2.9e8, 4.4e8, 2.5e4, 0, 1.1e3;
      j.r_matrix(1, 3) = j.r_matrix(3, 1) = coupling;  // uy-rx, N/rad
      j.s_compliance = mesh::joint_compliance(j.s_matrix, mesh::JointType::spherical);
      j.r_compliance = mesh::joint_compliance(j.r_matrix, mesh::JointType::revolute);
      const auto constants = pipeline::consistent_with_joint_solids(c, j);
      ASSERT_TRUE(constants.constraint_joints.any());
      const auto an = analytic::evaluate_stiffness(constants, st);

      mesh::LegFeProperties props = pipeline::fe_properties(c);
      props.s_joint_matrix = j.s_matrix;
      props.r_joint_matrix = j.r_matrix;
      mesh::LegBeamOptions o;
      o.theory = fem::BeamTheory::EulerBernoulli;
      o.joint_springs = mesh::JointRepresentation::bonded_solids;
      o.reference_point_m = an.stiffness.reference_point_m;
      const auto leg = mesh::build_leg_beam_model(st, props, o);
      fem::StaticAnalysis analysis(leg.model);
      const auto k = analytic::homogenise(analysis.condense(leg.reference_node).stiffness, an.stiffness.homogenisation,
                                          an.stiffness.characteristic_length_m);
      postproc::ComparisonOptions co;
      co.relative_tolerance = 1e-6;
      co.significance = 1e-6;
      expect_agreement(postproc::compare_stiffness(k, an.stiffness.k, co),
                       fmt::format("{}, coupling {:g}", name, coupling));
    }
  }
}

}  // namespace
}  // namespace pkm
