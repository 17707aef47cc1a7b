// The meshed 10/7 mm x 280 mm steel tube as a cantilever (root face clamped, tip face
// coupled to a reference node at (L, 0, 0)) against the closed forms of beam theory:
// axial PL/EA, bending PL^3/(3EI) [+ PL/(kappa G A), Cowper's kappa], torsion TL/GJ; and
// the h-convergence of the torsion case, whose closed form is the exact 3D solution.
#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "fem/convergence_table.hpp"
#include "fem/static_analysis.hpp"
#include "mesh/tube_mesher.hpp"

namespace pkm::mesh {
namespace {

constexpr double kLength = 0.280;
const fem::IsotropicMaterial kSteel{2.03e11, 0.3};

struct ClosedForms {
  double axial, bending_eb, bending_timoshenko, tip_slope, torsion;
};
ClosedForms closed_forms() {
  const auto s = fem::BeamSection::circular_tube(0.010, 0.007, kSteel.poisson_ratio);
  const double e = kSteel.youngs_modulus_pa, g = kSteel.shear_modulus_pa(), l = kLength;
  const double eb = l * l * l / (3 * e * s.iz_m4);
  return {l / (e * s.area_m2), eb, eb + l / (g * s.shear_area_y_m2), l * l / (2 * e * s.iz_m4),
          l / (g * s.torsion_constant_m4)};
}

struct TipResponse {
  std::int64_t dofs;
  core::Vector6 under_fx, under_fy, under_mx;  // reference-node displacement per unit load
};

TipResponse solve(const TubeMesh& tube, TipCoupling coupling) {
  TubeCantilever c = make_tube_cantilever(tube, kSteel, coupling);
  fem::StaticAnalysis an(c.model);
  std::vector<fem::LoadCase> cases(3);
  for (int i = 0; i < 3; ++i) {
    core::Vector6 f = core::Vector6::Zero();
    f[i == 2 ? 3 : i] = 1.0;
    cases[static_cast<std::size_t>(i)] = {i == 0 ? "Fx" : i == 1 ? "Fy" : "Mx", {{c.reference, f}}};
  }
  const auto s = an.solve(cases);
  for (double eta : s.backward_error) EXPECT_LT(eta, 1e-13);
  return {an.transformation().num_reduced(), an.displacement(s, c.reference, 0), an.displacement(s, c.reference, 1),
          an.displacement(s, c.reference, 2)};
}

// ~80k DOFs of tet10 (h = 2 mm), tip load through an RBE3 reference node (the least-
// squares rigid motion of the tip face is "the tip deflection").
TEST(TubeCantilever, Tet10AtEightyThousandDofsMatchesBeamTheory) {
  TubeMeshOptions o;
  o.element = fem::SolidType::Tet10;
  o.element_size_m = 2.0e-3;
  const TubeMesh tube = mesh_tube(o);
  const TipResponse r = solve(tube, TipCoupling::Distributing);
  const ClosedForms cf = closed_forms();
  std::cout << "tet10 tube: " << r.dofs << " DOFs; axial " << r.under_fx[0] / cf.axial - 1 << ", bending vs EB "
            << r.under_fy[1] / cf.bending_eb - 1 << ", vs Timoshenko " << r.under_fy[1] / cf.bending_timoshenko - 1
            << ", torsion " << r.under_mx[3] / cf.torsion - 1 << "\n";
  EXPECT_GT(r.dofs, 70000);
  EXPECT_LT(r.dofs, 90000);
  // The criterion: bending tip deflection within 0.1 % of P L^3 / (3 E I).
  EXPECT_LT(std::abs(r.under_fy[1] / cf.bending_eb - 1), 1e-3);
  // The clamped root face also restrains the shear warping of the section, so the solid
  // is stiffer than a Timoshenko beam with free warping (shear term 0.17 % here):
  EXPECT_LT(r.under_fy[1], cf.bending_timoshenko);
  EXPECT_LT(std::abs(r.under_fx[0] / cf.axial - 1), 1e-3);
  EXPECT_LT(std::abs(r.under_mx[3] / cf.torsion - 1), 1e-3);
}

TEST(TubeCantilever, Hex20BendingMatchesBeamTheory) {
  TubeMeshOptions o;
  o.element = fem::SolidType::Hex20;
  o.circumferential_divisions = 16;
  o.radial_divisions = 2;
  o.axial_divisions = 80;
  const TipResponse r = solve(mesh_tube(o), TipCoupling::Distributing);
  const ClosedForms cf = closed_forms();
  EXPECT_LT(std::abs(r.under_fy[1] / cf.bending_eb - 1), 1e-3);
  EXPECT_LT(r.under_fy[1], cf.bending_timoshenko);
  EXPECT_LT(std::abs(r.under_mx[3] / cf.torsion - 1), 1e-3);
}

// Torsion of a circular tube: sections rotate rigidly without warping, so the clamped root
// and a rigid (RBE2) tip are exactly the Saint-Venant solution u = (T x / GJ) e_x cross x,
// a quadratic field that hex20 represents. What is left is the error of the isoparametric
// circle, which should vanish as h^4 (area error of quadratic arcs through nodes on the
// circle). The convergence table asserts it.
TEST(TubeCantilever, TorsionConvergesAtTheGeometricRateFour) {
  const ClosedForms cf = closed_forms();
  fem::ConvergenceTable table("tip rotation under Mx vs TL/GJ, hex20 + RBE2");
  for (int n : {8, 16, 32}) {
    TubeMeshOptions o;
    o.element = fem::SolidType::Hex20;
    o.circumferential_divisions = n;
    o.radial_divisions = 1;
    o.axial_divisions = 2 * n;
    const TipResponse r = solve(mesh_tube(o), TipCoupling::Rigid);
    table.add(std::numbers::pi * 0.010 / n, r.dofs, std::abs(r.under_mx[3] / cf.torsion - 1));
  }
  std::cout << table.str();
  for (double rate : table.rates()) EXPECT_GT(rate, 3.5);
  EXPECT_LT(table.rows().back().error, 1e-5);
}

}  // namespace
}  // namespace pkm::mesh
