// The leg with `joint_springs = "contact_tangent_solids"` (slow: meshes two coarse joints and
// solves their contact). The case's leg is the beam leg built here from the joints' contact
// tangents computed here, with the case's [joints.contact] preload, clearance and penalty and
// its [fe] link load: every key reaches the joints; the assumption chain measures the contact
// step from the bonded joints' step.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <string>

#include "casefile/case_file.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "joints/contact_tangent.hpp"
#include "pipeline/assumption_chain.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"

namespace pkm {
namespace {

double max_relative_difference(const core::Matrix6& a, const core::Matrix6& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(ContactTangentLeg, TheCaseLegIsTheBeamLegWithTheContactTangentsAtTheCasesPreload) {
  pipeline::use_superelement_folder("");  // memory only
  const auto c = casefile::load_case(
      std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
      {"fe.joint_springs=\"contact_tangent_solids\"", "fe.joint_contact_link_load=\"tension\"",
       "joints.mesh.element_size_mm=3", "joints.mesh.interface_element_size_mm=1.5", "joints.contact.preload_n=400",
       "joints.contact.penalty_factor=50", "joints.contact.clearance_um=0.5"});
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  const core::Matrix6 from_case =
      pipeline::evaluate_fe(c, c.fe, st, analytic::StiffnessMatrix{})->condensation.stiffness;

  joints::ContactTangentOptions o;
  o.preload_n = 400.0;
  o.link = mesh::LinkLoad::tension;
  o.contact.penalty_factor = 50.0;
  o.contact.clearance_m = 0.5e-6;
  mesh::SphericalJointOptions s;
  s.mesh.element_size_m = 3e-3;
  s.mesh.interface_element_size_m = 1.5e-3;
  mesh::RevoluteJointOptions r;
  r.mesh = s.mesh;
  mesh::LegFeProperties props = pipeline::fe_properties(c);
  props.poisson_ratio = c.fe.poisson_ratio;
  props.s_joint_matrix =
      joints::joint_contact_tangent(mesh::mesh_spherical_joint(s), mesh::JointType::spherical, o).stiffness;
  props.r_joint_matrix =
      joints::joint_contact_tangent(mesh::mesh_revolute_joint(r), mesh::JointType::revolute, o).stiffness;
  mesh::LegBeamOptions bo = pipeline::beam_options(c.fe, Eigen::Vector3d::Zero());
  const mesh::LegFeModel leg = mesh::build_leg_beam_model(st, props, bo);
  EXPECT_EQ(leg.joints, mesh::JointRepresentation::contact_tangent_solids);
  fem::AnalysisOptions simplicial;  // the factorization evaluate_fe uses for a beam leg
  simplicial.solver.backend = fem::SolverBackend::CholmodSimplicial;
  const core::Matrix6 direct = fem::StaticAnalysis(leg.model, simplicial).condense(leg.reference_node).stiffness;
  const double diff = max_relative_difference(from_case, direct);
  std::printf("case leg against the leg built here: %.3e\n", diff);
  EXPECT_LT(diff, 1e-12);

  // The chain: the contact step measured from the bonded joints' step.
  const auto chain = pipeline::assumption_chain(c, st);
  ASSERT_GE(chain.size(), 3u);
  const pipeline::ChainStep& fe_contact = chain[chain.size() - 2];
  EXPECT_EQ(fe_contact.label, "fe_beam_timoshenko_contact_joint_solids");
  EXPECT_EQ(fe_contact.relative_to, "fe_beam_timoshenko_bonded_joint_solids");
  EXPECT_EQ(chain.back().label, "consistent_contact_joint_solids");
  const Eigen::SelfAdjointEigenSolver<core::Matrix6> bonded(
      [&] {
        for (const auto& step : chain)
          if (step.label == fe_contact.relative_to) return core::Matrix6(step.stiffness);
        return core::Matrix6(core::Matrix6::Zero());
      }(),
      Eigen::EigenvaluesOnly);
  const Eigen::SelfAdjointEigenSolver<core::Matrix6> contact(fe_contact.stiffness, Eigen::EigenvaluesOnly);
  const Eigen::SelfAdjointEigenSolver<core::Matrix6> fed(chain.back().stiffness, Eigen::EigenvaluesOnly);
  for (int i = 0; i < 6; ++i) {
    std::printf("lambda%d: bonded %.6e, contact %.6e (%+.3f %%), consistent fed the tangents %.6e (%+.3f %%)\n", i + 1,
                bonded.eigenvalues()(i), contact.eigenvalues()(i),
                100.0 * (contact.eigenvalues()(i) / bonded.eigenvalues()(i) - 1.0), fed.eigenvalues()(i),
                100.0 * (fed.eigenvalues()(i) / contact.eigenvalues()(i) - 1.0));
  }
  EXPECT_GT(bonded.eigenvalues()(0), 0.0);
}

}  // namespace
}  // namespace pkm
