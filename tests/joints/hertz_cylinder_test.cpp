// The contact solver (fem/contact/contact.hpp) against Hertz line contact: a pin of radius R1 in a
// conforming bore of radius R2 (plane strain slab, half model; tests/support/hertz_models.hpp).
// Closed forms (Johnson, Contact Mechanics, ch. 4, two cylinders, the bore concave):
// 1/R* = 1/R1 - 1/R2, E* = E / (2 (1 - nu^2)), half-width b = sqrt(4 P' R* / (pi E*)),
// peak pressure p0 = 2 P' / (pi b), P' the load per unit length. Valid while b << R1 and
// b << R2 - R1 ... here b / R1 = 0.06 (Persson's conforming solution departs from Hertz
// only at larger b / R). Asserted over three meshes: equilibrium and the penetration within
// 1e-3 b^2 / R* on each; at the finest, the half-width (outermost active node, and the Hertz
// fit of the pin's surface normal stress) and p0 (the same fit) within 5 % and converged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fem/contact/contact.hpp"
#include "hertz_measures.hpp"
#include "tests/support/hertz_models.hpp"

namespace pkm::joints {
namespace {

struct PinLevel {
  double h = 0.0;
  std::int64_t dofs = 0;
  double b_moment = 0.0, b_fit = 0.0, b_outermost = 0.0, p0_fit = 0.0;
};

// One mesh (contact element size h): the contact solved, the checks that hold on any mesh
// asserted (equilibrium, penetration), the Hertz quantities returned.
// eps = 100 E / penalty_h, the same on every mesh (see the sphere's study).
PinLevel pin_level(double h, double penalty_h, double b_target) {
  mesh::testing::PinInBoreOptions o;
  o.contact_element_size_m = h;
  const mesh::testing::PinInBoreModel m = mesh::testing::make_pin_in_bore(o);
  EXPECT_FALSE(m.slave_faces.empty());
  EXPECT_FALSE(m.master_faces.empty());
  EXPECT_FALSE(m.pin_pole_nodes.empty());
  EXPECT_FALSE(m.bore_pole_nodes.empty());
  const double e_star =
      o.material.youngs_modulus_pa / (2.0 * (1.0 - o.material.poisson_ratio * o.material.poisson_ratio));
  const double r_star = 1.0 / (1.0 / o.pin_radius_m - 1.0 / o.bore_radius_m);
  const double p_line = b_target * b_target * std::numbers::pi * e_star / (4.0 * r_star);  // N/m
  const double b = std::sqrt(4.0 * p_line * r_star / (std::numbers::pi * e_star));
  const double p0 = 2.0 * p_line / (std::numbers::pi * b);
  fem::ContactOptions c;
  c.penalty_n_per_m3 = 100.0 * o.material.youngs_modulus_pa / penalty_h;
  c.search_distance_m = 0.5 * o.refine_radius_m;
  c.penetration_tolerance_m = 1e-3 * b * b / r_star;
  const double load = 0.5 * p_line * o.thickness_m;  // half model of a slab of thickness t
  core::Vector6 w = core::Vector6::Zero();
  w(1) = -load;
  const fem::ContactSolution s =
      fem::solve_contact(m.model, fem::LoadCase{"press", {{m.reference, w}}}, m.slave_faces, m.master_faces, c);
  // The contact pressure as the pin's surface normal stress, -sigma_nn (n the pin's outward
  // normal), at its surface nodes; least squares of the Hertz form p^2 = p0^2 (1 - x^2/b^2)
  // over 3 h_c < x < 0.8 b: p0 and b. The nodes within three contact elements of the
  // symmetry plane x = 0 are left out: their nodal stresses (element values extrapolated to
  // the corner of a tet on two boundaries) scatter by +-30 %. The lumped nodal penalty
  // pressures alternate between corner and mid-edge nodes and are not used.
  const double yc = -(o.bore_radius_m - o.pin_radius_m);
  double x_out = 0;
  std::vector<std::pair<double, double>> samples, forces;
  for (const fem::ContactNode& n : s.nodes) {
    const double x = std::abs(n.projection.x());
    if (n.active) x_out = std::max(x_out, x);
    if (n.active) forces.emplace_back(x, n.pressure_pa * n.area_m2);
    if (x < 3.0 * o.contact_element_size_m || x > 0.8 * b) continue;
    const fem::Vec3& xp = m.model.node(n.node).position;
    const fem::Vec3 normal = fem::Vec3(xp.x(), xp.y() - yc, 0.0).normalized();
    samples.emplace_back(x, test::normal_pressure(m.model, normal, {n.node}, s.displacement));
  }
  const auto [p0_fit, b_fit] = test::hertz_profile_fit(samples);
  const double p_pin = test::normal_pressure(m.model, fem::Vec3(0, 1, 0), m.pin_pole_nodes, s.displacement);
  const double p_bore = test::normal_pressure(m.model, fem::Vec3(0, 1, 0), m.bore_pole_nodes, s.displacement);
  std::printf(
      "pin in bore: R1 %.2f mm, R2 %.2f mm, R* %.1f mm, P' %.4g N/m, %d iterations, %lld reduced DOFs\n"
      "  force %.6g N (load %.6g N), half-width: stress fit %.4e m, outermost active node %.4e m, Hertz %.4e m "
      "(%+.2f %%, %+.2f %%)\n"
      "  p0: stress fit %.4e Pa (%+.2f %%), Hertz %.4e Pa; at the pole nodes (not used): pin %.4e Pa, bore %.4e Pa; "
      "penetration %.2e m\n",
      o.pin_radius_m * 1e3, o.bore_radius_m * 1e3, r_star * 1e3, p_line, s.iterations,
      static_cast<long long>(s.num_reduced_dofs), s.normal_force_n, load, b_fit, x_out, b, 100 * (b_fit / b - 1),
      100 * (x_out / b - 1), p0_fit, 100 * (p0_fit / p0 - 1), p0, p_pin, p_bore, s.max_penetration_m);
  // Equilibrium along the load (the contact normals at the pole are along y; the force is
  // the sum of p A over nodes whose normals tilt by at most zone / R2).
  EXPECT_NEAR(s.normal_force_n, load, 1e-3 * load) << h;
  EXPECT_LE(s.max_penetration_m, c.penetration_tolerance_m) << h;
  return {h, s.num_reduced_dofs, test::hertz_radius_from_force_moment(forces, 4.0), b_fit, x_out, p0_fit};
}

// Mesh convergence: contact element size h = 0.04, 0.028, 0.02 mm (ratio sqrt 2; b = 0.3 mm
// spans 7.5, 10.6, 15 elements). At the finest mesh (the default) every quantity within 5 %
// of Hertz, and converged: the last refinement changed each by less than 2 % of its Hertz
// value (the stress fit spans many nodes here, unlike the sphere's single pole node, so
// every measure is held to it). The coarser levels' errors are printed, not asserted.
TEST(HertzPinInBore, HalfWidthAndPeakPressureConvergeToWithinFivePercentOfHertz) {
  const mesh::testing::PinInBoreOptions defaults;
  const double e_star = defaults.material.youngs_modulus_pa /
                        (2.0 * (1.0 - defaults.material.poisson_ratio * defaults.material.poisson_ratio));
  const double r_star = 1.0 / (1.0 / defaults.pin_radius_m - 1.0 / defaults.bore_radius_m);
  const double b = 0.3e-3;
  const double p_line = b * b * std::numbers::pi * e_star / (4.0 * r_star);
  const double p0 = 2.0 * p_line / (std::numbers::pi * b);
  std::vector<PinLevel> levels;
  for (const double h : {0.04e-3, 0.04e-3 / std::sqrt(2.0), 0.02e-3})
    levels.push_back(pin_level(h, defaults.contact_element_size_m, b));
  ASSERT_EQ(levels.back().h, defaults.contact_element_size_m);  // the finest is the default mesh
  const std::vector<test::HertzQuantity<PinLevel>> quantities = {
      {"half-width, force moment", &PinLevel::b_moment, b, true},
      {"half-width, stress fit", &PinLevel::b_fit, b, true},
      {"half-width, outermost active node", &PinLevel::b_outermost, b, true},
      {"p0, stress fit", &PinLevel::p0_fit, p0, true}};
  test::check_hertz_convergence("pin in bore", levels, quantities);
}

}  // namespace
}  // namespace pkm::joints
