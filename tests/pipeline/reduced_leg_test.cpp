// The solid leg with its links as superelements (mesh/leg_reduced_model.hpp) against the
// monolithic solid leg built from the same link meshes moved rigidly into the pose
// (mesh/leg_solid_model.hpp): static condensation is exact, so the two 6x6 stiffnesses agree
// to the rounding of the monolithic solve (see the bounds below), at the two homes and at
// random feasible poses of both configurations, for rigid and distributing face couplings;
// and the link body condensed on its own is the monolithic cantilever of the same body; and the
// rounding floor of that comparison, the monolithic leg against itself turned rigidly.
// Slow: 38 monolithic solid solves.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <map>

#include "analytic/stiffness_model.hpp"
#include "casefile/case_file.hpp"
#include "fem/error.hpp"
#include "fem/static_analysis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/workspace.hpp"
#include "mesh/leg_reduced_model.hpp"
#include "mesh/leg_solid_model.hpp"
#include "mesh/link_body.hpp"
#include "mesh/reduced_leg_expansion.hpp"
#include "mesh/tube_mesher.hpp"
#include "pipeline/assumption_chain.hpp"
#include "pipeline/leg_evaluation.hpp"
#include "pipeline/superelement_store.hpp"
#include "postproc/comparison_report.hpp"
#include "tests/support/temp_folder.hpp"
#include "tests/support/turned_leg.hpp"

namespace pkm {
namespace {

using core::Matrix6;

casefile::CaseFile shipped(const char* name) {
  return casefile::load_case(std::string(PKM_SOURCE_DIR) + "/cases/" + name);
}

Matrix6 stiffness(const mesh::LegFeModel& leg) {
  fem::StaticAnalysis a(leg.model);
  return a.condense(leg.reference_node).stiffness;
}

/// Largest |difference| over the entries above 1e-6 of the largest entry of their unit
/// block (force/translation, coupling, moment/rotation), relative to that entry.
double max_significant_difference(const Matrix6& a, const Matrix6& b) {
  double worst = 0.0;
  for (int bi = 0; bi < 2; ++bi)
    for (int bj = 0; bj < 2; ++bj) {
      const auto block = b.block<3, 3>(3 * bi, 3 * bj);
      const double scale = block.cwiseAbs().maxCoeff();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double v = b(3 * bi + i, 3 * bj + j);
          if (std::abs(v) < 1e-6 * scale) continue;
          worst = std::max(worst, std::abs(a(3 * bi + i, 3 * bj + j) - v) / std::abs(v));
        }
    }
  return worst;
}

std::vector<geometry::LegState> poses(const casefile::CaseFile& c, std::size_t random_count) {
  std::vector<geometry::LegState> out{geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c))};
  geometry::WorkspaceOptions w;
  w.configuration = c.pose.configuration;
  w.samples = 20000;
  w.seed = 29;
  w.box = geometry::default_workspace_box(c.mechanism, w.configuration);
  const auto ws = geometry::sample_workspace(c.mechanism, w);
  EXPECT_GE(ws.points.size(), random_count);
  for (std::size_t i = 0; i < random_count && i < ws.points.size(); ++i) {
    out.push_back(geometry::inverse_kinematics(
        c.mechanism, {c.pose.configuration, ws.points[i * (ws.points.size() / random_count)].q}));
  }
  return out;
}

/// Largest difference of the compliances C = K^-1, each entry scaled by sqrt(C_ii C_jj): what
/// the FE solves compute directly (displacements under unit loads), free of the cancellation
/// that small entries of K suffer when C is inverted.
double max_scaled_compliance_difference(const Matrix6& a, const Matrix6& b) {
  const Matrix6 ca = a.inverse(), cb = b.inverse();
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(ca(i, j) - cb(i, j)) / std::sqrt(cb(i, i) * cb(j, j)));
  return worst;
}

double condition_number(const Matrix6& k) {
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(0.5 * (k + k.transpose()));
  return es.eigenvalues()[5] / es.eigenvalues()[0];
}

// The case's solid options at tet10 4 mm with `faces`, the reference point off every symmetry.
mesh::LegSolidOptions coarse_solid_options(const casefile::CaseFile& c, mesh::FaceCoupling faces) {
  mesh::LegSolidOptions o = c.fe.solid;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = 4e-3;
  o.coupling = faces;
  o.reference_point_m = Eigen::Vector3d(0.01, -0.02, 0.03);
  return o;
}

class ReducedLeg : public ::testing::TestWithParam<mesh::FaceCoupling> {};

// Static condensation is exact (the link body alone agrees with its monolithic cantilever to
// 1e-14, below), so the two legs differ only by the rounding of the monolithic leg's solve,
// which is ill-conditioned: bending of 0.3 m tubes resolved by 4 mm tetrahedra beside
// 1e11 N/m drive springs, and some configuration-III poses near a singularity (a weakest
// stiffness of 0.03 N/m). The scaled compliance difference is bounded by 1e-13 cond(K)
// (about 1000 eps cond(K); measured 1e-15 to 6e-14 cond(K)); the significant entries of K by
// 1e-6 where cond(K) < 1e7. A pose whose monolithic solve CHOLMOD refuses as singular is
// skipped and counted.
TEST_P(ReducedLeg, EqualsTheMonolithicSolidLegAtHomesAndRandomPoses) {
  const auto tmp = pkm::testing::fresh_temp_path("reduced-leg");
  mesh::SuperelementCache cache(tmp.string(), &std::cerr);
  double worst_k = 0.0, worst_c = 0.0;
  int well_conditioned = 0, singular = 0;
  std::map<std::string, int> random_solved;
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    const auto c = shipped(name);
    const auto props = pipeline::fe_properties(c);
    const mesh::LegSolidOptions o = coarse_solid_options(c, GetParam());
    const auto states = poses(c, GetParam() == mesh::FaceCoupling::rigid ? 6 : 2);
    for (std::size_t p = 0; p < states.size(); ++p) {
      Matrix6 mono;
      try {
        mono = stiffness(mesh::build_leg_solid_model(states[p], props, o));
      } catch (const fem::SolverError& e) {
        ++singular;
        std::cout << name << " pose " << p << ": monolithic solve refused: " << e.what() << "\n";
        continue;
      }
      if (p > 0) ++random_solved[name];
      const auto reduced_leg = mesh::build_leg_reduced_model(states[p], props, o, cache);
      EXPECT_EQ(reduced_leg.model.superelements().size(), 3U);
      const Matrix6 reduced = stiffness(reduced_leg);
      const double dk = max_significant_difference(reduced, mono);
      const double dc = max_scaled_compliance_difference(reduced, mono);
      const double kappa = condition_number(mono);
      std::cout << name << " pose " << p << ": condition number " << kappa << ", K " << dk << ", scaled C " << dc
                << "\n";
      EXPECT_LT(dc, 1e-13 * kappa) << name << " pose " << p;
      worst_c = std::max(worst_c, dc / kappa);
      if (kappa < 1e7) {
        ++well_conditioned;
        worst_k = std::max(worst_k, dk);
        EXPECT_LT(dk, 1e-6) << name << " pose " << p;
      }
    }
  }
  for (const char* name : {"config1_home.toml", "config3_home.toml"})
    EXPECT_GE(random_solved[name], GetParam() == mesh::FaceCoupling::rigid ? 5 : 2) << name;
  EXPECT_LE(singular, 1);
  // Three bodies (280, 260 and 357 mm links) serve both configurations.
  EXPECT_EQ(cache.stats().built, 3);
  std::cout << "reduced vs monolithic solid leg (" << mesh::to_string(GetParam()) << " faces), " << well_conditioned
            << " poses with cond(K) < 1e7, " << singular << " refused as singular: largest significant K difference "
            << worst_k << " (cond < 1e7), largest scaled compliance difference / cond(K) " << worst_c << "\n";
  std::filesystem::remove_all(tmp);
}

INSTANTIATE_TEST_SUITE_P(Couplings, ReducedLeg,
                         ::testing::Values(mesh::FaceCoupling::rigid, mesh::FaceCoupling::distributing),
                         [](const ::testing::TestParamInfo<mesh::FaceCoupling>& p) {
                           return std::string(mesh::to_string(p.param));
                         });

// The rounding floor of the comparison. The monolithic solid leg and the same leg turned
// rigidly (tests/support/turned_leg.hpp: every node, axis and frame; K turned back) are one
// physical problem: in exact arithmetic the two K are equal. In double precision their element
// matrices, placements and solves round differently, and their difference (the larger over two
// turns) is what a comparison of two formations of the same leg can resolve. The reduced leg's
// difference from the monolithic one is of that size: it carries the monolithic leg's rounding
// and its own, two independent roundings of like size, so it stays within 4 floors (measured
// at most 2.6 floors with one turn); an error of the condensation or the placement would stand
// above it. Tet10 4 mm, rigid faces, the homes and two random poses of each configuration.
TEST(ReducedLegFloor, TheReducedLegDiffersFromTheMonolithicLegAsTheMonolithicLegDiffersFromItselfTurned) {
  mesh::SuperelementCache cache;
  const std::array<Eigen::Matrix3d, 2> turns{
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix(),
      Eigen::AngleAxisd(-1.9, Eigen::Vector3d(-2.0, 0.5, 1.0).normalized()).toRotationMatrix()};
  double worst_ratio = 0.0, home_floor = 0.0;
  for (const char* name : {"config1_home.toml", "config3_home.toml"}) {
    const auto c = shipped(name);
    const auto props = pipeline::fe_properties(c);
    const mesh::LegSolidOptions o = coarse_solid_options(c, mesh::FaceCoupling::rigid);
    const auto states = poses(c, 2);
    for (std::size_t p = 0; p < states.size(); ++p) {
      const Matrix6 mono = stiffness(mesh::build_leg_solid_model(states[p], props, o));
      double floor_k = 0.0, floor_c = 0.0;
      for (const Eigen::Matrix3d& q : turns) {
        mesh::LegSolidOptions ot = o;
        ot.reference_point_m = q * o.reference_point_m;
        const Matrix6 back = pkm::testing::turned_back(
            stiffness(mesh::build_leg_solid_model(pkm::testing::turned_leg_state(states[p], q), props, ot)), q);
        floor_k = std::max(floor_k, max_significant_difference(back, mono));
        floor_c = std::max(floor_c, max_scaled_compliance_difference(back, mono));
      }
      const Matrix6 reduced = stiffness(mesh::build_leg_reduced_model(states[p], props, o, cache));
      const double dk = max_significant_difference(reduced, mono);
      const double dc = max_scaled_compliance_difference(reduced, mono);
      std::cout << name << " pose " << p << ": cond(K) " << condition_number(mono)
                << "; the monolithic leg against itself turned: K " << floor_k << ", scaled C " << floor_c
                << "; the reduced leg against the monolithic: K " << dk << ", scaled C " << dc << "\n";
      EXPECT_GT(floor_k, 0.0) << name << " pose " << p;  // the turned leg does round differently
      EXPECT_LE(dk, 4.0 * floor_k) << name << " pose " << p;
      EXPECT_LE(dc, 4.0 * floor_c) << name << " pose " << p;
      worst_ratio = std::max({worst_ratio, dk / floor_k, dc / floor_c});
      if (p == 0) home_floor = std::max(home_floor, floor_k);
    }
  }
  // A bar of 1e-9 on the leg would lie below the floor itself, already at the homes.
  std::cout << "largest (reduced vs monolithic) / (monolithic vs itself turned): " << worst_ratio
            << "; the floor of the significant K entries at the homes: " << home_floor << "\n";
}

TEST(ReducedLegRecovery, RecoveredSolidEqualsTheMonolithicSolidLegNodeByNode) {
  // Configuration-I home, tet10 4 mm, rigid faces: the six unit wrenches on both legs; the
  // reduced leg expanded to its solids (mesh/reduced_leg_expansion.hpp) has, at every node of
  // the monolithic leg, the same displacement to the monolithic solve's rounding (1e-7 of the
  // largest displacement of the load case), and every solid of it.
  const auto c = shipped("config1_home.toml");
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  const auto props = pipeline::fe_properties(c);
  mesh::LegSolidOptions o = c.fe.solid;
  o.element_size_m = 4e-3;
  mesh::SuperelementCache cache;
  std::vector<fem::LoadCase> cases;
  for (int j = 0; j < 6; ++j) {
    core::Vector6 w = core::Vector6::Zero();
    w[j] = 1.0;
    cases.push_back({"unit", {{0, w}}});  // node 0 is the reference node of both legs
  }
  const auto mono = mesh::build_leg_solid_model(st, props, o);
  fem::StaticAnalysis am(mono.model);
  const auto um = am.solve(cases);
  const auto reduced = mesh::build_leg_reduced_model(st, props, o, cache);
  fem::StaticAnalysis ar(reduced.model);
  const auto ur = ar.solve(cases);
  const auto drawn = mesh::expand_reduced_leg(reduced, ar.dofs(), ur.displacements);
  EXPECT_EQ(drawn.leg.model.solids().size(), mono.model.solids().size());
  EXPECT_EQ(drawn.leg.solid_part.size(), drawn.leg.model.solids().size());
  // Nodes by position (1e-9 m cells): every monolithic node has its twin in the drawing.
  std::map<std::array<long long, 3>, fem::NodeId> at;
  auto cell = [](const fem::Vec3& p) {
    return std::array<long long, 3>{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
  };
  for (std::size_t n = 0; n < drawn.leg.model.num_nodes(); ++n)
    at[cell(drawn.leg.model.nodes()[n].position)] = static_cast<fem::NodeId>(n);
  const fem::DofMap dd(drawn.leg.model);
  double worst = 0.0;
  std::size_t matched = 0;
  for (Eigen::Index lc = 0; lc < 6; ++lc) {
    const double scale = um.displacements.col(lc).cwiseAbs().maxCoeff();
    for (std::size_t n = 0; n < mono.model.num_nodes(); ++n) {
      if (mono.model.nodes()[n].num_dofs != 3) continue;  // the tube nodes (joint node pairs coincide)
      const auto it = at.find(cell(mono.model.nodes()[n].position));
      if (it == at.end()) continue;
      if (lc == 0) ++matched;
      const auto node = static_cast<fem::NodeId>(n);
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(drawn.displacements(dd.dof(it->second, k), lc) -
                                         um.displacements(am.dofs().dof(node, k), lc)) /
                                    scale);
      }
    }
  }
  std::size_t tube_nodes = 0;
  for (const auto& n : mono.model.nodes()) tube_nodes += n.num_dofs == 3 ? 1 : 0;
  EXPECT_EQ(matched, tube_nodes);
  std::cout << "recovered solid vs monolithic: " << matched << " tube nodes of " << mono.model.num_nodes()
            << " matched, largest difference " << worst << " of the largest displacement\n";
  EXPECT_LT(worst, 1e-7);
}

TEST(LinkSuperelement, TubeCantileverCondensedToItsTipIsBeamTheory) {
  // The 280 mm tube, tet10 2 mm, root face clamped, tip face distributed onto a 6-DOF node:
  // condensed onto that node (a held superelement, K = C^-1) it is the tube cantilever of
  // beam theory within the element's error at this mesh (1e-3, the mesher's cantilever test).
  mesh::TubeMeshOptions t;
  t.element_size_m = 2e-3;
  const mesh::TubeMesh tube = mesh::mesh_tube(t);
  const mesh::TubeCantilever cant = mesh::make_tube_cantilever(tube, {2.03e11, 0.3});
  const std::array<fem::NodeId, 1> tip{cant.reference};
  const fem::Superelement s = fem::condense_to_superelement(cant.model, tip, "tube cantilever");
  EXPECT_FALSE(s.free);
  const Matrix6 c = Matrix6(s.stiffness).inverse();
  const auto sec = fem::BeamSection::circular_tube(0.010, 0.007, 0.3);
  const double e = 2.03e11, g = e / 2.6, l = t.length_m;
  const double bending_eb = l * l * l / (3 * e * sec.iz_m4);
  std::cout << "tube cantilever superelement: axial " << c(0, 0) * e * sec.area_m2 / l - 1 << ", bending vs EB "
            << c(1, 1) / bending_eb - 1 << ", torsion " << c(3, 3) * g * sec.torsion_constant_m4 / l - 1 << "\n";
  EXPECT_NEAR(c(0, 0) * e * sec.area_m2 / l, 1.0, 1e-3);
  EXPECT_NEAR(c(1, 1) / bending_eb, 1.0, 1e-3);
  EXPECT_NEAR(c(2, 2) / bending_eb, 1.0, 1e-3);
  EXPECT_NEAR(c(3, 3) * g * sec.torsion_constant_m4 / l, 1.0, 1e-3);
}

TEST(LinkSuperelement, FreeLinkBodyHeldAtItsRootIsTheMonolithicCantilever) {
  // The free 12-DOF link body (rigid faces) with its root DOFs removed gives the tip
  // compliance of the same body model clamped at its root node and solved whole.
  mesh::LinkBody b;
  b.element_size_m = 3e-3;
  fem::SuperelementReport rep;
  const fem::Superelement s = mesh::condense_link_body(b, &rep);
  EXPECT_TRUE(s.free);
  EXPECT_LT(rep.sixth_eigen_fraction, 1e-12);
  EXPECT_GT(rep.seventh_eigen_fraction, 1e-6);
  const Matrix6 c = Matrix6(s.stiffness.bottomRightCorner<6, 6>()).inverse();
  mesh::LinkBodyModel m = mesh::build_link_body_model(b);
  m.model.add_support(m.root, fem::kAllDofs);
  fem::StaticAnalysis a(m.model);
  const Matrix6 mono = a.condense(m.tip).compliance;
  double worst = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      worst = std::max(worst, std::abs(c(i, j) - mono(i, j)) / std::sqrt(mono(i, i) * mono(j, j)));
  std::cout << "link body: " << rep.model_dofs << " DOFs condensed in " << rep.seconds
            << " s; held-root tip compliance vs monolithic (scaled) " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

// A case whose [fe] is the reduced solid leg gains the chain's solid step, after the Timoshenko
// beam leg with all springs: its K is that leg with the links as the [fe] solids, built here;
// and with bonded joint solids too, the joint steps (which change the beam leg) are measured
// from the beam leg, not from the solid step before them.
TEST(ReducedLegChain, TheSolidStepIsTheReducedLegAndTheJointStepsAreMeasuredFromTheBeamLeg) {
  pipeline::use_superelement_folder("");  // memory only
  const auto c = casefile::load_case(
      std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml",
      {"fe.discretisation=\"solid_reduced\"", "fe.element_size_mm=2", "fe.joint_springs=\"bonded_solids\"",
       "joints.mesh.element_size_mm=3", "joints.mesh.interface_element_size_mm=1.5"});
  const auto st = geometry::inverse_kinematics(c.mechanism, casefile::resolve_pose(c));
  const auto chain = pipeline::assumption_chain(c, st);
  std::vector<std::string> labels;
  for (const auto& s : chain) labels.push_back(s.label);
  const std::vector<std::string> expected{"paper",
                                          "paper_unscaled_rows",
                                          "consistent",
                                          "fe_beam_euler_bernoulli",
                                          "fe_beam_timoshenko",
                                          "fe_beam_timoshenko_all_springs",
                                          "fe_solid_reduced_all_springs",
                                          "fe_beam_timoshenko_joint_solid_springs",
                                          "fe_beam_timoshenko_bonded_joint_solids",
                                          "consistent_joint_solids"};
  ASSERT_EQ(labels, expected);

  // The solid step: the reduced leg with springs in every coupled translation, built here,
  // homogenised by a = 0.28 m about the paper model's reference point.
  casefile::FeSpec fe = c.fe;
  fe.joint_springs = mesh::JointRepresentation::all_coupled;
  analytic::ModelOptions paper = c.analytic;
  paper.model = analytic::ModelKind::paper;
  const auto conv =
      analytic::evaluate_stiffness(analytic::resolve_constants(c.physical, paper, c.mechanism.platform_side_m), st)
          .stiffness;
  const auto ev = pipeline::evaluate_fe(c, fe, st, conv);
  Eigen::Matrix<double, 6, 1> h;
  h << 1, 1, 1, 1 / 0.28, 1 / 0.28, 1 / 0.28;
  const Matrix6 direct = h.asDiagonal() * ev->condensation.stiffness * h.asDiagonal();
  EXPECT_LT((chain[6].stiffness - direct).cwiseAbs().maxCoeff(), 1e-12 * direct.cwiseAbs().maxCoeff());
  EXPECT_EQ(chain[6].relative_to, "");
  EXPECT_EQ(chain[7].relative_to, "fe_beam_timoshenko_all_springs");

  std::vector<postproc::ChainEntry> entries;
  for (const auto& s : chain) entries.push_back({s.label, s.assumption, s.relative_to, s.stiffness});
  const auto effects = postproc::chain_effects(entries);
  ASSERT_EQ(effects.size(), chain.size() - 1);
  auto ascending = [](const Matrix6& k) {
    return Eigen::SelfAdjointEigenSolver<Matrix6>(0.5 * (k + k.transpose())).eigenvalues().eval();
  };
  const auto beam = ascending(chain[5].stiffness), solid = ascending(chain[6].stiffness),
             joint_springs = ascending(chain[7].stiffness), bonded = ascending(chain[8].stiffness);
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // The solid step from the beam leg. The tube (2 mm tets) is stiffer than the Timoshenko beam
    // (its rigid end faces, and a displacement model's discretisation only adds stiffness), by
    // less than 1 % (0.1-0.2 % converged, docs/superelements.md).
    EXPECT_NEAR(effects[5].eigenvalue_change[k], (solid[i] - beam[i]) / beam[i], 1e-12);
    EXPECT_GT(effects[5].eigenvalue_change[k], 0.0) << "lambda" << i + 1;
    EXPECT_LT(effects[5].eigenvalue_change[k], 0.01) << "lambda" << i + 1;
    // The joint-solid springs from the beam leg, the bonded solids from the step before.
    EXPECT_NEAR(effects[6].eigenvalue_change[k], (joint_springs[i] - beam[i]) / beam[i], 1e-12);
    EXPECT_NEAR(effects[7].eigenvalue_change[k], (bonded[i] - joint_springs[i]) / joint_springs[i], 1e-12);
  }
  EXPECT_TRUE(effects[5].from_previous);
  EXPECT_FALSE(effects[6].from_previous);
  EXPECT_EQ(effects[6].relative_to, "fe_beam_timoshenko_all_springs");
  EXPECT_TRUE(effects[7].from_previous);

  // A base that is not an earlier step is pkmfem's own error.
  entries[3].relative_to = "no_such_step";
  EXPECT_THROW((void)postproc::chain_effects(entries), core::Error);
}

}  // namespace
}  // namespace pkm
