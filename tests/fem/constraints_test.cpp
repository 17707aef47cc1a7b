// Constraint elimination against hand-solved models: rigid links, joint releases (hinge,
// prismatic), rigid (RBE2) and distributing (RBE3) couplings, and the errors.
#include "fem/constraints.hpp"

#include <gtest/gtest.h>

#include "fem/element_results.hpp"
#include "fem/error.hpp"
#include "fem/static_analysis.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

using test::rel;

BeamSection tube() {
  return BeamSection::circular_tube(0.010, 0.007, 0.3);
}

Matrix6 translational(double k) {
  Matrix6 m = Matrix6::Zero();
  m.diagonal() << k, k, k, 0, 0, 0;
  return m;
}

TEST(RigidLink, LoadOnAnArmActsAsForcePlusMoment) {
  // Cantilever (EB) of length L along x; a rigid arm from the tip to (L, 0, h).
  // A force Fy at the arm end acts on the tip as Fy plus the torque Mx = -h Fy.
  const double l = 0.2, h = 0.05, fy = 30.0;
  const IsotropicMaterial e = test::steel();
  Model m;
  const NodeId root = m.add_node(Vec3::Zero());
  const NodeId tip = m.add_node(Vec3(l, 0, 0));
  const NodeId arm = m.add_node(Vec3(l, 0, h));
  m.add_support(root, kAllDofs);
  m.add_beam(root, tip, tube(), e, Vec3::UnitY(), BeamTheory::EulerBernoulli);
  m.add_rigid_link(tip, arm);
  StaticAnalysis an(m);
  Vector6 f = Vector6::Zero();
  f[1] = fy;
  const auto s = an.solve(std::vector<LoadCase>{{"arm", {{arm, f}}}});
  const Vector6 ut = an.displacement(s, tip, 0);
  const Vector6 ua = an.displacement(s, arm, 0);
  // Hand solution: at the tip, Fy and torque Mx = (r x F)_x = -h Fy.
  const double ei = e.youngs_modulus_pa * tube().iz_m4;
  const double gj = e.shear_modulus_pa() * tube().torsion_constant_m4;
  const double theta_x = -h * fy * l / gj;
  EXPECT_LT(rel(ut[1], fy * l * l * l / (3 * ei)), 1e-10);
  EXPECT_LT(rel(ut[5], fy * l * l / (2 * ei)), 1e-10);
  EXPECT_LT(rel(ut[3], theta_x), 1e-10);
  // Arm end: u_a = u_t + theta x (0, 0, h): uy gains -h theta_x.
  EXPECT_LT(rel(ua[1], ut[1] - h * ut[3]), 1e-12);
  EXPECT_NEAR(ua[0], h * ut[4], 1e-18);
  EXPECT_DOUBLE_EQ(ua[5], ut[5]);
}

TEST(JointRelease, HingeCarriesNoMoment) {
  // Beam 1 clamped at x=0 to a hinge at x=L (axis = global y); beam 2 from the hinge to
  // x=2L on a roller (uz = 0). A load Pz at the hinge: beam 2 is a link between two pins,
  // so it carries nothing and the hinge deflects as beam 1's tip, P L^3 / (3 E I); beam 2
  // turns rigidly, theta_y = w / L. Without the release it is a propped cantilever.
  const double l = 0.15, p = -40.0;
  const IsotropicMaterial e = test::steel();
  Model m;
  const NodeId n0 = m.add_node(Vec3::Zero());
  const NodeId h1 = m.add_node(Vec3(l, 0, 0));
  const NodeId h2 = m.add_node(Vec3(l, 0, 0));
  const NodeId n3 = m.add_node(Vec3(2 * l, 0, 0));
  m.add_support(n0, kAllDofs);
  m.add_support(n3, 0b000100);  // roller: uz only
  m.add_beam(n0, h1, tube(), e, Vec3::UnitY(), BeamTheory::EulerBernoulli);
  m.add_beam(h2, n3, tube(), e, Vec3::UnitY(), BeamTheory::EulerBernoulli);
  Mat3 frame;  // local x = hinge axis = global y
  frame.col(0) = Vec3::UnitY();
  frame.col(1) = Vec3::UnitZ();
  frame.col(2) = Vec3::UnitX();
  m.add_joint(h1, h2, frame, JointKind::Revolute);
  StaticAnalysis an(m);
  Vector6 f = Vector6::Zero();
  f[2] = p;
  const auto s = an.solve(std::vector<LoadCase>{{"p", {{h1, f}}}});
  const double ei = e.youngs_modulus_pa * tube().iy_m4;
  const double w = p * l * l * l / (3 * ei);
  EXPECT_LT(rel(an.displacement(s, h1, 0)[2], w), 1e-10);
  EXPECT_LT(rel(an.displacement(s, h2, 0)[2], w), 1e-10);
  // Beam 2 rotates rigidly about the roller: theta_y = -dw/dx = w / L.
  EXPECT_LT(rel(an.displacement(s, h2, 0)[4], w / l), 1e-10);
  const auto ef = beam_end_forces(m, an.dofs(), 1, s.displacements.col(0));
  EXPECT_LT(ef.norm(), 1e-8 * std::abs(p));  // no force, no moment in beam 2
  // Reaction at the roller is zero; the clamp takes P and the moment P L.
  EXPECT_NEAR(an.reaction(s, n3, 0)[2], 0.0, 1e-8 * std::abs(p));
  EXPECT_LT(rel(an.reaction(s, n0, 0)[2], -p), 1e-10);
  EXPECT_LT(rel(an.reaction(s, n0, 0)[4], p * l), 1e-10);
}

TEST(JointRelease, WeldedJointGivesThePropedCantilever) {
  // Same frame with the joint fixed: a beam of 2L clamped at 0, propped at 2L, load P at
  // a = L. Hand solution (superposition): prop reaction R = P a^2 (3 l - a) / (2 l^3) with
  // l = 2L, and w(a) = P a^3/(3EI) - R (a^2 (3 l - a)) / (6 EI).
  const double big_l = 0.15, p = -40.0;
  const IsotropicMaterial e = test::steel();
  Model m;
  const NodeId n0 = m.add_node(Vec3::Zero());
  const NodeId h1 = m.add_node(Vec3(big_l, 0, 0));
  const NodeId h2 = m.add_node(Vec3(big_l, 0, 0));
  const NodeId n3 = m.add_node(Vec3(2 * big_l, 0, 0));
  m.add_support(n0, kAllDofs);
  m.add_support(n3, 0b000100);
  m.add_beam(n0, h1, tube(), e, Vec3::UnitY(), BeamTheory::EulerBernoulli);
  m.add_beam(h2, n3, tube(), e, Vec3::UnitY(), BeamTheory::EulerBernoulli);
  m.add_joint(h1, h2, Mat3::Identity(), JointKind::Fixed);
  StaticAnalysis an(m);
  Vector6 f = Vector6::Zero();
  f[2] = p;
  const auto s = an.solve(std::vector<LoadCase>{{"p", {{h1, f}}}});
  const double ei = e.youngs_modulus_pa * tube().iy_m4;
  const double a = big_l, l = 2 * big_l;
  const double r = p * a * a * (3 * l - a) / (2 * l * l * l);
  const double w = p * a * a * a / (3 * ei) - r * a * a * (3 * l - a) / (6 * ei);
  EXPECT_LT(rel(an.displacement(s, h1, 0)[2], w), 1e-10);
  EXPECT_LT(rel(an.reaction(s, n3, 0)[2], -r), 1e-10);
}

TEST(JointRelease, PrismaticSliderMovesOnlyAlongItsAxis) {
  // Slave node on a prismatic joint (axis a) to a fixed master, with an axial spring k to
  // ground along a: under any load F the slave moves (F.a / k) a and does not rotate.
  const Vec3 axis = Vec3(0.3, 0.8, -0.5).normalized();
  Mat3 frame;
  frame.col(0) = axis;
  frame.col(1) = axis.unitOrthogonal();
  frame.col(2) = axis.cross(frame.col(1));
  const double k = 2.0e6;
  Model m;
  const NodeId g = m.add_node(Vec3(0.1, 0.1, 0.1));
  const NodeId s = m.add_node(Vec3(0.1, 0.1, 0.1));
  m.add_support(g, kAllDofs);
  m.add_joint(g, s, frame, JointKind::Prismatic);
  Matrix6 ks = Matrix6::Zero();
  ks(0, 0) = k;
  m.add_spring(s, SpringElement::kGround, ks, frame);
  StaticAnalysis an(m);
  Vector6 f;
  f << 12.0, -7.0, 3.0, 1.0, 2.0, -1.0;
  const auto sol = an.solve(std::vector<LoadCase>{{"f", {{s, f}}}});
  const Vector6 u = an.displacement(sol, s, 0);
  const Vec3 want = f.head<3>().dot(axis) / k * axis;
  EXPECT_LT((u.head<3>() - want).norm(), 1e-12 * want.norm());
  EXPECT_LT(u.tail<3>().norm(), 1e-15);
}

// Four grounded 6-DOF nodes at the corners of a 2a x 2b rectangle around the origin.
struct Corners {
  Model m;
  std::vector<NodeId> nodes;
  NodeId ref;
};
Corners corners(const std::array<double, 4>& k, const Vec3& ref_pos) {
  Corners c;
  const double a = 0.03, b = 0.02;
  const std::array<Vec3, 4> p{Vec3(a, b, 0), Vec3(-a, b, 0), Vec3(-a, -b, 0), Vec3(a, -b, 0)};
  for (int i = 0; i < 4; ++i) {
    c.nodes.push_back(c.m.add_node(p[static_cast<std::size_t>(i)]));
    Matrix6 s = translational(k[static_cast<std::size_t>(i)]);
    s.bottomRightCorner<3, 3>() = 1e-3 * Mat3::Identity();  // tiny rotational springs: node rotations defined
    c.m.add_spring(c.nodes.back(), SpringElement::kGround, s);
  }
  c.ref = c.m.add_node(ref_pos);
  return c;
}

TEST(RigidCoupling, PlateOnFourSpringsMovesRigidly) {
  // RBE2: Fz at the centre -> uz = F / (4k); Mx -> theta_x = M / (k sum y^2) (the
  // tiny rotational springs add 4e-3 to the rotational stiffness, included below).
  const double k = 1e6, fz = 50.0, mx = 2.0;
  Corners c = corners({k, k, k, k}, Vec3::Zero());
  c.m.add_rigid_coupling(c.ref, c.nodes);
  StaticAnalysis an(c.m);
  Vector6 f1 = Vector6::Zero(), f2 = Vector6::Zero();
  f1[2] = fz;
  f2[3] = mx;
  const auto s = an.solve(std::vector<LoadCase>{{"fz", {{c.ref, f1}}}, {"mx", {{c.ref, f2}}}});
  EXPECT_LT(rel(an.displacement(s, c.ref, 0)[2], fz / (4 * k)), 1e-12);
  const double sum_y2 = 4 * 0.02 * 0.02;
  EXPECT_LT(rel(an.displacement(s, c.ref, 1)[3], mx / (k * sum_y2 + 4e-3)), 1e-12);
  EXPECT_LT(rel(an.displacement(s, c.nodes[0], 1)[2], 0.02 * an.displacement(s, c.ref, 1)[3]), 1e-12);
}

TEST(DistributingCoupling, ForcesAreDistributedAndNothingIsStiffened) {
  // RBE3 over four different springs: a central Fz puts Fz/4 on each node, so the node
  // deflections are Fz/(4 k_i) (not the rigid F / sum k) and the reference moves by their
  // average. An RBE3 reference off the centroid at height h under Fx gets Fx and My = h Fx.
  const std::array<double, 4> k{1e6, 2e6, 3e6, 4e6};
  const double fz = 80.0;
  Corners c = corners(k, Vec3::Zero());
  c.m.add_distributing_coupling(c.ref, c.nodes);
  StaticAnalysis an(c.m);
  Vector6 f = Vector6::Zero();
  f[2] = fz;
  const auto s = an.solve(std::vector<LoadCase>{{"fz", {{c.ref, f}}}});
  double mean = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double want = fz / (4 * k[static_cast<std::size_t>(i)]);
    EXPECT_LT(rel(an.displacement(s, c.nodes[static_cast<std::size_t>(i)], 0)[2], want), 1e-12);
    mean += want / 4;
  }
  EXPECT_LT(rel(an.displacement(s, c.ref, 0)[2], mean), 1e-12);

  // Uniform springs, reference at (0, 0, h): Fx at the reference = Fx at the centroid plus
  // My = h Fx; nodes take Fx/4 each in x and +-My x_i / sum x^2 in z.
  const double kk = 1e6, h = 0.01, fx = 10.0;
  Corners c2 = corners({kk, kk, kk, kk}, Vec3(0, 0, h));
  c2.m.add_distributing_coupling(c2.ref, c2.nodes);
  StaticAnalysis an2(c2.m);
  Vector6 g = Vector6::Zero();
  g[0] = fx;
  const auto s2 = an2.solve(std::vector<LoadCase>{{"fx", {{c2.ref, g}}}});
  const double my = h * fx;
  const double sum_x2 = 4 * 0.03 * 0.03;
  // Node 0 at x = +a: moment My = +h Fx pushes it by -My a / sum x^2 in z (F_z = -My x/sum).
  EXPECT_LT(rel(an2.displacement(s2, c2.nodes[0], 0)[0], fx / (4 * kk)), 1e-12);
  EXPECT_LT(rel(an2.displacement(s2, c2.nodes[0], 0)[2], -my * 0.03 / sum_x2 / kk), 1e-12);
}

// RBE3 over four unequal springs whose reference node is also the slave of a second
// constraint to node q (a rigid link from an offset q, or a fixed joint in a rotated frame
// to a coincident q): the reference DOFs are defined twice, which gives the multipoint
// constraint RBE3(u) = other(u). A load F at q must act on the springs exactly as F plus
// the moment (x_q - x_ref) x F at the reference of the RBE3 alone, and q must move with
// the reference's rigid motion carried to q.
void expect_load_at_q_acts_through_the_rbe3(bool rigid_link, const Vec3& xq) {
  const std::array<double, 4> k{1e6, 2e6, 3e6, 4e6};
  const Vec3 force(3.0, -2.0, 40.0);
  Corners alone = corners(k, Vec3::Zero());
  alone.m.add_distributing_coupling(alone.ref, alone.nodes);
  Vector6 at_ref;
  at_ref << force, xq.cross(force);
  StaticAnalysis an_alone(alone.m);
  const auto s_alone = an_alone.solve(std::vector<LoadCase>{{"f", {{alone.ref, at_ref}}}});

  Corners both = corners(k, Vec3::Zero());
  both.m.add_distributing_coupling(both.ref, both.nodes);
  const NodeId q = both.m.add_node(xq);
  if (rigid_link) {
    both.m.add_rigid_link(q, both.ref);
  } else {
    const Mat3 frame = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    both.m.add_joint(q, both.ref, frame, JointKind::Fixed);
  }
  const ConstraintTransformation t(both.m, DofMap(both.m));
  EXPECT_EQ(t.combined_equations(), 6);
  EXPECT_EQ(t.redundant_equations(), 0);
  Vector6 at_q;
  at_q << force, Vec3::Zero();
  StaticAnalysis an_both(both.m);
  const auto s_both = an_both.solve(std::vector<LoadCase>{{"f", {{q, at_q}}}});
  for (std::size_t i = 0; i < 4; ++i) {
    const Vector6 want = an_alone.displacement(s_alone, alone.nodes[i], 0);
    const Vector6 got = an_both.displacement(s_both, both.nodes[i], 0);
    EXPECT_LT((got.head<3>() - want.head<3>()).norm(), 1e-10 * want.head<3>().norm()) << "node " << i;
  }
  const Vector6 ref = an_alone.displacement(s_alone, alone.ref, 0);
  const Vector6 uq = an_both.displacement(s_both, q, 0);
  const Vec3 carried = ref.head<3>() + ref.tail<3>().cross(xq);
  EXPECT_LT((uq.head<3>() - carried).norm(), 1e-10 * carried.norm());
  EXPECT_LT((uq.tail<3>() - ref.tail<3>()).norm(), 1e-10 * ref.tail<3>().norm());
}

TEST(MultipointConstraint, RbeReferenceThatARigidLinkAlsoDefinesActsThroughTheLink) {
  expect_load_at_q_acts_through_the_rbe3(true, Vec3(0.01, 0.005, 0.02));
}

TEST(MultipointConstraint, RbeReferenceThatARotatedJointAlsoDefinesActsThroughTheJoint) {
  expect_load_at_q_acts_through_the_rbe3(false, Vec3::Zero());
}

TEST(MultipointConstraint, OverConstrainedButConsistentModelsAreSolved) {
  // A rigid link a -> b with b held: the link's definition of b and the support agree only
  // if a is held too, so all 12 DOFs are eliminated (6 combined equations).
  Model m;
  const NodeId a = m.add_node(Vec3::Zero());
  const NodeId b = m.add_node(Vec3(1, 0, 0));
  m.add_rigid_link(a, b);
  m.add_support(b, kAllDofs);
  const ConstraintTransformation t(m, DofMap(m));
  EXPECT_EQ(t.num_reduced(), 0);
  EXPECT_EQ(t.combined_equations(), 6);
  // The same DOF held twice at the same value: redundant, dropped.
  Model r;
  const NodeId c = r.add_node(Vec3::Zero());
  r.add_support(c, kAllDofs);
  r.add_support(c, 0b100u);
  const ConstraintTransformation tr(r, DofMap(r));
  EXPECT_EQ(tr.num_reduced(), 0);
  EXPECT_EQ(tr.redundant_equations(), 1);
}

TEST(Constraints, ContradictionAndCycleAreReported) {
  // uz of node 1 prescribed to 0 and to 1 mm: no u satisfies both.
  Model m;
  m.add_node(Vec3::Zero());
  const NodeId b = m.add_node(Vec3(1, 0, 0));
  m.add_support(b, kAllDofs);
  Vector6 v = Vector6::Zero();
  v[2] = 1e-3;
  m.add_support(b, 0b100u, v);
  try {
    ConstraintTransformation t(m, DofMap(m));
    FAIL() << "expected ConstraintError";
  } catch (const ConstraintError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("contradictory"), std::string::npos) << what;
    EXPECT_NE(what.find("of node 1"), std::string::npos) << what;
    EXPECT_NE(what.find("0.001"), std::string::npos) << what;
  }
  Model c;
  const NodeId x = c.add_node(Vec3::Zero());
  const NodeId y = c.add_node(Vec3::Zero());
  c.add_rigid_link(x, y);
  c.add_rigid_link(y, x);
  EXPECT_THROW(ConstraintTransformation(c, DofMap(c)), ConstraintError);
}

}  // namespace
}  // namespace pkm::fem
