// Analysis-level behaviour: the clear error of a missing support, condensation of a
// cantilever onto its tip against the closed-form compliance, prescribed displacements,
// reactions and pattern reuse on update().
#include "fem/static_analysis.hpp"

#include <gtest/gtest.h>

#include "fem/error.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

using test::rel;

BeamSection tube() {
  return BeamSection::circular_tube(0.010, 0.007, 0.3);
}

struct Cantilever {
  Model m;
  NodeId root, tip;
};
Cantilever cantilever(double l, int n, bool supported) {
  Cantilever c;
  c.root = c.m.add_node(Vec3::Zero());
  NodeId prev = c.root;
  for (int i = 1; i <= n; ++i) {
    const NodeId next = c.m.add_node(Vec3(l * i / n, 0, 0));
    c.m.add_beam(prev, next, tube(), test::steel(), Vec3::UnitY(), BeamTheory::Timoshenko);
    prev = next;
  }
  c.tip = prev;
  if (supported) c.m.add_support(c.root, kAllDofs);
  return c;
}

TEST(StaticAnalysis, MissingSupportIsAClearErrorNotGarbage) {
  Cantilever c = cantilever(0.28, 5, false);
  for (SolverBackend b : {SolverBackend::CholmodSupernodal, SolverBackend::CholmodSimplicial, SolverBackend::Umfpack}) {
    AnalysisOptions o;
    o.solver.backend = b;
    try {
      StaticAnalysis an(c.m, o);
      FAIL() << "expected SolverError for " << backend_name(b);
    } catch (const SolverError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("singular"), std::string::npos) << what;
      if (b != SolverBackend::Umfpack) {
        EXPECT_NE(what.find("of node"), std::string::npos) << what;
      }
    }
  }
}

TEST(StaticAnalysis, DofWithoutStiffnessIsNamed) {
  // A 6-DOF node joined to the structure by translations only: its rotations are free.
  Cantilever c = cantilever(0.28, 2, true);
  const NodeId loose = c.m.add_node(Vec3(0.28, 0, 0));
  c.m.add_joint(c.tip, loose, Mat3::Identity(), JointKind::Spherical);
  try {
    StaticAnalysis an(c.m);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("of node 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no stiffness"), std::string::npos) << e.what();
  }
}

TEST(StaticAnalysis, CondensedTipStiffnessIsTheInverseClosedFormCompliance) {
  const double l = 0.28;
  Cantilever c = cantilever(l, 6, true);
  StaticAnalysis an(c.m);
  const Condensation k = an.condense(c.tip);
  const IsotropicMaterial e = test::steel();
  const BeamSection s = tube();
  const double ei = e.youngs_modulus_pa * s.iy_m4;
  const double ga = e.shear_modulus_pa() * s.shear_area_y_m2;
  Matrix6 cf = Matrix6::Zero();  // closed-form tip compliance of a Timoshenko cantilever
  cf(0, 0) = l / (e.youngs_modulus_pa * s.area_m2);
  cf(1, 1) = cf(2, 2) = l * l * l / (3 * ei) + l / ga;
  cf(3, 3) = l / (e.shear_modulus_pa() * s.torsion_constant_m4);
  cf(4, 4) = cf(5, 5) = l / ei;
  cf(1, 5) = cf(5, 1) = l * l / (2 * ei);
  cf(2, 4) = cf(4, 2) = -l * l / (2 * ei);
  EXPECT_LT((k.compliance - cf).norm(), 1e-10 * cf.norm());
  EXPECT_LT((k.stiffness * cf - Matrix6::Identity()).norm(), 1e-8);
  EXPECT_LT(k.symmetry_error, 1e-12);
  EXPECT_LT(k.max_relative_residual, 1e-10);  // ~ eps * cond(K)
  EXPECT_LT(k.max_backward_error, 1e-15);
  // A supported reference node has no finite stiffness.
  EXPECT_THROW((void)an.condense(c.root), InputError);
}

TEST(StaticAnalysis, PrescribedDisplacementAndReactions) {
  // Tip prescribed uz = d on an EB-free... Timoshenko cantilever: the tip reaction is the
  // force that produces d, d / (L^3/(3EI) + L/(kGA)); the root reactions balance it.
  const double l = 0.2, d = 1e-3;
  Cantilever c = cantilever(l, 4, true);
  Vector6 v = Vector6::Zero();
  v[2] = d;
  c.m.add_support(c.tip, 0b000100, v);
  StaticAnalysis an(c.m);
  const auto s = an.solve(std::vector<LoadCase>{{"none", {}}});
  const IsotropicMaterial e = test::steel();
  const double flex =
      l * l * l / (3 * e.youngs_modulus_pa * tube().iy_m4) + l / (e.shear_modulus_pa() * tube().shear_area_z_m2);
  const double p = d / flex;
  EXPECT_LT(rel(an.displacement(s, c.tip, 0)[2], d), 1e-14);
  EXPECT_LT(rel(an.reaction(s, c.tip, 0)[2], p), 1e-9);
  EXPECT_LT(rel(an.reaction(s, c.root, 0)[2], -p), 1e-9);
  EXPECT_LT(rel(an.reaction(s, c.root, 0)[4], p * l), 1e-9);  // My = -(r x F)... root moment
  EXPECT_LT(rel(s.strain_energy[0], 0.5 * p * d), 1e-9);
}

TEST(StaticAnalysis, UpdateAfterMovingNodesReusesThePattern) {
  // Stretch the cantilever from 0.2 m to 0.3 m: the tip compliance follows L^3.
  Cantilever c = cantilever(0.2, 4, true);
  StaticAnalysis an(c.m);
  for (NodeId n = 1; n <= 4; ++n) c.m.set_node_position(n, Vec3(0.3 * n / 4, 0, 0));
  an.update();
  const Condensation k = an.condense(c.tip);
  const double l = 0.3;
  const IsotropicMaterial e = test::steel();
  EXPECT_LT(rel(k.compliance(4, 4), l / (e.youngs_modulus_pa * tube().iy_m4)), 1e-10);
}

}  // namespace
}  // namespace pkm::fem
