// Beam element against closed forms: a cantilever under each of the six tip loads,
// Euler-Bernoulli and Timoshenko, along x and along an arbitrary direction; rigid-body
// modes of a free element.
#include "fem/beam3d.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <numbers>

#include "fem/error.hpp"
#include "fem/static_analysis.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

using test::rel;

// A deliberately non-symmetric section so that a swapped axis cannot pass.
BeamSection odd_section() {
  BeamSection s;
  s.area_m2 = 4.0e-5;
  s.iy_m4 = 3.1e-10;
  s.iz_m4 = 5.3e-10;
  s.torsion_constant_m4 = 2.2e-10;
  s.shear_area_y_m2 = 2.1e-5;
  s.shear_area_z_m2 = 1.7e-5;
  return s;
}

struct CantileverCase {
  int load_dof;  // 0..5 global/local component of the tip load
  BeamTheory theory;
};

// Tip displacement (local components) of a cantilever of length L under a unit tip
// load on local component `dof`: the closed forms of beam theory.
Vector6 closed_form(int dof, double l, const IsotropicMaterial& m, const BeamSection& s, BeamTheory th) {
  const double e = m.youngs_modulus_pa;
  const double g = m.shear_modulus_pa();
  const bool timo = th == BeamTheory::Timoshenko;
  Vector6 u = Vector6::Zero();
  switch (dof) {
    case 0:
      u[0] = l / (e * s.area_m2);
      break;
    case 1:
      u[1] = l * l * l / (3 * e * s.iz_m4) + (timo ? l / (g * s.shear_area_y_m2) : 0.0);
      u[5] = l * l / (2 * e * s.iz_m4);
      break;
    case 2:
      u[2] = l * l * l / (3 * e * s.iy_m4) + (timo ? l / (g * s.shear_area_z_m2) : 0.0);
      u[4] = -l * l / (2 * e * s.iy_m4);
      break;
    case 3:
      u[3] = l / (g * s.torsion_constant_m4);
      break;
    case 4:
      u[4] = l / (e * s.iy_m4);
      u[2] = -l * l / (2 * e * s.iy_m4);
      break;
    case 5:
      u[5] = l / (e * s.iz_m4);
      u[1] = l * l / (2 * e * s.iz_m4);
      break;
    default:
      break;
  }
  return u;
}

// Cantilever of `n` elements from the origin along unit axis `x` with local y along `y`.
Vector6 solve_cantilever(const Vec3& x, const Vec3& y, int dof, BeamTheory th, int n = 7) {
  const double l = 0.28;
  const IsotropicMaterial m = test::steel();
  Model model;
  NodeId prev = model.add_node(Vec3::Zero());
  model.add_support(prev, kAllDofs);
  for (int i = 1; i <= n; ++i) {
    const NodeId next = model.add_node(x * (l * i / n));
    model.add_beam(prev, next, odd_section(), m, y, th);
    prev = next;
  }
  Mat3 r;  // columns: local axes in global
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  Vector6 local = Vector6::Zero();
  local[dof] = 1.0;
  Vector6 load;
  load.head<3>() = r * local.head<3>();
  load.tail<3>() = r * local.tail<3>();
  StaticAnalysis analysis(model);
  const std::vector<LoadCase> cases{{"tip", {{prev, load}}}};
  const StaticSolution s = analysis.solve(cases);
  // Backward error of a stable Cholesky solve: ~ eps * cond(K) (cond ~ 1e5 here).
  EXPECT_LT(s.relative_residual[0], 1e-9);
  const Vector6 u = analysis.displacement(s, prev, 0);
  Vector6 ul;
  ul.head<3>() = r.transpose() * u.head<3>();
  ul.tail<3>() = r.transpose() * u.tail<3>();
  // Energy balance: 1/2 u^T K u == 1/2 f . u (Clapeyron).
  EXPECT_NEAR(s.strain_energy[0], 0.5 * load.dot(u), 1e-12 * std::abs(load.dot(u)));
  return ul;
}

class CantileverTest : public ::testing::TestWithParam<CantileverCase> {};

void expect_matches(const Vector6& got, const Vector6& want) {
  const double scale = want.cwiseAbs().maxCoeff();
  for (int k = 0; k < 6; ++k) {
    EXPECT_LE(std::abs(got[k] - want[k]), 1e-10 * scale)
        << "component " << k << " got " << got[k] << " want " << want[k];
  }
}

TEST_P(CantileverTest, TipResponseMatchesClosedFormAlongX) {
  const auto p = GetParam();
  const Vector6 u = solve_cantilever(Vec3::UnitX(), Vec3::UnitY(), p.load_dof, p.theory);
  expect_matches(u, closed_form(p.load_dof, 0.28, test::steel(), odd_section(), p.theory));
}

TEST_P(CantileverTest, ArbitrarilyOrientedBeamGivesTheSame) {
  const auto p = GetParam();
  const Vec3 x = Vec3(0.3, -0.5, 0.81).normalized();
  const Vec3 y = (Vec3(1.0, 0.7, 0.2) - Vec3(1.0, 0.7, 0.2).dot(x) * x).normalized();
  const Vector6 u = solve_cantilever(x, y, p.load_dof, p.theory);
  expect_matches(u, closed_form(p.load_dof, 0.28, test::steel(), odd_section(), p.theory));
}

std::vector<CantileverCase> all_cases() {
  std::vector<CantileverCase> c;
  for (BeamTheory th : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko})
    for (int d = 0; d < 6; ++d) c.push_back({d, th});
  return c;
}

INSTANTIATE_TEST_SUITE_P(SixTipLoads, CantileverTest, ::testing::ValuesIn(all_cases()), [](const auto& param_info) {
  return std::string(param_info.param.theory == BeamTheory::Timoshenko ? "Timoshenko" : "EulerBernoulli") + "_" +
         dof_name(param_info.param.load_dof);
});

TEST(Beam3d, FreeElementHasSixZeroEnergyRigidBodyModes) {
  const Vec3 a(0.1, -0.2, 0.05);
  const Vec3 b(0.25, 0.03, 0.31);
  for (BeamTheory th : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
    const Mat12 k = beam_global_stiffness(a, b, Vec3(0.2, 1.0, -0.4), test::steel(), odd_section(), th);
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(k);
    const double top = eig.eigenvalues().maxCoeff();
    int zeros = 0;
    for (int i = 0; i < 12; ++i) {
      if (std::abs(eig.eigenvalues()[i]) < 1e-12 * top)
        ++zeros;
      else
        EXPECT_GT(eig.eigenvalues()[i], 1e-9 * top);
    }
    EXPECT_EQ(zeros, 6);
    // The six rigid motions u = t + theta x (x - a) cost no energy.
    for (int m = 0; m < 6; ++m) {
      Eigen::Matrix<double, 12, 1> u = Eigen::Matrix<double, 12, 1>::Zero();
      if (m < 3) {
        u[m] = u[6 + m] = 1.0;
      } else {
        const Vec3 th_v = Vec3::Unit(m - 3);
        u.segment<3>(3) = th_v;
        u.segment<3>(9) = th_v;
        u.segment<3>(6) = th_v.cross(b - a);
      }
      EXPECT_LT((k * u).norm(), 1e-12 * top * u.norm()) << "mode " << m;
    }
  }
}

TEST(Beam3d, BadInputThrowsTypedErrors) {
  EXPECT_THROW(beam_rotation(Vec3::Zero(), Vec3::Zero(), Vec3::UnitY()), InputError);
  EXPECT_THROW(beam_rotation(Vec3::Zero(), Vec3::UnitX(), Vec3(2.0, 0, 0)), InputError);
  Model m;
  const NodeId a = m.add_node(Vec3::Zero());
  const NodeId b = m.add_node(Vec3::UnitX());
  BeamSection bad = odd_section();
  bad.iy_m4 = -1.0;
  EXPECT_THROW(m.add_beam(a, b, bad, test::steel(), Vec3::UnitY()), InputError);
  EXPECT_THROW(m.add_beam(a, 7, odd_section(), test::steel(), Vec3::UnitY()), InputError);
}

}  // namespace
}  // namespace pkm::fem
