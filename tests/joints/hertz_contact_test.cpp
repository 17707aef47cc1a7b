// The contact solver (fem/contact.hpp) against Hertz: a sphere of radius R on a flat block
// of the same material, quarter model (mesh/hertz_models.hpp). Closed forms (Johnson,
// Contact Mechanics, ch. 4): E* = E / (2 (1 - nu^2)), a = (3 P R / (4 E*))^(1/3),
// p0 = 3 P / (2 pi a^2), p(r) = p0 sqrt(1 - r^2/a^2), approach delta = a^2 / R.
// The approach of the finite bodies is delta(P) + c P (the bodies' bulk compliance is
// linear in P); with loads P and 8P the bulk term cancels: delta(P) = (8 u(P) - u(8P)) / 4,
// u the reference node's displacement. Asserted: equilibrium, a and delta within 5 %,
// penetration <= 1e-3 delta, and the peak pressure p0 within 5 %, measured as -sigma_zz at
// the pole node of each body (the element stresses at that node, averaged over the elements
// sharing it). The lumped nodal penalty pressures f_i / A_i alternate between corner and
// mid-edge nodes (their Hertz fit is 16-18 % high, the pole corner node 95 % low) and are
// only printed; an L2 projection of the nodal contact forces onto the quadratic surface
// field was tried and is no better (pole +27 %), so the pressure is read from the stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "fem/contact.hpp"
#include "hertz_measures.hpp"
#include "mesh/hertz_models.hpp"

namespace pkm::mesh {
namespace {

struct Measured {
  double u = 0.0, p0 = 0.0, p_pole = 0.0, a_fit = 0.0, r_out = 0.0, force = 0.0, penetration = 0.0;
  double p_pole_stress_slave = 0.0, p_pole_stress_master = 0.0;
};

Measured run(const SphereOnBlockModel& m, double p_full, const SphereOnBlockOptions& o, double a_hertz) {
  fem::ContactOptions c;
  c.penalty_n_per_m3 = 100.0 * o.material.youngs_modulus_pa / o.contact_element_size_m;
  c.search_distance_m = 0.5 * o.refine_radius_m;
  c.penetration_tolerance_m = 1e-3 * a_hertz * a_hertz / o.sphere_radius_m;
  fem::Vec6 w = fem::Vec6::Zero();
  w(2) = -0.25 * p_full;  // the quarter carries P / 4
  const fem::LoadCase lc{"press", {{m.reference, w}}};
  const fem::ContactSolution s = fem::solve_contact(m.model, lc, m.slave_faces, m.master_faces, c);
  Measured r;
  r.u = -s.displacement(fem::DofMap(m.model).dof(m.reference, 2));
  r.force = 4.0 * s.normal_force_n;
  r.penetration = s.max_penetration_m;
  // Hertz fit of the lumped nodal pressures of the active nodes with r < 0.8 a.
  std::vector<std::pair<double, double>> lumped;
  for (const fem::ContactNode& n : s.nodes) {
    const double rr = std::hypot(n.projection.x(), n.projection.y());
    if (n.active) r.r_out = std::max(r.r_out, rr);
    if (rr < 1e-12) r.p_pole = n.pressure_pa;
    if (n.active && rr <= 0.8 * a_hertz) lumped.emplace_back(rr, n.pressure_pa);
  }
  std::tie(r.p0, r.a_fit) = test::hertz_profile_fit(lumped);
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
      "outermost active %.4e m, u %.4e m, penetration %.2e m\n",
      p_full, s.iterations, static_cast<long long>(s.num_reduced_dofs), r.force, r.p0, r.p_pole, r.a_fit, r.r_out, r.u,
      r.penetration);
  return r;
}

TEST(HertzSphereOnFlat, ContactRadiusAndApproachWithinFivePercentOfHertz) {
  const SphereOnBlockOptions o;
  const SphereOnBlockModel m = make_sphere_on_block(o);
  ASSERT_FALSE(m.slave_faces.empty());
  ASSERT_FALSE(m.master_faces.empty());
  const double e_star =
      o.material.youngs_modulus_pa / (2.0 * (1.0 - o.material.poisson_ratio * o.material.poisson_ratio));
  const double r = o.sphere_radius_m;
  const double a_target = 0.6e-3;
  const double p = 4.0 * e_star * a_target * a_target * a_target / (3.0 * r);
  auto hertz_a = [&](double load) { return std::cbrt(3.0 * load * r / (4.0 * e_star)); };
  const double a1 = hertz_a(p), a8 = hertz_a(8 * p);
  const Measured m1 = run(m, p, o, a1);
  const Measured m8 = run(m, 8 * p, o, a8);
  // Equilibrium: the contact carries the load (the sphere has no other support along z).
  EXPECT_NEAR(m1.force, p, 1e-6 * p);
  EXPECT_NEAR(m8.force, 8 * p, 1e-6 * 8 * p);
  for (const auto& [mm, a, load] : {std::tuple{m1, a1, p}, std::tuple{m8, a8, 8 * p}}) {
    EXPECT_NEAR(mm.a_fit, a, 0.05 * a) << load;
    // Peak pressure from the bodies' stress at the pole (the lumped nodal pressures
    // oscillate: their fitted p0 is 16-18 % high, the pole corner node far low).
    const double p0 = 3.0 * load / (2.0 * std::numbers::pi * a * a);
    EXPECT_NEAR(mm.p_pole_stress_slave, p0, 0.05 * p0) << load;
    EXPECT_NEAR(mm.p_pole_stress_master, p0, 0.05 * p0) << load;
    EXPECT_LE(mm.penetration, 1e-3 * a * a / r);
  }
  const double delta = (8.0 * m1.u - m8.u) / 4.0;
  EXPECT_NEAR(delta, a1 * a1 / r, 0.05 * a1 * a1 / r);
  std::printf("Hertz: a %.4e / %.4e m, p0 %.4e / %.4e Pa; approach from P, 8P: %.4e m vs a^2/R = %.4e m\n", a1, a8,
              3 * p / (2 * std::numbers::pi * a1 * a1), 3 * 8 * p / (2 * std::numbers::pi * a8 * a8), delta,
              a1 * a1 / r);
}

}  // namespace
}  // namespace pkm::mesh
