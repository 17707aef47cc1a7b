// Frictionless penalty contact (fem/contact/contact.hpp) between two structured tet10 blocks stacked
// along z across a gap, in a state of uniaxial stress: small and fast (no Gmsh; runs in the
// sanitizer build). Symmetry planes x = 0 and y = 0 (ux, uy held there, frictionless like the
// contact), the lower block's bottom held in uz, a uniform pressure p on the upper block's
// top face (consistent tri6 loads: A/3 on each mid-edge node, 0 on the corners).
//
// Closed form (homogeneous uniaxial stress sigma = -p in both blocks of height L): the top
// face moves down by the gap g, twice p L / E, and the penalty penetration p / eps; the
// contact pressure averages p (equilibrium). The contact's lumped tributary weights (corners
// A/12, mid-edge nodes A/4 of each face) differ from the consistent weights of a uniform
// pressure (0, A/3): a self-equilibrated nodal system at the interface, which adds a little
// compliance that vanishes with the interface element size (the first test).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>

#include "fem/contact/contact.hpp"
#include "fem/contact/contact_geometry.hpp"
#include "fem/contact/contact_shape_derivative.hpp"
#include "test_support.hpp"

namespace pkm::fem {
namespace {

using test::steel;

// A structured tet10 block [x0,x1] x [y0,y1] x [z0,z1] of n[0] x n[1] x n[2] cells, six Kuhn
// tetrahedra per cell; the tet10 nodes are the points of the doubled lattice (mid-edge nodes
// at odd indices), shared within the block.
struct Block {
  std::map<std::array<int, 3>, NodeId> nodes;  // doubled-lattice index -> node
  std::array<double, 3> lo{}, hi{};
  std::array<int, 3> n{};
};

// `place` (when given) moves each lattice point to its node's position: a morphed block of the same topology.
using Placement = std::function<Vec3(const Vec3&)>;

Block add_block(Model& m, int material, std::array<double, 3> lo, std::array<double, 3> hi, std::array<int, 3> n,
                const Placement& place = {}) {
  Block b{{}, lo, hi, n};
  auto node = [&](std::array<int, 3> q) {
    auto it = b.nodes.find(q);
    if (it != b.nodes.end()) return it->second;
    Vec3 p = Vec3::Zero();
    for (std::size_t c = 0; c < 3; ++c) p(static_cast<Eigen::Index>(c)) = lo[c] + (hi[c] - lo[c]) * q[c] / (2.0 * n[c]);
    const NodeId id = m.add_node(place ? place(p) : p, 3);
    b.nodes.emplace(q, id);
    return id;
  };
  constexpr std::array<std::array<int, 4>, 6> kuhn{
      {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
  constexpr std::array<std::array<int, 3>, 8> hex{
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  constexpr std::array<std::array<int, 2>, 6> edges{{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& t : kuhn) {
          std::array<std::array<int, 3>, 4> v{};
          for (std::size_t a = 0; a < 4; ++a) {
            const auto& h = hex[static_cast<std::size_t>(t[a])];
            v[a] = {2 * (i + h[0]), 2 * (j + h[1]), 2 * (k + h[2])};
          }
          auto pos = [&](std::size_t a) { return m.node(node(v[a])).position; };
          if ((pos(1) - pos(0)).cross(pos(2) - pos(0)).dot(pos(3) - pos(0)) < 0) std::swap(v[1], v[2]);
          std::vector<NodeId> ns;
          for (const auto& c : v) ns.push_back(node(c));
          for (const auto& e : edges) {
            const auto &a = v[static_cast<std::size_t>(e[0])], &c = v[static_cast<std::size_t>(e[1])];
            ns.push_back(node({(a[0] + c[0]) / 2, (a[1] + c[1]) / 2, (a[2] + c[2]) / 2}));
          }
          m.add_solid(SolidType::Tet10, material, ns);
        }
  return b;
}

// The block's nodes on the face where lattice coordinate `axis` is at its `high` end.
std::vector<NodeId> face_nodes(const Block& b, int axis, bool high) {
  std::vector<NodeId> out;
  const int at = high ? 2 * b.n[static_cast<std::size_t>(axis)] : 0;
  for (const auto& [q, id] : b.nodes)
    if (q[static_cast<std::size_t>(axis)] == at) out.push_back(id);
  return out;
}

struct Stack {
  Model model;
  Block lower, upper;
  std::vector<SurfaceFace> slave, master;
  LoadCase load;
  double force = 0.0;
};

// Lower block [0, a] x [0, a] x [0, L], upper block [0, w] x [0, a] x [L + g, 2 L + g]
// (w > a: the upper block overhangs the lower one along x), pressure p on the upper top.
std::unique_ptr<Stack> make_stack(double a, double w, double length, double gap, double p, std::array<int, 3> nl,
                                  std::array<int, 3> nu, const Placement& place = {}) {
  auto s = std::make_unique<Stack>();
  Model& m = s->model;
  const int mat = m.add_solid_material(steel());
  s->lower = add_block(m, mat, {0, 0, 0}, {a, a, length}, nl, place);
  s->upper = add_block(m, mat, {0, 0, length + gap}, {w, a, 2 * length + gap}, nu, place);
  std::map<NodeId, DofMask> held;
  for (const Block* b : {&s->lower, &s->upper}) {
    for (NodeId n : face_nodes(*b, 0, false)) held[n] |= 0b001;
    for (NodeId n : face_nodes(*b, 1, false)) held[n] |= 0b010;
  }
  for (NodeId n : face_nodes(s->lower, 2, false)) held[n] |= 0b100;
  for (const auto& [n, mask] : held) m.add_support(n, mask);
  s->slave = boundary_faces(m, face_nodes(s->upper, 2, false));
  s->master = boundary_faces(m, face_nodes(s->lower, 2, true));
  // Consistent loads of a uniform pressure on flat tri6 faces: A/3 on each mid-edge node.
  std::map<NodeId, double> fz;
  for (const SurfaceFace& f : boundary_faces(m, face_nodes(s->upper, 2, true))) {
    const Vec3 x0 = m.node(f[0]).position;
    const double area = 0.5 * (m.node(f[1]).position - x0).cross(m.node(f[2]).position - x0).norm();
    for (std::size_t i = 3; i < 6; ++i) fz[f[i]] -= p * area / 3.0;
  }
  s->load.name = "pressure";
  for (const auto& [n, f] : fz) {
    s->load.loads.push_back({n, (Vector6() << 0, 0, f, 0, 0, 0).finished()});
    s->force -= f;
  }
  return s;
}

ContactOptions options(double h) {
  ContactOptions o;
  o.penalty_n_per_m3 = 100.0 * steel().youngs_modulus_pa / h;
  o.search_distance_m = 2.0 * h;
  o.penetration_tolerance_m = 1e-6;
  return o;
}

// The mean downward displacement of the upper top face and the extreme nodal pressures, for
// interface meshes n times finer in-plane than 3 x 3 (lower) and 2 x 2 (upper) cells.
struct StackResult {
  double top_m = 0.0, closed_form_m = 0.0, elastic_m = 0.0;
};
StackResult solve_stack(int n) {
  const double a = 0.01, length = 0.01, gap = 1e-4, p = 50e6;
  const auto s = make_stack(a, a, length, gap, p, {3 * n, 3 * n, 3}, {2 * n, 2 * n, 3});  // non-matching interface
  const double h = a / (2.0 * 3 * n);  // the sub-triangle edge of the master
  const ContactOptions o = options(h);
  const ContactSolution sol = solve_contact(s->model, s->load, s->slave, s->master, o);
  const DofMap dofs(s->model);
  EXPECT_NEAR(s->force, p * a * a, 1e-9 * p * a * a);
  EXPECT_NEAR(sol.normal_force_n, s->force, 1e-9 * s->force);  // equilibrium: the contact carries it all
  double area = 0.0, pmin = 1e300, pmax = 0.0;
  for (const auto& c : sol.nodes) {
    EXPECT_TRUE(c.active);
    area += c.area_m2;
    pmin = std::min(pmin, c.pressure_pa);
    pmax = std::max(pmax, c.pressure_pa);
  }
  EXPECT_NEAR(area, a * a, 1e-12 * a * a);
  EXPECT_LT(sol.max_penetration_m, o.penetration_tolerance_m);
  StackResult r;
  r.elastic_m = 2 * p * length / steel().youngs_modulus_pa;
  r.closed_form_m = gap + r.elastic_m + p / o.penalty_n_per_m3;
  const auto top = face_nodes(s->upper, 2, true);
  for (NodeId t : top) r.top_m -= sol.displacement(dofs.dof(t, 2)) / static_cast<double>(top.size());
  std::printf(
      "n = %d: top face moves %.9e m (closed form %.9e: gap %.3e + elastic %.6e + penetration %.3e); excess %.3e "
      "of the elastic part; nodal pressure %.4g..%.4g MPa (p = %.4g MPa); %d iterations\n",
      n, r.top_m, r.closed_form_m, gap, r.elastic_m, p / o.penalty_n_per_m3, (r.top_m - r.closed_form_m) / r.elastic_m,
      pmin * 1e-6, pmax * 1e-6, p * 1e-6, sol.iterations);
  return r;
}

// The lumped weights' self-equilibrated difference from the consistent traction is felt
// within about an element of the interface: the top face moves a little more than the closed
// form (measured: 2.8 %, 0.94 %, 0.45 % of the elastic shortening for n = 1, 2, 3, an order of
// about 1.6), and the excess vanishes with the interface element size, at least linearly
// (asserted). The nodal pressures oscillate about p (the known scatter of lumped
// node-to-surface contact on quadratic faces): printed, not asserted.
TEST(ContactBlocks, StackedBlocksInUniaxialStressConvergeToTheClosedForm) {
  const StackResult coarse = solve_stack(1), fine = solve_stack(2);
  const double e1 = (coarse.top_m - coarse.closed_form_m) / coarse.elastic_m;
  const double e2 = (fine.top_m - fine.closed_form_m) / fine.elastic_m;
  EXPECT_GT(e1, 0.0);
  EXPECT_GT(e2, 0.0);
  EXPECT_LT(e2, 0.5 * e1);  // at least first order in h
  EXPECT_LT(e1, 0.05);      // and small already on the coarse mesh
}

// The upper block overhangs the lower one (w = 1.5 a). Only the nodes of the upper block's
// bottom face over the lower block (x <= a) may pair; the edge filter drops the others, which
// the closest-point pairing alone would pair with the lower block's edge. All the load still
// passes through the paired nodes.
TEST(ContactBlocks, TheEdgeFilterPairsOnlyTheNodesOverTheMasterFace) {
  const double a = 0.01, w = 0.015, length = 0.01, gap = 1e-4, p = 20e6;
  const auto s = make_stack(a, w, length, gap, p, {2, 2, 2}, {3, 2, 2});  // upper grid lines at x = 0, 5, 10, 15 mm
  const double h = a / 2 / 2;
  ContactOptions o = options(h);
  o.search_distance_m = gap + 2.0 * h;
  std::size_t over = 0, beyond = 0;
  for (const auto& [q, id] : s->upper.nodes) {
    if (q[2] != 0) continue;
    (s->model.node(id).position.x() <= a + 1e-12 ? over : beyond) += 1;
  }
  const ContactProblem all(s->model, s->slave, s->master, o);
  o.max_tangential_offset_m = 1e-3 * h;
  const ContactProblem filtered(s->model, s->slave, s->master, o);
  std::printf("upper bottom face: %zu nodes over the lower block, %zu beyond; paired %zu unfiltered, %zu filtered\n",
              over, beyond, all.paired_nodes().size(), filtered.paired_nodes().size());
  EXPECT_GT(all.paired_nodes().size(), over);  // without the filter the overhang pairs with the edge
  EXPECT_EQ(filtered.paired_nodes().size(), over);
  for (const auto& n : filtered.paired_nodes()) EXPECT_LE(s->model.node(n.node).position.x(), a + 1e-12);
  ContactOptions bad = o;
  bad.max_tangential_offset_m = 0.0;
  EXPECT_THROW(validate(bad), InputError);
  // The upper block tilts a little about its edge over x = a (it is held by the contact and
  // the symmetry planes only); the contact still carries the whole load.
  o.penetration_tolerance_m = 1e-5;
  const ContactSolution sol = solve_contact(s->model, s->load, s->slave, s->master, o);
  EXPECT_NEAR(sol.normal_force_n, s->force, 1e-9 * s->force);
}

// The tilting overhang of the low-rank and frozen-set tests: the upper block (6 x 4 x 2 cells)
// overhangs the lower one (4 x 4 x 2) along x, pressed at 20 MPa, the edge filter on; it tilts
// about the lower block's edge, so some interface nodes are in contact and some are not.
struct TiltingOverhang {
  std::unique_ptr<Stack> stack;
  ContactOptions options;
};
TiltingOverhang tilting_overhang() {
  const double a = 0.01, w = 0.015, length = 0.01, gap = 1e-4, p = 20e6;
  TiltingOverhang t{make_stack(a, w, length, gap, p, {4, 4, 2}, {6, 4, 2}), options(a / 4 / 2)};
  t.options.search_distance_m = gap + a / 4;
  t.options.max_tangential_offset_m = 1e-6;
  t.options.penetration_tolerance_m = 1e-5;
  return t;
}

// The same tilting overhang solved with and without low-rank updates of the Newton matrix
// (fem::ActiveSetMatrix): the same minimiser (displacements and contact status), and the
// updated solve, which does update (rows solved), never factorizes more. An independent check
// of the update path, as the refactorizing iteration is the reference algorithm.
TEST(ContactBlocks, LowRankUpdatesGiveTheRefactorizedSolution) {
  const TiltingOverhang overhang = tilting_overhang();
  const Stack* s = overhang.stack.get();
  const ContactOptions& o = overhang.options;
  ContactOptions reference = o;
  reference.low_rank_updates = false;
  const ContactSolution updated = solve_contact(s->model, s->load, s->slave, s->master, o);
  const ContactSolution refactorized = solve_contact(s->model, s->load, s->slave, s->master, reference);
  std::size_t active = 0;
  for (const auto& n : refactorized.nodes) active += n.active ? 1 : 0;
  std::printf(
      "low-rank: %d iterations, %d factorizations, %lld update rows; refactorized: %d iterations, %d "
      "factorizations; %zu of %zu nodes active; |du| / |u| = %.3e\n",
      updated.iterations, updated.factorizations, static_cast<long long>(updated.update_rows), refactorized.iterations,
      refactorized.factorizations, active, refactorized.nodes.size(),
      (updated.displacement - refactorized.displacement).norm() / refactorized.displacement.norm());
  EXPECT_GT(refactorized.factorizations, 1);  // the set does change: the comparison means something
  EXPECT_GT(active, 0u);
  EXPECT_LT(active, refactorized.nodes.size());
  EXPECT_LT((updated.displacement - refactorized.displacement).norm(), 1e-9 * refactorized.displacement.norm());
  ASSERT_EQ(updated.nodes.size(), refactorized.nodes.size());
  for (std::size_t i = 0; i < updated.nodes.size(); ++i)
    EXPECT_EQ(updated.nodes[i].active, refactorized.nodes[i].active);
  EXPECT_LE(updated.factorizations, refactorized.factorizations);
  EXPECT_GT(updated.update_rows, 0);  // the update path was taken
  EXPECT_EQ(refactorized.update_rows, 0);
}

// Several interfaces in one problem (fem::ContactInterface). The stack's interface split in two
// at x = a/2, slave and master halves each an interface of their own with the same options: the
// solution of the whole to rounding (a seam node pairs in both halves with its two tributary
// areas, the same springs). And a negative clearance of minus the gap: the play taken up, so the
// closed stack's field moved by the gap (linear once closed: the same active set), and the
// refusal of a clearance that closes more than the search distance.
TEST(ContactBlocks, TwoInterfacesOfTheHalvesAreTheWholeAndANegativeClearanceTakesUpThePlay) {
  const double a = 0.01, length = 0.01, gap = 1e-4, p = 50e6;
  const auto s = make_stack(a, a, length, gap, p, {4, 4, 2}, {2, 2, 2});
  const double h = a / 8;
  ContactOptions o = options(h);
  o.search_distance_m = gap + 2.0 * h;
  auto half = [&](const std::vector<SurfaceFace>& faces, bool low) {
    std::vector<SurfaceFace> out;
    for (const SurfaceFace& f : faces) {
      const double x =
          (s->model.node(f[0]).position.x() + s->model.node(f[1]).position.x() + s->model.node(f[2]).position.x()) / 3;
      if ((x < 0.5 * a) == low) out.push_back(f);
    }
    return out;
  };
  const auto slave_low = half(s->slave, true), slave_high = half(s->slave, false);
  const auto master_low = half(s->master, true), master_high = half(s->master, false);
  const ContactSolution whole = solve_contact(s->model, s->load, s->slave, s->master, o);
  const std::array<ContactInterface, 2> halves{
      ContactInterface{slave_low, master_low, 0.0, o.search_distance_m, o.max_tangential_offset_m},
      ContactInterface{slave_high, master_high, 0.0, o.search_distance_m, o.max_tangential_offset_m}};
  ContactProblem split(s->model, halves, o);
  const ContactSolution two = split.solve(s->load);
  const double du = (two.displacement - whole.displacement).norm() / whole.displacement.norm();
  std::printf("two halves: %zu paired nodes (whole %zu), |du| / |u| = %.3e, normal force %.9e (whole %.9e) N\n",
              two.nodes.size(), whole.nodes.size(), du, two.normal_force_n, whole.normal_force_n);
  EXPECT_GT(two.nodes.size(), whole.nodes.size());  // the seam's nodes pair in both halves
  EXPECT_LT(du, 1e-10);
  EXPECT_NEAR(two.normal_force_n, whole.normal_force_n, 1e-9 * whole.normal_force_n);

  // The play taken up: every displacement of the upper block less the gap, the lower block's
  // the same.
  const std::array<ContactInterface, 1> closed{
      ContactInterface{s->slave, s->master, -gap, o.search_distance_m, o.max_tangential_offset_m}};
  ContactProblem taken_up(s->model, closed, o);
  const ContactSolution t = taken_up.solve(s->load);
  const DofMap dofs(s->model);
  double worst = 0.0;
  for (const Block* b : {&s->lower, &s->upper}) {
    const double shift = b == &s->upper ? gap : 0.0;
    for (const auto& [q, id] : b->nodes)
      for (int c = 0; c < 3; ++c) {
        const double expected = whole.displacement(dofs.dof(id, c)) + (c == 2 ? shift : 0.0);
        worst = std::max(worst, std::abs(t.displacement(dofs.dof(id, c)) - expected));
      }
  }
  std::printf("play taken up: largest difference from the closed stack moved by the gap %.3e m\n", worst);
  EXPECT_LT(worst, 1e-12);
  const std::array<ContactInterface, 1> too_far{
      ContactInterface{s->slave, s->master, -o.search_distance_m, o.search_distance_m, o.max_tangential_offset_m}};
  EXPECT_THROW(ContactProblem(s->model, too_far, o), InputError);
}

// The frozen set's increment (ContactProblem::frozen_set_increment) against the difference of
// two contact solves: the tilting overhang (a set with nodes in and out of contact) at a load and
// at 1.001 of it, the second solved from the first's set, which it keeps: the increment's
// displacements and gap increments are the difference's, over 1e-3 of the load. The difference
// carries both solves' errors (a low-rank update's solve is refined to 1e-9 of the solution, the
// bar of LowRankUpdatesGiveTheRefactorizedSolution): bar 2e-9 of the largest displacement and
// gap of the solution, where an increment that kept the gaps' constant parts, or another set,
// would be off by the order of the increment itself, 1e-3 of them. The flags must be one per
// paired node.
TEST(ContactBlocks, TheFrozenSetIncrementIsTheDifferenceOfTwoSolvesThatKeepTheSet) {
  const TiltingOverhang overhang = tilting_overhang();
  const Stack* s = overhang.stack.get();
  ContactProblem problem(s->model, s->slave, s->master, overhang.options);
  const ContactSolution s0 = problem.solve(s->load);
  std::vector<char> set;
  for (const auto& n : s0.nodes) set.push_back(n.active ? 1 : 0);
  const auto active = static_cast<std::size_t>(std::count(set.begin(), set.end(), 1));
  ASSERT_GT(active, 0u);
  ASSERT_LT(active, set.size());
  LoadCase more = s->load, step = s->load;
  for (auto& l : more.loads) l.load *= 1.001;
  for (auto& l : step.loads) l.load *= 0.001;
  const ContactSolution s1 = problem.solve(more, set);
  for (std::size_t i = 0; i < set.size(); ++i) ASSERT_EQ(s1.nodes[i].active, set[i] != 0) << "node " << i;
  const ContactSolution inc = problem.frozen_set_increment(step, set);
  const Eigen::VectorXd difference = s1.displacement - s0.displacement;
  const double du = (inc.displacement - difference).cwiseAbs().maxCoeff() / s1.displacement.cwiseAbs().maxCoeff();
  double dg = 0.0, g_scale = 0.0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    dg = std::max(dg, std::abs(inc.nodes[i].gap_m - (s1.nodes[i].gap_m - s0.nodes[i].gap_m)));
    g_scale = std::max(g_scale, std::abs(s1.nodes[i].gap_m));
    EXPECT_EQ(inc.nodes[i].active, set[i] != 0);
  }
  std::printf(
      "frozen-set increment vs two solves: %zu of %zu nodes active; displacements %.2e, gaps %.2e of the solution's "
      "largest\n",
      active, set.size(), du, dg / g_scale);
  EXPECT_LT(du, 2e-9);
  EXPECT_LT(dg, 2e-9 * g_scale);
  EXPECT_THROW((void)problem.frozen_set_increment(step, std::vector<char>(set.size() + 1, 1)), InputError);
}

// A conforming interface (the blocks' in-plane meshes equal, no gap: every slave node at a master
// vertex, at distance zero to rounding from each sub-triangle around it) keeps its pairing when
// the nodes move a little: each node's master sub-triangle is the same on the stack morphed by
// s V, s = +-1e-9 to 1e-7 of the size, V curving the interface, as the pairing's ties go to the
// first candidate (contact.hpp). Rounding would otherwise pick a different sub-triangle around
// the vertex under such motions.
TEST(ContactBlocks, AConformingInterfaceKeepsItsPairingUnderASmallMotion) {
  const double a = 0.01, length = 0.01;
  auto velocity = [&](const Vec3& x) -> Vec3 {
    const Vec3 r = x / a;
    return Vec3(0.3 * r.x() * r.y() + 0.1 * r.z(), -0.2 * r.x() + 0.15 * r.y() * r.y(),
                0.25 * r.x() * r.x() - 0.1 * r.y() * r.z() + 0.2 * r.x() * r.y()) *
           a;
  };
  auto pairing = [&](double s) {
    const auto st = make_stack(a, a, length, 0.0, 1e6, {3, 3, 1}, {3, 3, 1},
                               [&](const Vec3& x) -> Vec3 { return x + s * velocity(x); });
    ContactOptions o = options(a / 6);
    const ContactProblem p(st->model, st->slave, st->master, o);
    std::vector<std::pair<NodeId, std::array<NodeId, 3>>> out;
    for (const ContactNode& n : p.paired_nodes()) out.emplace_back(n.node, n.master);
    return out;
  };
  const auto base = pairing(0.0);
  ASSERT_EQ(base.size(), 49u);  // the 7 x 7 nodes of the 3 x 3 tet10 face grid
  for (const double s : {1e-9, -1e-9, 1e-8, 1e-7}) {
    const auto moved = pairing(s * a);
    ASSERT_EQ(moved.size(), base.size()) << "s = " << s;
    int changed = 0;
    for (std::size_t i = 0; i < base.size(); ++i) changed += moved[i] != base[i] ? 1 : 0;
    EXPECT_EQ(changed, 0) << "s = " << s << ": nodes paired with another sub-triangle";
  }
}

// The rate of the closest point's weights (contact_geometry::closest_on_triangle_rate) against
// central differences of closest_on_triangle along random velocities, for points whose closest
// point is inside the triangle, on each edge and at each corner (the corner's rate is zero).
// h = 1e-6 of the triangle's size: truncation ~1e-12, rounding ~1e-10 of the weights.
TEST(ContactGeometry, TheClosestPointsWeightRatesAreCentralDifferencesInsideOnTheEdgesAndAtTheCorners) {
  using contact_geometry::closest_on_triangle;
  using contact_geometry::closest_on_triangle_rate;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  const Vec3 a(0, 0, 0), b(1, 0.1, 0.05), c(0.2, 0.9, -0.1);
  // Inside (0.3, 0.3), beyond each edge's middle, beyond each corner; each lifted off the plane.
  const std::array<Vec3, 7> points{Vec3(0.4, 0.35, 0.3), Vec3(0.5, -0.3, 0.2),  Vec3(0.8, 0.7, -0.2),
                                   Vec3(-0.3, 0.5, 0.1), Vec3(-0.3, -0.3, 0.2), Vec3(1.4, -0.1, 0.1),
                                   Vec3(0.1, 1.4, -0.3)};
  const double h = 1e-6;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 vp = random_vec(), va = random_vec(), vb = random_vec(), vc = random_vec();
    const Vec3& p = points[i];
    const Vec3 rate = closest_on_triangle_rate(p, a, b, c, vp, va, vb, vc);
    const Vec3 fd = (closest_on_triangle(p + h * vp, a + h * va, b + h * vb, c + h * vc) -
                     closest_on_triangle(p - h * vp, a - h * va, b - h * vb, c - h * vc)) /
                    (2.0 * h);
    EXPECT_LT((rate - fd).cwiseAbs().maxCoeff(), 1e-8)
        << "point " << i << ": rate " << rate.transpose() << ", difference " << fd.transpose();
    if (i >= 4) {
      EXPECT_TRUE(rate.isZero(0.0)) << "corner " << i;
    }
  }
}

// The penalty's shape derivative (fem/contact/contact_shape_derivative.hpp) against central
// differences of the penalty energy product Phi^T K_c Phi (= Phi^T contact_penalty_nodal_forces)
// of the contact problem built again on the stack morphed by +-h V: non-conforming interface
// meshes (3 x 3 below, 2 x 2 cells above, the upper block shifted off the lower one's lattice
// by (0.37, 0.23) mm and overhanging it, so that closest points fall inside sub-triangles and,
// beyond the lower block's edge, on their edges, none on the kink between two branches), a
// smooth V that moves, tilts and curves the interface, random fields Phi, every paired node
// active. The pairing (nodes and their sub-triangles) must be the same on the moved stacks.
// h = 1e-6 (V of order the block's size): truncation ~1e-12, rounding ~1e-10 of
// max |Phi^T K_c Phi|.
TEST(ContactBlocks, ThePenaltysShapeDerivativeIsTheCentralDifferenceOnTheMorphedStack) {
  const double a = 0.01, w = 0.015, length = 0.01, gap = 1e-4;
  auto velocity = [&](const Vec3& x) -> Vec3 {
    const Vec3 r = x / a;
    return Vec3(0.3 * r.x() * r.y() + 0.1 * r.z(), -0.2 * r.x() + 0.15 * r.y() * r.y(),
                0.25 * r.x() * r.x() - 0.1 * r.y() * r.z()) *
           a;
  };
  auto stack = [&](double s) {
    return make_stack(a, w, length, gap, 1e6, {3, 3, 1}, {2, 2, 1}, [&](const Vec3& x) -> Vec3 {
      const Vec3 shifted = x.z() > length + 0.5 * gap ? Vec3(x + Vec3(0.37e-3, 0.23e-3, 0.0)) : x;
      return shifted + s * velocity(shifted);
    });
  };
  const auto base = stack(0.0);
  ContactOptions o = options(a / 6);
  o.search_distance_m = gap + 2.0 * a / 6;
  const ContactProblem problem(base->model, base->slave, base->master, o);
  const std::size_t np = problem.paired_nodes().size();
  ASSERT_GT(np, 10u);
  const std::vector<char> active(np, 1);
  const DofMap dofs(base->model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd phi(dofs.size(), 3);
  for (Eigen::Index i = 0; i < phi.rows(); ++i)
    for (Eigen::Index j = 0; j < phi.cols(); ++j) phi(i, j) = 1e-6 * u(rng);
  std::vector<Vec3> v;
  for (const Node& n : base->model.nodes()) v.push_back(velocity(n.position));
  const Eigen::MatrixXd derivative = contact_penalty_shape_derivative(problem, base->model, dofs, active, phi, v);
  int edges = 0;
  for (const ContactNode& n : problem.paired_nodes())
    edges += n.weights.minCoeff() == 0.0 && n.weights.maxCoeff() < 1.0;
  const double h = 1e-6;
  auto energy = [&](const Stack& s) {
    const ContactProblem p(s.model, s.slave, s.master, o);
    EXPECT_EQ(p.paired_nodes().size(), np);
    for (std::size_t i = 0; i < np && i < p.paired_nodes().size(); ++i) {
      EXPECT_EQ(p.paired_nodes()[i].node, problem.paired_nodes()[i].node);
      EXPECT_EQ(p.paired_nodes()[i].master, problem.paired_nodes()[i].master) << "paired node " << i;
    }
    const DofMap d(s.model);
    return Eigen::MatrixXd(phi.transpose() * contact_penalty_nodal_forces(p, d, active, phi));
  };
  const Eigen::MatrixXd fd = (energy(*stack(h)) - energy(*stack(-h))) / (2.0 * h);
  const double scale = energy(*base).cwiseAbs().maxCoeff();
  const double error = (derivative - fd).cwiseAbs().maxCoeff() / scale;
  std::printf(
      "penalty shape derivative: %zu paired nodes (%d on a sub-triangle's edge), |d - difference| %.2e of "
      "max |Phi^T K_c Phi|, |d| %.2e of it\n",
      np, edges, error, derivative.cwiseAbs().maxCoeff() / scale);
  EXPECT_LT(error, 1e-7);
  EXPECT_GT(derivative.cwiseAbs().maxCoeff(), 1e-2 * scale);
  EXPECT_GT(edges, 0) << "no closest point on an edge: the edge branch is not tested";
}

}  // namespace
}  // namespace pkm::fem
