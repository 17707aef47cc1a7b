// Contact inside the spherical joint on a coarse mesh (slow: about 7 s in Release, several
// contact solves): the ball pressed into the socket along -z is carried by contact over part
// of the cap, is softer than the bonded joint with the same boundary conditions, responds
// linearly at zero clearance, and with a clearance first travels through it (secant below
// tangent). The "cannot be carried" case is in joint_coarse_test.cpp (fast).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fem/contact/contact.hpp"
#include "joints/joint_contact.hpp"

namespace pkm::joints {
namespace {

constexpr double kPi = std::numbers::pi;

mesh::SphericalJointOptions coarse() {
  mesh::SphericalJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.5e-3;
  return o;
}

TEST(SphericalContact, PressedBallIsCarriedByContactAndIsSofterThanBonded) {
  const mesh::JointMesh j = mesh::mesh_spherical_joint(coarse());
  const fem::Vec3 down(0, 0, -1);
  const auto steps = joint_contact_load_deflection(j, down, {500.0, 1000.0, 2000.0}, JointContactOptions{});
  const double bonded = bonded_stiffness_same_bcs(j, down);
  ASSERT_EQ(steps.size(), 3u);
  std::printf("bonded (rotations held) k = %.6e N/m\n", bonded);
  for (const auto& s : steps) {
    std::printf(
        "F = %g N: deflection %.6e m, secant %.6e, tangent %.6e N/m, %zu of %zu active, %d iterations, "
        "normal force %.3f N, penetration %.3e m\n",
        s.load_n, s.deflection_m, s.secant_n_per_m, s.tangent_n_per_m, s.active_nodes, s.paired_nodes, s.iterations,
        s.normal_force_n, s.max_penetration_m);
    EXPECT_GT(s.deflection_m, 0.0);
    EXPECT_GT(s.active_nodes, 0u);
    EXPECT_LT(s.active_nodes, s.paired_nodes);  // the upper rim opens
    // The normal contact forces' resultant is at least the load; their sum of magnitudes
    // (over a cap) exceeds the axial resultant, never falls short of it.
    EXPECT_GE(s.normal_force_n, s.load_n * (1 - 1e-9));
    EXPECT_LT(s.secant_n_per_m, bonded);  // contact relaxes the bonded interface
    EXPECT_LT(s.max_penetration_m, 1e-7);
  }
  // Zero clearance, conforming surfaces: the active set barely changes with the load, so
  // the response is close to linear.
  EXPECT_NEAR(steps[2].secant_n_per_m, steps[0].secant_n_per_m, 0.05 * steps[0].secant_n_per_m);
  EXPECT_GT(steps[2].tangent_n_per_m, 0.0);
}

TEST(SphericalContact, ClearanceIsTakenUpBeforeTheSocketCarries) {
  const mesh::JointMesh j = mesh::mesh_spherical_joint(coarse());
  const fem::Vec3 down(0, 0, -1);
  JointContactOptions tight, loose;
  loose.clearance_m = 2e-6;
  const auto a = joint_contact_load_deflection(j, down, {1000.0, 2000.0}, tight);
  const auto b = joint_contact_load_deflection(j, down, {1000.0, 2000.0}, loose);
  for (const auto* v : {&a, &b}) {
    for (const auto& s : *v) {
      std::printf("F = %g N: deflection %.6e m, secant %.6e, tangent %.6e N/m, %zu of %zu active, %d iterations\n",
                  s.load_n, s.deflection_m, s.secant_n_per_m, s.tangent_n_per_m, s.active_nodes, s.paired_nodes,
                  s.iterations);
    }
  }
  // The free stud moves through the clearance first: the deflection grows by at least c
  // along the axis (the lowest point of the ball meets the socket after exactly c) ...
  EXPECT_GT(b[0].deflection_m - a[0].deflection_m, 0.9 * loose.clearance_m);
  // ... and the secant stiffness drops, the tangent one much less.
  EXPECT_LT(b[0].secant_n_per_m, a[0].secant_n_per_m);
  EXPECT_GT(b[1].tangent_n_per_m, b[1].secant_n_per_m);
}

// The ball pushed sideways (radial, +x) from every touching node: the set shrinks by about
// half per iteration to a patch, the case the low-rank updates of the Newton matrix
// (fem::ActiveSetMatrix) are for. Solved with and without them (the refactorizing iteration
// is the reference algorithm): the same minimiser (deflection, contact status, every
// displacement) at both loads, in fewer factorizations.
TEST(SphericalContact, LowRankUpdatesGiveTheRefactorizedCurve) {
  const mesh::JointMesh j = mesh::mesh_spherical_joint(coarse());
  const fem::Vec3 d(1, 0, 0);
  const JointContactModel cm = make_joint_contact_model(j, d);
  fem::ContactOptions co = joint_contact_options(j, cm, {});
  fem::ContactProblem updated(cm.joint.model, cm.slave_faces, cm.master_faces, co);
  co.low_rank_updates = false;
  fem::ContactProblem refactorized(cm.joint.model, cm.slave_faces, cm.master_faces, co);
  std::vector<char> start_u, start_r;
  int factorizations_u = 0, factorizations_r = 0;
  long long rows = 0;
  for (const double f : {500.0, 1000.0}) {
    core::Vector6 load = core::Vector6::Zero();
    load.head<3>() = f * d;
    const fem::LoadCase lc{"radial", {{cm.joint.reference, load}}};
    const fem::ContactSolution a = updated.solve(lc, start_u);
    const fem::ContactSolution b = refactorized.solve(lc, start_r);
    factorizations_u += a.factorizations;
    factorizations_r += b.factorizations;
    rows += a.update_rows;
    std::size_t active = 0;
    start_u.clear();
    start_r.clear();
    for (std::size_t i = 0; i < b.nodes.size(); ++i) {
      EXPECT_EQ(a.nodes[i].active, b.nodes[i].active) << "node " << i;
      active += b.nodes[i].active ? 1 : 0;
      start_u.push_back(a.nodes[i].active ? 1 : 0);
      start_r.push_back(b.nodes[i].active ? 1 : 0);
    }
    const double du = (a.displacement - b.displacement).norm() / b.displacement.norm();
    std::printf(
        "F = %g N: %zu of %zu active; low-rank %d iterations, %d factorizations, %lld update rows; refactorized %d "
        "iterations, %d factorizations; |du| / |u| = %.3e\n",
        f, active, b.nodes.size(), a.iterations, a.factorizations, static_cast<long long>(a.update_rows), b.iterations,
        b.factorizations, du);
    EXPECT_LT(du, 1e-9);
    EXPECT_GT(active, 0u);
    EXPECT_LT(2 * active, b.nodes.size());  // a patch: the set did shrink
  }
  EXPECT_GT(rows, 0);  // the updates were used
  EXPECT_LT(factorizations_u, factorizations_r);
}

mesh::RevoluteJointOptions coarse_revolute() {
  mesh::RevoluteJointOptions o;
  o.mesh.element_size_m = 3.0e-3;
  o.mesh.interface_element_size_m = 1.2e-3;
  return o;
}

// The pin press-fitted in the lugs, frictionless in the eye bore: loaded radially along the
// link (-z, the link pushing) and across the clevis (+x), zero clearance. Contact relaxes the
// bonded pin/eye interface, so it is softer than bonded with the same boundary conditions
// (reference rotations and uy held); conforming surfaces at zero clearance keep their active
// set, so the response is linear (the secant does not change with the load).
TEST(RevoluteContact, RadialContactIsLinearAtZeroClearanceAndSofterThanBonded) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  const std::vector<fem::Vec3> dirs{fem::Vec3(0, 0, -1), fem::Vec3(1, 0, 0)};
  const auto curves =
      joint_contact_curves(j, dirs, {"radial_along_link", "radial_across_clevis"}, {500.0, 1000.0, 2000.0}, {});
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& c : curves) {
    std::printf("%s: bonded (same BCs) %.6e N/m, %.1f s\n", c.direction_name.c_str(), c.bonded_n_per_m, c.seconds);
    for (const auto& s : c.steps) {
      std::printf("  F = %g N: deflection %.6e m, secant %.6e, tangent %.6e N/m, %zu of %zu active, %d iterations\n",
                  s.load_n, s.deflection_m, s.secant_n_per_m, s.tangent_n_per_m, s.active_nodes, s.paired_nodes,
                  s.iterations);
      EXPECT_GT(s.active_nodes, 0u);
      EXPECT_LT(s.active_nodes, s.paired_nodes);  // the unloaded side of the bore opens
      EXPECT_GE(s.normal_force_n, s.load_n * (1 - 1e-9));
      EXPECT_LT(s.secant_n_per_m, c.bonded_n_per_m);
      EXPECT_LT(s.max_penetration_m, 1e-7);
    }
    EXPECT_NEAR(c.steps[2].secant_n_per_m, c.steps[0].secant_n_per_m, 1e-3 * c.steps[0].secant_n_per_m);
    // Warm start: the active set of the previous load is the answer, one solve confirms it,
    // with the previous load's factor (the same set: the same matrix).
    EXPECT_EQ(c.steps[2].iterations, 1);
    EXPECT_EQ(c.steps[2].factorizations, 0);
    EXPECT_EQ(c.steps[2].update_rows, 0);
    EXPECT_TRUE(c.steps[0].factorizations >= 1 || c.steps[0].update_rows > 0);  // the first load did change the set
  }
  // The same bonded value from the bonded model condensed on its own.
  EXPECT_NEAR(bonded_stiffness_same_bcs(j, dirs[0]), curves[0].bonded_n_per_m, 1e-9 * curves[0].bonded_n_per_m);
}

// A radial clearance c: the free eye first travels through the clearance (rigid travel c
// along the load), then the pin bears on a patch narrower than the conforming half-bore, so
// the curve lies to the right of the zero-clearance one by at least c (a closed-form lower
// bound), and by about c: the band 2 c above is a sanity bound, not a theorem; the tangent
// stays below the zero-clearance stiffness (a smaller patch). (At a load of 1 N the patch is
// a single row of nodes whose normals cannot hold the eye across the load, and the active set
// does not settle: a fem::ContactError, not a stiffness.)
TEST(RevoluteContact, AClearanceShiftsTheCurveByAboutTheClearance) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  const fem::Vec3 d(0, 0, -1);
  JointContactOptions loose;
  loose.clearance_m = 5e-6;
  const auto a = joint_contact_load_deflection(j, d, {1000.0, 2000.0}, {});
  const auto b = joint_contact_load_deflection(j, d, {1000.0, 2000.0}, loose);
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf(
        "F = %g N: deflection %.6e (c = 0) / %.6e m (c = 5 um), shift %.4f c; %zu / %zu active; tangent %.4e / %.4e\n",
        a[i].load_n, a[i].deflection_m, b[i].deflection_m, (b[i].deflection_m - a[i].deflection_m) / loose.clearance_m,
        a[i].active_nodes, b[i].active_nodes, a[i].tangent_n_per_m, b[i].tangent_n_per_m);
    EXPECT_GT(b[i].deflection_m - a[i].deflection_m, loose.clearance_m);
    EXPECT_LT(b[i].deflection_m - a[i].deflection_m, 2.0 * loose.clearance_m);
    EXPECT_LT(b[i].secant_n_per_m, a[i].secant_n_per_m);
  }
  EXPECT_LT(b[1].tangent_n_per_m, a[1].tangent_n_per_m);
  EXPECT_LT(b[1].active_nodes, a[1].active_nodes);
}

// A light load on a clearance: the free eye must cross the clearance and settle on a narrow
// patch. Before the energy line search (fem/contact/contact.cpp) the plain active-set iteration
// swung between ~20 and ~300 active nodes here and gave up ("did not settle", c = 2 um at 1 N
// across the clevis). Now a stiffness, within the closed-form lower bound of the rigid
// travel (deflection > c) and the bonded bound with the same supports, the contact carrying
// the load. The lightest load is 2 N: the reference node's stabilising spring (210 N/m)
// carries about k c / F of it (5e-4 at c = 5 um), which joint_contact_curves subtracts.
TEST(RevoluteContact, ALightLoadOnAClearanceSettlesWithinTheBounds) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  const std::vector<fem::Vec3> dirs = {fem::Vec3(0, 0, -1), fem::Vec3(1, 0, 0)};
  for (const double c : {2e-6, 5e-6}) {
    JointContactOptions loose;
    loose.clearance_m = c;
    for (const auto& d : dirs) {
      const double bonded = bonded_stiffness_same_bcs(j, d);
      const auto steps = joint_contact_load_deflection(j, d, {2.0, 250.0, 500.0}, loose);
      for (const auto& s : steps) {
        std::printf(
            "c = %.0f um, d = (%g, %g, %g), F = %g N: deflection %.6e m, secant %.4e, bonded %.4e N/m, %zu / %zu "
            "active, %d iterations\n",
            c * 1e6, d.x(), d.y(), d.z(), s.load_n, s.deflection_m, s.secant_n_per_m, bonded, s.active_nodes,
            s.paired_nodes, s.iterations);
        EXPECT_GT(s.deflection_m, c);  // the rigid travel through the clearance
        EXPECT_LT(s.secant_n_per_m, bonded);
        EXPECT_GE(s.normal_force_n, (s.load_n - s.spring_force_n) * (1 - 1e-9));  // the contact carries the rest
        EXPECT_LT(s.max_penetration_m, 1e-7);
      }
    }
  }
}

// An axial load (along the pin, +y) slides the frictionless eye across its axial play g onto
// the facing lug's inner face (the thrust face) at the default mesh. Closed forms: the paired
// eye nodes on that side cover the overlap of the eye's side face and the lug face, the ring
// pi (r_l^2 - r_p^2) (equal outer radii), to within the tributary-area quantisation along the
// part of its rim where the eye's face runs on past the lug (the upper half circle, length
// pi r_l, at most half an element of the unrefined size h either way); without the edge filter
// the nodes of the eye's arm within the search distance (2 h_interface + g) of the lug's edge
// would pair too. Equilibrium: the held reference DOFs (ux, uz, rotations) cannot carry a
// force along y, so the thrust face carries the load less the weak spring's k delta share.
// Every deflection exceeds the play g (the rigid slide), only the face the load pushes onto
// is active, and the tangent lies below the beam-theory bound of two rigidly tied lugs.
TEST(RevoluteContact, AnAxialLoadCrossesThePlayOntoTheFacingLugFace) {
  const mesh::RevoluteJointOptions o;
  const mesh::JointMesh j = mesh::mesh_revolute_joint(o);
  const fem::Vec3 d(0, 1, 0);
  const JointContactModel cm = make_joint_contact_model(j, d);
  EXPECT_EQ(cm.layout.interface, JointContactInterface::eye_on_lug_face);
  EXPECT_NEAR(cm.initial_separation_m, o.axial_gap_m, 1e-12);
  const double rl = 0.5 * o.lug_outer_diameter_m, rp = 0.5 * o.pin_diameter_m;
  const double face_y = 0.5 * o.eye_thickness_m;
  {
    const fem::ContactOptions co = joint_contact_options(j, cm, {});
    EXPECT_LT(co.max_tangential_offset_m, 0.1 * o.mesh.interface_element_size_m);
    const fem::ContactProblem p(cm.joint.model, cm.slave_faces, cm.master_faces, co);
    double area_pos = 0.0, area_neg = 0.0;
    for (const auto& n : p.paired_nodes()) {
      const double y = cm.joint.model.node(n.node).position.y();
      EXPECT_NEAR(std::abs(y), face_y, 1e-9);
      EXPECT_NEAR(std::abs(n.normal.y()), 1.0, 1e-9);
      EXPECT_NEAR(n.initial_gap_m, o.axial_gap_m, 1e-9);
      (y > 0 ? area_pos : area_neg) += n.area_m2;
    }
    const double ring = kPi * (rl * rl - rp * rp);
    const double band = kPi * rl * 0.5 * o.mesh.element_size_m;
    std::printf("thrust face: paired area +y %.4f mm^2, -y %.4f mm^2, overlap ring %.4f mm^2 (bound +-%.2f mm^2)\n",
                area_pos * 1e6, area_neg * 1e6, ring * 1e6, band * 1e6);
    EXPECT_NEAR(area_pos, ring, band);
    EXPECT_NEAR(area_neg, ring, band);
  }
  const auto curves = joint_contact_curves(j, {d}, {"axial"}, {250.0, 625.0, 1000.0}, {});
  ASSERT_EQ(curves.size(), 1u);
  const auto& c = curves.front();
  EXPECT_FALSE(c.bonded_is_bound);
  const double t = o.lug_thickness_m, b = o.lug_outer_diameter_m, l = o.lug_height_m, e = 210e9;
  const double two_cantilevers = 2 * 3 * e * (b * t * t * t / 12) / (l * l * l);
  for (const auto& s : c.steps) {
    std::printf(
        "F = %g N: deflection %.6e m (play %.3e), secant %.4e, tangent %.4e N/m (two lug cantilevers, Euler-Bernoulli: "
        "%.4e), %zu of %zu active, normal force %.4f N, %d iterations\n",
        s.load_n, s.deflection_m, o.axial_gap_m, s.secant_n_per_m, s.tangent_n_per_m, two_cantilevers, s.active_nodes,
        s.paired_nodes, s.normal_force_n, s.iterations);
    EXPECT_GT(s.deflection_m, o.axial_gap_m);
    // The thrust face carries the load, less the stabilising spring's share k delta.
    EXPECT_NEAR(s.normal_force_n, s.load_n - s.spring_force_n, 1e-6 * s.load_n);
    EXPECT_NEAR(s.spring_force_n, stabilising_spring(j)(0, 0) * s.deflection_m, 1e-12);
    EXPECT_LT(s.max_penetration_m, 1e-7);
    EXPECT_GT(s.active_nodes, 0u);
    EXPECT_LE(2 * s.active_nodes, s.paired_nodes);  // one face of two
  }
  // An upper bound on the thrust-face tangent: the two lugs as clamped Euler-Bernoulli
  // cantilevers loaded at the pin height and tied by a rigid pin (the FE lug is softer: shear,
  // the bore, the base, the contact patch). The lower end of the band (a quarter of it) is a
  // sanity bound, not a theorem.
  const double tangent = c.steps.back().tangent_n_per_m;
  EXPECT_LT(tangent, two_cantilevers);
  EXPECT_GT(tangent, 0.25 * two_cantilevers);
}

// The active set of a coarser mesh as the start of a finer mesh's first load (a warm start
// across meshes, as pkmfem joints does from one contact level to the next): the same
// minimiser (the curve to rounding) and the same numbers of active nodes. The iterations are printed, not
// bounded: the start only changes how many the convex energy's descent takes, and a coarser
// mesh's set is not always the nearer one (here: more along the link, fewer across).
TEST(RevoluteContact, StartingFromACoarserMeshsActiveSetGivesTheSameCurve) {
  mesh::RevoluteJointOptions coarser = coarse_revolute();
  coarser.mesh.element_size_m = 4.0e-3;
  coarser.mesh.interface_element_size_m = 2.0e-3;
  const mesh::JointMesh a = mesh::mesh_revolute_joint(coarser), b = mesh::mesh_revolute_joint(coarse_revolute());
  const std::vector<fem::Vec3> dirs{fem::Vec3(0, 0, -1), fem::Vec3(1, 0, 0)};
  const std::vector<std::string> names{"along", "across"};
  const std::vector<double> loads{500.0, 1000.0};
  const auto from = joint_contact_curves(a, dirs, names, loads, {});
  std::vector<ContactStatusPoints> start;
  for (const auto& c : from) start.push_back(c.first_step_status);
  const auto cold = joint_contact_curves(b, dirs, names, loads, {});
  const auto warm = joint_contact_curves(b, dirs, names, loads, {}, -1, nullptr, &start);
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    int n_cold = 0, n_warm = 0;
    for (std::size_t i = 0; i < loads.size(); ++i) {
      EXPECT_NEAR(warm[k].steps[i].deflection_m, cold[k].steps[i].deflection_m, 1e-9 * cold[k].steps[i].deflection_m);
      EXPECT_EQ(warm[k].steps[i].active_nodes, cold[k].steps[i].active_nodes);
      n_cold += cold[k].steps[i].iterations;
      n_warm += warm[k].steps[i].iterations;
    }
    std::printf("%s: %d iterations from the touching set, %d from the coarser mesh's set\n", names[k].c_str(), n_cold,
                n_warm);
  }
  const std::vector<ContactStatusPoints> wrong(1);
  EXPECT_THROW((void)joint_contact_curves(b, dirs, names, loads, {}, -1, nullptr, &wrong), std::invalid_argument);
}

TEST(RevoluteContact, AnObliqueLoadIsRefusedNotSolved) {
  const mesh::JointMesh j = mesh::mesh_revolute_joint(coarse_revolute());
  try {
    (void)joint_contact_load_deflection(j, fem::Vec3(0, 1, 1), {1000.0}, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("neither radial"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkm::joints
