// Static condensation onto boundary nodes (fem/superelement.hpp) against closed forms and
// independent solves: a Timoshenko beam chain condensed to its ends is the cantilever of beam
// theory; a free body has six rigid modes; condensing twice equals condensing once; a placed,
// rotated superelement solves like the monolithic model; the interior recovered from the
// boundary equals the monolithic solution; a solid block condensed onto 3-DOF nodes (3-2-1
// anchor) reproduces a linear field; the file format round-trips and refuses damage.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <numbers>

#include "fem/element_loop.hpp"
#include "fem/static_analysis.hpp"
#include "fem/superelement.hpp"
#include "fem/superelement_file.hpp"
#include "solid_patch.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

using test::steel;

constexpr double kLength = 0.28;

/// A straight chain of `n` Timoshenko beams of the 10/7 mm tube along `axis` from `start`,
/// with its n + 1 nodes.
struct Chain {
  Model model;
  std::vector<NodeId> nodes;
};
Chain beam_chain(int n, const Vec3& start = Vec3::Zero(), const Vec3& axis = Vec3::UnitX(),
                 const Vec3& orientation = Vec3::UnitZ()) {
  Chain c;
  const auto section = BeamSection::circular_tube(0.010, 0.007, 0.3);
  for (int i = 0; i <= n; ++i) c.nodes.push_back(c.model.add_node(start + axis * (kLength * i / n)));
  for (int i = 0; i < n; ++i)
    c.model.add_beam(c.nodes[static_cast<std::size_t>(i)], c.nodes[static_cast<std::size_t>(i + 1)], section, steel(),
                     orientation, BeamTheory::Timoshenko);
  return c;
}

/// The 6x6 tip compliance of a model whose node `root` is clamped, loaded at `tip`.
Matrix6 tip_compliance(Model m, NodeId root, NodeId tip) {
  m.add_support(root, kAllDofs);
  StaticAnalysis a(m);
  return a.condense(tip).compliance;
}

std::shared_ptr<const Superelement> condensed(const Model& m, std::vector<NodeId> boundary, const char* name) {
  return std::make_shared<const Superelement>(condense_to_superelement(m, boundary, name));
}

TEST(Superelement, BeamChainCondensedToItsEndsIsTheTimoshenkoCantilever) {
  const Chain c = beam_chain(7);
  SuperelementReport rep;
  const Superelement s =
      condense_to_superelement(c.model, std::vector<NodeId>{c.nodes.front(), c.nodes.back()}, "chain", {}, &rep);
  ASSERT_EQ(s.stiffness.rows(), 12);
  EXPECT_TRUE(s.free);
  // Clamp the root (first six boundary DOFs) and invert the tip block: the tip compliance.
  const Matrix6 ctip = Matrix6(s.stiffness.bottomRightCorner<6, 6>()).inverse();
  const auto sec = BeamSection::circular_tube(0.010, 0.007, 0.3);
  const double e = steel().youngs_modulus_pa, g = steel().shear_modulus_pa(), l = kLength;
  EXPECT_NEAR(ctip(0, 0) / (l / (e * sec.area_m2)), 1.0, 1e-10);
  EXPECT_NEAR(ctip(1, 1) / (l * l * l / (3 * e * sec.iz_m4) + l / (g * sec.shear_area_y_m2)), 1.0, 1e-10);
  EXPECT_NEAR(ctip(3, 3) / (l / (g * sec.torsion_constant_m4)), 1.0, 1e-10);
  EXPECT_NEAR(ctip(5, 1) / (l * l / (2 * e * sec.iz_m4)), 1.0, 1e-10);
  std::cout << "chain superelement: 6th/7th eigenvalue fractions " << rep.sixth_eigen_fraction << " "
            << rep.seventh_eigen_fraction << ", asymmetry " << rep.asymmetry << "\n";
}

TEST(Superelement, FreeBodyHasExactlySixRigidModes) {
  const Chain c = beam_chain(4, Vec3(0.1, -0.2, 0.3), Vec3(1, 2, 2).normalized(), Vec3(0, 1, -1));
  SuperelementReport rep;
  const Superelement s =
      condense_to_superelement(c.model, std::vector<NodeId>{c.nodes[0], c.nodes[2], c.nodes[4]}, "chain", {}, &rep);
  EXPECT_LT(rep.sixth_eigen_fraction, 1e-12);
  EXPECT_GT(rep.seventh_eigen_fraction, 1e-7);
  // K times every rigid motion vanishes (to rounding relative to ||K||).
  const Eigen::MatrixXd r = rigid_modes(s.boundary_positions, s.boundary_num_dofs, Vec3(0.5, 0.1, -0.4));
  EXPECT_LT((s.stiffness * r).cwiseAbs().maxCoeff(), 1e-9 * s.stiffness.cwiseAbs().maxCoeff());
  // A grounded sub-model is not free: the check of six rigid modes does not apply.
  Chain g = beam_chain(4);
  g.model.add_support(g.nodes[0], kAllDofs);
  const Superelement held = condense_to_superelement(g.model, std::vector<NodeId>{g.nodes[4]}, "held");
  EXPECT_FALSE(held.free);
  EXPECT_NEAR((Matrix6(held.stiffness).inverse() - tip_compliance(g.model, g.nodes[0], g.nodes[4])).norm() /
                  tip_compliance(g.model, g.nodes[0], g.nodes[4]).norm(),
              0.0, 1e-12);
}

TEST(Superelement, ASeventhRigidModeIsRefused) {
  // Two beams joined by a revolute joint about z: a mechanism, seven zero eigenvalues.
  Model m;
  const auto sec = BeamSection::circular_tube(0.010, 0.007, 0.3);
  const NodeId a = m.add_node({0, 0, 0}), b = m.add_node({0.1, 0, 0}), b2 = m.add_node({0.1, 0, 0}),
               c = m.add_node({0.2, 0, 0});
  m.add_beam(a, b, sec, steel(), Vec3::UnitZ());
  m.add_beam(b2, c, sec, steel(), Vec3::UnitZ());
  Mat3 frame;
  frame << 0, 1, 0, 0, 0, 1, 1, 0, 0;  // local x (the free rotation) = global z
  m.add_joint(b, b2, frame, JointKind::Revolute);
  // The body's compliance with a held is singular along the free rotation: refused before
  // or at the rigid-mode check, never a superelement with seven zero modes.
  EXPECT_THROW((void)condense_to_superelement(m, std::vector<NodeId>{a, c}, "hinged"), FemError);
}

TEST(Superelement, CondensingTwiceEqualsCondensingOnce) {
  const Chain c = beam_chain(6);
  // Once: the chain onto its ends. Twice: the chain onto {root, middle, tip}, that
  // superelement placed in a model, condensed onto {root, tip}.
  const Superelement once = condense_to_superelement(c.model, std::vector<NodeId>{c.nodes[0], c.nodes[6]}, "once");
  auto inner = condensed(c.model, {c.nodes[0], c.nodes[3], c.nodes[6]}, "inner");
  Model outer;
  const NodeId r = outer.add_node(c.model.node(c.nodes[0]).position);
  const NodeId mid = outer.add_node(c.model.node(c.nodes[3]).position);
  const NodeId t = outer.add_node(c.model.node(c.nodes[6]).position);
  outer.add_superelement(inner, std::vector<NodeId>{r, mid, t}, Mat3::Identity());
  const Superelement twice = condense_to_superelement(outer, std::vector<NodeId>{r, t}, "twice");
  EXPECT_LT((twice.stiffness - once.stiffness).norm() / once.stiffness.norm(), 1e-11);
}

TEST(Superelement, PlacedAndRotatedSuperelementSolvesLikeTheMonolithicModel) {
  // Body frame: the chain along x from the origin. Placed: rotated and moved, clamped at the
  // root, loaded at the tip by every unit wrench; the monolithic chain built in place.
  const Chain body = beam_chain(5);
  auto s = condensed(body.model, {body.nodes.front(), body.nodes.back()}, "chain");
  const Mat3 q = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vec3 shift(0.3, -0.1, 0.2);
  Model placed;
  const NodeId a = placed.add_node(shift);
  const NodeId b = placed.add_node(shift + q * Vec3(kLength, 0, 0));
  placed.add_superelement(s, std::vector<NodeId>{a, b}, q);
  const Chain mono = beam_chain(5, shift, q * Vec3::UnitX(), q * Vec3::UnitZ());
  const Matrix6 c_reduced = tip_compliance(placed, a, b);
  const Matrix6 c_mono = tip_compliance(mono.model, mono.nodes.front(), mono.nodes.back());
  EXPECT_LT((c_reduced - c_mono).norm() / c_mono.norm(), 1e-11);
}

TEST(Superelement, PlacementThatIsNotRigidIsRefused) {
  const Chain body = beam_chain(2);
  auto s = condensed(body.model, {body.nodes.front(), body.nodes.back()}, "chain");
  Model m;
  const NodeId a = m.add_node(Vec3::Zero());
  const NodeId b = m.add_node(Vec3(kLength * 1.001, 0, 0));  // 0.28 mm too long
  EXPECT_THROW(m.add_superelement(s, std::vector<NodeId>{a, b}, Mat3::Identity()), InputError);
  const NodeId c = m.add_node(Vec3(kLength, 0, 0), 3);  // wrong DOF count
  EXPECT_THROW(m.add_superelement(s, std::vector<NodeId>{a, c}, Mat3::Identity()), InputError);
  Mat3 mirror = Mat3::Identity();
  mirror(2, 2) = -1;
  const NodeId d = m.add_node(Vec3(kLength, 0, 0));
  EXPECT_THROW(m.add_superelement(s, std::vector<NodeId>{a, d}, mirror), InputError);
}

TEST(Superelement, RecoveredInteriorEqualsTheMonolithicSolution) {
  // Chain condensed to its ends; the ends' displacements of a clamped-root tip-loaded
  // monolithic solve give back every interior node's displacement.
  const Chain c = beam_chain(6);
  const Superelement s = condense_to_superelement(c.model, std::vector<NodeId>{c.nodes.front(), c.nodes.back()}, "c");
  Model m = c.model;
  m.add_support(c.nodes.front(), kAllDofs);
  StaticAnalysis a(m);
  std::vector<LoadCase> cases{{"mixed", {{c.nodes.back(), (Vector6() << 3, -5, 7, 0.2, -0.4, 0.6).finished()}}}};
  const StaticSolution sol = a.solve(cases);
  Eigen::MatrixXd ub(12, 1);
  ub.topRows<6>() = a.displacement(sol, c.nodes.front(), 0);
  ub.bottomRows<6>() = a.displacement(sol, c.nodes.back(), 0);
  const Eigen::MatrixXd u = recover_interior(s, ub);
  ASSERT_EQ(u.rows(), sol.displacements.rows());
  EXPECT_LT((u - sol.displacements).norm() / sol.displacements.norm(), 1e-10);
  // A rigid motion of the boundary recovers the same rigid motion everywhere (no strain).
  const Eigen::MatrixXd r = rigid_modes(s.boundary_positions, s.boundary_num_dofs, Vec3(0.1, 0.2, 0.3));
  const Eigen::MatrixXd rigid = recover_interior(s, r);
  EXPECT_LT((rigid - rigid_modes(s.model_positions, s.model_num_dofs, Vec3(0.1, 0.2, 0.3))).norm(), 1e-10);
}

TEST(Superelement, SolidBlockOnThreeDofNodesReproducesALinearField) {
  // The distorted hex20 patch condensed onto every boundary node (3 DOFs each: the 3-2-1
  // anchor). A linear field prescribed on the boundary has the energy of the constant strain,
  // and the recovered interior is that field.
  test::PatchMesh pm = test::patch_mesh(SolidType::Hex20);
  std::vector<NodeId> boundary;
  for (std::size_t i = 0; i < pm.on_boundary.size(); ++i)
    if (pm.on_boundary[i] != 0) boundary.push_back(static_cast<NodeId>(i));
  SuperelementReport rep;
  const Superelement s = condense_to_superelement(pm.model, boundary, "patch", {}, &rep);
  EXPECT_TRUE(s.free);
  EXPECT_LT(rep.sixth_eigen_fraction, 1e-12);
  Mat3 h;
  h << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, 0, 3e-4, 7e-4;
  const Vec3 a0(1e-4, -2e-4, 3e-4);
  auto field = [&](const std::vector<Vec3>& x) {
    Eigen::VectorXd u(3 * static_cast<Eigen::Index>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) u.segment<3>(3 * static_cast<Eigen::Index>(i)) = a0 + h * x[i];
    return u;
  };
  const Eigen::VectorXd ub = field(s.boundary_positions);
  const Eigen::MatrixXd u = recover_interior(s, ub);
  EXPECT_LT((u.col(0) - field(s.model_positions)).cwiseAbs().maxCoeff(), 1e-12);
  // Strain energy 1/2 u^T K u = 1/2 eps : D : eps times the block's volume, computed
  // independently from the full model's elements.
  double full_energy = 0.0;
  const DofMap dofs(pm.model);
  const Eigen::VectorXd ufull = field(s.model_positions);
  const Eigen::MatrixXd f = internal_forces(pm.model, dofs, ufull);
  full_energy = 0.5 * ufull.dot(f.col(0));
  EXPECT_NEAR(0.5 * ub.dot(s.stiffness * ub) / full_energy, 1.0, 1e-10);
}

TEST(Superelement, FileRoundTripsAndRefusesDamageAndOtherInputs) {
  const Chain c = beam_chain(3);
  const Superelement s = condense_to_superelement(c.model, std::vector<NodeId>{c.nodes.front(), c.nodes.back()}, "c");
  const std::string bytes = encode_superelement(s, "identity A");
  const Superelement back = decode_superelement(bytes, "identity A", "mem");
  EXPECT_EQ(back.stiffness, s.stiffness);
  EXPECT_EQ(back.recovery, s.recovery);
  EXPECT_EQ(back.anchor_dofs, s.anchor_dofs);
  EXPECT_EQ(back.name, s.name);
  EXPECT_THROW((void)decode_superelement(bytes, "identity B", "mem"), SuperelementFileError);
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_THROW((void)decode_superelement(flipped, "identity A", "mem"), SuperelementFileError);
  EXPECT_THROW((void)decode_superelement(bytes.substr(0, bytes.size() - 9), "identity A", "mem"),
               SuperelementFileError);
  try {
    (void)decode_superelement(flipped, "identity A", "/cache/x.se");
    FAIL();
  } catch (const SuperelementFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/cache/x.se"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkm::fem
