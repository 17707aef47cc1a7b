// The contact solver (fem/contact/contact.hpp) against Hertz: a sphere of radius R on a flat block
// of the same material, quarter model (tests/support/hertz_models.hpp). Closed forms (Johnson,
// Contact Mechanics, ch. 4): E* = E / (2 (1 - nu^2)), a = (3 P R / (4 E*))^(1/3),
// p0 = 3 P / (2 pi a^2), p(r) = p0 sqrt(1 - r^2/a^2), approach delta = a^2 / R.
// The approach of the finite bodies is delta(P) + c P (the bodies' bulk compliance is
// linear in P); with loads P and 8P the bulk term cancels: delta(P) = (8 u(P) - u(8P)) / 4,
// u the reference node's displacement. Asserted over three meshes: equilibrium and
// penetration <= 1e-3 delta on each; at the finest, a and delta within 5 % and converged (see
// the test), and the peak pressure p0 within 5 %, measured as -sigma_zz at
// the pole node of each body (the element stresses at that node, averaged over the elements
// sharing it). The lumped nodal penalty pressures f_i / A_i alternate between corner and
// mid-edge nodes (their Hertz fit is 16-18 % high, the pole corner node 95 % low) and are
// only printed; an L2 projection of the nodal contact forces onto the quadratic surface
// field is no better (pole +27 %), so the pressure is read from the stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "fem/contact/contact.hpp"
#include "hertz_measures.hpp"
#include "tests/support/hertz_models.hpp"

namespace pkm::joints {
namespace {

struct Measured {
  double u = 0.0, p0 = 0.0, p_pole = 0.0, a_fit = 0.0, a_moment = 0.0, r_out = 0.0, force = 0.0, penetration = 0.0;
  double p_pole_stress_slave = 0.0, p_pole_stress_master = 0.0;
  std::int64_t dofs = 0;  ///< reduced
};

// eps = 100 E / penalty_h: the same penalty on every mesh of the study (penalty_h the
// finest contact element size), so the penalty's own compliance (-g = p / eps) does not vary
// with the mesh and the study measures the discretisation alone.
Measured run(const mesh::testing::SphereOnBlockModel& m, double p_full, const mesh::testing::SphereOnBlockOptions& o,
             double a_hertz, double penalty_h) {
  fem::ContactOptions c;
  c.penalty_n_per_m3 = 100.0 * o.material.youngs_modulus_pa / penalty_h;
  c.search_distance_m = 0.5 * o.refine_radius_m;
  c.penetration_tolerance_m = 1e-3 * a_hertz * a_hertz / o.sphere_radius_m;
  core::Vector6 w = core::Vector6::Zero();
  w(2) = -0.25 * p_full;  // the quarter carries P / 4
  const fem::LoadCase lc{"press", {{m.reference, w}}};
  const fem::ContactSolution s = fem::solve_contact(m.model, lc, m.slave_faces, m.master_faces, c);
  Measured r;
  r.u = -s.displacement(fem::DofMap(m.model).dof(m.reference, 2));
  r.force = 4.0 * s.normal_force_n;
  r.penetration = s.max_penetration_m;
  r.dofs = s.num_reduced_dofs;
  // Hertz fit of the lumped nodal pressures of the active nodes with r < 0.8 a.
  std::vector<std::pair<double, double>> lumped, forces;
  for (const fem::ContactNode& n : s.nodes) {
    const double rr = std::hypot(n.projection.x(), n.projection.y());
    if (n.active) r.r_out = std::max(r.r_out, rr);
    if (n.active) forces.emplace_back(rr, n.pressure_pa * n.area_m2);
    if (rr < 1e-12) r.p_pole = n.pressure_pa;
    if (n.active && rr <= 0.8 * a_hertz) lumped.emplace_back(rr, n.pressure_pa);
  }
  std::tie(r.p0, r.a_fit) = test::hertz_profile_fit(lumped);
  r.a_moment = test::hertz_radius_from_force_moment(forces, 2.5);
  // Pressure from the bodies' stress: -sigma_zz at the pole nodes of the sphere (slave) and
  // the block (master), averaged over the elements that share the node.
  fem::NodeId slave_pole = -1, master_pole = -1;
  double best = 1e300;
  for (const auto& n : s.nodes) {
    if (std::hypot(n.projection.x(), n.projection.y()) < 1e-12) slave_pole = n.node;
  }
  for (const auto& f : m.master_faces) {
    for (const fem::NodeId id : f) {
      const auto& x = m.model.node(id).position;
      if (std::hypot(x.x(), x.y()) < best) best = std::hypot(x.x(), x.y()), master_pole = id;
    }
  }
  r.p_pole_stress_slave = test::normal_pressure(m.model, fem::Vec3::UnitZ(), {slave_pole}, s.displacement);
  r.p_pole_stress_master = test::normal_pressure(m.model, fem::Vec3::UnitZ(), {master_pole}, s.displacement);
  std::printf(
      "P=%.1f N: -sigma_zz at the pole: sphere %.4e Pa, block %.4e Pa, mean %.4e Pa (block node at r = %.2e m)\n",
      p_full, r.p_pole_stress_slave, r.p_pole_stress_master, 0.5 * (r.p_pole_stress_slave + r.p_pole_stress_master),
      best);
  std::printf(
      "P=%.1f N: %d iterations, %lld reduced DOFs, force %.2f N, p0 (fit) %.4e Pa, pole node %.4e Pa, a_fit %.4e m, "
      "a from the force moment %.4e m, outermost active %.4e m, u %.4e m, penetration %.2e m\n",
      p_full, s.iterations, static_cast<long long>(s.num_reduced_dofs), r.force, r.p0, r.p_pole, r.a_fit, r.a_moment,
      r.r_out, r.u, r.penetration);
  return r;
}

struct SphereLevel {
  double h = 0.0;
  std::int64_t dofs = 0;
  double a_moment = 0.0, a_fit = 0.0, p0_sphere = 0.0, p0_block = 0.0, p0_mean = 0.0;       // at P
  double delta = 0.0;                                                                       // from P and 8P
  double a8_moment = 0.0, a8_fit = 0.0, p08_sphere = 0.0, p08_block = 0.0, p08_mean = 0.0;  // at 8P
};

// One mesh (contact element size h): the contact solved at P and 8P, each load's checks
// that hold on any mesh asserted (equilibrium, penetration), the Hertz quantities returned.
SphereLevel sphere_level(double h, double penalty_h, double p, double e_star) {
  mesh::testing::SphereOnBlockOptions o;
  o.contact_element_size_m = h;
  const mesh::testing::SphereOnBlockModel m = mesh::testing::make_sphere_on_block(o);
  EXPECT_FALSE(m.slave_faces.empty());
  EXPECT_FALSE(m.master_faces.empty());
  const double r = o.sphere_radius_m;
  auto hertz_a = [&](double load) { return std::cbrt(3.0 * load * r / (4.0 * e_star)); };
  const double a1 = hertz_a(p), a8 = hertz_a(8 * p);
  const Measured m1 = run(m, p, o, a1, penalty_h);
  const Measured m8 = run(m, 8 * p, o, a8, penalty_h);
  // Equilibrium: the contact carries the load (the sphere has no other support along z).
  EXPECT_NEAR(m1.force, p, 1e-6 * p) << h;
  EXPECT_NEAR(m8.force, 8 * p, 1e-6 * 8 * p) << h;
  EXPECT_LE(m1.penetration, 1e-3 * a1 * a1 / r) << h;
  EXPECT_LE(m8.penetration, 1e-3 * a8 * a8 / r) << h;
  SphereLevel l;
  l.h = h;
  l.dofs = m1.dofs;
  l.a_moment = m1.a_moment;
  l.a_fit = m1.a_fit;
  l.p0_sphere = m1.p_pole_stress_slave;
  l.p0_block = m1.p_pole_stress_master;
  l.p0_mean = 0.5 * (m1.p_pole_stress_slave + m1.p_pole_stress_master);
  l.delta = (8.0 * m1.u - m8.u) / 4.0;
  l.a8_moment = m8.a_moment;
  l.a8_fit = m8.a_fit;
  l.p08_sphere = m8.p_pole_stress_slave;
  l.p08_block = m8.p_pole_stress_master;
  l.p08_mean = 0.5 * (m8.p_pole_stress_slave + m8.p_pole_stress_master);
  return l;
}

// Mesh convergence: the contact element size h = 0.2, 0.141, 0.1 mm (ratio sqrt 2; a = 0.6 mm
// at P spans 3, 4.2, 6 elements). "Within 5 % at a converged mesh" (the bar for the contact solver): at the finest
// mesh every quantity is within 5 % of Hertz. The integral measures -- the contact radius
// from the nodal forces' second moment, the approach, and the peak pressure as the mean of
// the two bodies' pole stresses (the traction is continuous across the interface; the FE
// stress of the sphere lies below it and the block's above on every mesh) -- must also be
// converged: the last refinement changed each by less than 2 % of its Hertz value (under
// half the tolerance). The pointwise measures (each body's pole-node stress, the Hertz fit
// of the oscillating nodal pressures) are asserted at the finest mesh only; their
// mesh-to-mesh scatter is printed (docs/joints.md section 2).
TEST(HertzSphereOnFlat, ContactRadiusPressureAndApproachConvergeToWithinFivePercentOfHertz) {
  const mesh::testing::SphereOnBlockOptions defaults;
  const double e_star = defaults.material.youngs_modulus_pa /
                        (2.0 * (1.0 - defaults.material.poisson_ratio * defaults.material.poisson_ratio));
  const double r = defaults.sphere_radius_m;
  const double a_target = 0.6e-3;
  const double p = 4.0 * e_star * a_target * a_target * a_target / (3.0 * r);
  const double a1 = std::cbrt(3.0 * p * r / (4.0 * e_star)), a8 = 2.0 * a1;
  const double p01 = 3.0 * p / (2.0 * std::numbers::pi * a1 * a1), p08 = 2.0 * p01;
  const double delta = a1 * a1 / r;
  std::vector<SphereLevel> levels;
  for (const double h : {0.2e-3, 0.2e-3 / std::sqrt(2.0), 0.1e-3}) {
    levels.push_back(sphere_level(h, defaults.contact_element_size_m, p, e_star));
  }
  ASSERT_EQ(levels.back().h, defaults.contact_element_size_m);  // the finest is the default mesh

  const std::vector<test::HertzQuantity<SphereLevel>> quantities = {
      {"a at P, force moment", &SphereLevel::a_moment, a1, true},
      {"a at P, fit of nodal pressures", &SphereLevel::a_fit, a1, false},
      {"p0 at P, mean of the two poles", &SphereLevel::p0_mean, p01, true},
      {"p0 at P, sphere pole -sigma_zz", &SphereLevel::p0_sphere, p01, false},
      {"p0 at P, block pole -sigma_zz", &SphereLevel::p0_block, p01, false},
      {"approach from P and 8P", &SphereLevel::delta, delta, true},
      {"a at 8P, force moment", &SphereLevel::a8_moment, a8, true},
      {"a at 8P, fit of nodal pressures", &SphereLevel::a8_fit, a8, false},
      {"p0 at 8P, mean of the two poles", &SphereLevel::p08_mean, p08, true},
      {"p0 at 8P, sphere pole", &SphereLevel::p08_sphere, p08, false},
      {"p0 at 8P, block pole", &SphereLevel::p08_block, p08, false}};
  test::check_hertz_convergence("sphere on flat", levels, quantities);
}

}  // namespace
}  // namespace pkm::joints
