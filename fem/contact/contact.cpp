#include "fem/contact/contact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/contact/active_set_matrix.hpp"
#include "fem/contact/contact_geometry.hpp"

namespace pkm::fem {
namespace {

using contact_geometry::closest_on_triangle;
using contact_geometry::TriangleGrid;

using contact_geometry::kSubTriangles;

// Sparse reduced-space row a_r = T^T a of a full-DOF vector a given as (dof, value).
std::vector<std::pair<int, double>> reduce(const ConstraintTransformation& t,
                                           const std::vector<std::pair<std::int64_t, double>>& a, double& offset) {
  std::map<int, double> acc;
  offset = 0.0;
  for (const auto& [i, v] : a) {
    const auto cols = t.columns(i);
    const auto coef = t.coefficients(i);
    for (std::size_t k = 0; k < cols.size(); ++k) acc[cols[k]] += v * coef[k];
    offset += v * t.offset(i);
  }
  return {acc.begin(), acc.end()};
}

}  // namespace

std::vector<SurfaceFace> boundary_faces(const Model& model, std::span<const NodeId> nodes) {
  // Corners and mid-edge nodes of the four faces of a tet10 (edges (0,1)4 (1,2)5 (2,0)6
  // (0,3)7 (1,3)8 (2,3)9), and the opposite corner.
  constexpr std::array<std::array<int, 7>, 4> faces{
      {{0, 1, 2, 4, 5, 6, 3}, {0, 1, 3, 4, 8, 7, 2}, {1, 2, 3, 5, 9, 8, 0}, {2, 0, 3, 6, 7, 9, 1}}};
  const std::unordered_set<NodeId> in(nodes.begin(), nodes.end());
  std::map<std::array<NodeId, 3>, std::pair<int, SurfaceFace>> seen;
  for (const SolidElement& el : model.solids()) {
    if (el.type != SolidType::Tet10) continue;
    for (const auto& f : faces) {
      SurfaceFace s{};
      bool all = true;
      for (std::size_t i = 0; i < 6; ++i) {
        s[i] = el.nodes[static_cast<std::size_t>(f[i])];
        all = all && in.count(s[i]) != 0;
      }
      std::array<NodeId, 3> key{s[0], s[1], s[2]};
      std::sort(key.begin(), key.end());
      auto [it, fresh] = seen.try_emplace(key, 0, s);
      ++it->second.first;
      if (!fresh || !all) {
        if (!all) it->second.first = 2;  // not wanted
        continue;
      }
      const Vec3& x0 = model.node(s[0]).position;
      const Vec3 n = (model.node(s[1]).position - x0).cross(model.node(s[2]).position - x0);
      if (n.dot(model.node(el.nodes[static_cast<std::size_t>(f[6])]).position - x0) > 0.0) {
        it->second.second = {s[0], s[2], s[1], s[5], s[4], s[3]};
      }
    }
  }
  std::vector<SurfaceFace> out;
  for (const auto& [key, v] : seen)
    if (v.first == 1) out.push_back(v.second);
  return out;
}

void validate(const ContactOptions& o) {
  if (!(o.penalty_n_per_m3 > 0.0 && o.search_distance_m > 0.0 && std::isfinite(o.search_distance_m) &&
        o.max_tangential_offset_m > 0.0 && o.penetration_tolerance_m > 0.0 && o.clearance_m >= 0.0 &&
        o.max_iterations >= 1)) {
    throw InputError(
        fmt::format("ContactOptions: need penalty > 0, finite search distance > 0, tangential offset > 0, "
                    "penetration tolerance > 0, clearance >= 0, max_iterations >= 1; got penalty={} N/m^3 search={} m "
                    "offset={} m tolerance={} m clearance={} m iterations={}",
                    o.penalty_n_per_m3, o.search_distance_m, o.max_tangential_offset_m, o.penetration_tolerance_m,
                    o.clearance_m, o.max_iterations));
  }
}

struct ContactProblem::State {
  const Model* model = nullptr;
  ContactOptions o;
  std::vector<ContactNode> nodes;  // paired slave nodes
  std::vector<PairedInterface> interfaces;
  std::unique_ptr<DofMap> dofs;
  std::unique_ptr<ConstraintTransformation> t;
  std::vector<double> row_offset;
  /// H_S = K + sum_{i in S} eps A_i a_i a_i^T, factorized for a reference set and updated
  /// by low rank across iterations, loads and solves (a warm start from the previous load's
  /// set reuses the factor).
  std::unique_ptr<ActiveSetMatrix> matrix;
  /// K and the reduced gap rows, held by the matrix.
  const SparseMatrix& k() const { return matrix->stiffness(); }
  const std::vector<SparseRow>& rows() const { return matrix->rows(); }

  double gap_of(std::size_t i, const Eigen::VectorXd& u_r) const {
    double g = nodes[i].initial_gap_m + row_offset[i];
    for (const auto& [r, v] : rows()[i]) g += v * u_r(r);
    return g;
  }

  // The penalised total potential energy of solve()
  //   Pi(u) = 1/2 u^T K u - f^T u + sum_i 1/2 eps A_i min(0, g_i(u))^2
  // and its pieces, with g the gaps at u.
  std::vector<double> gaps_at(const Eigen::VectorXd& u) const {
    std::vector<double> g(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) g[i] = gap_of(i, u);
    return g;
  }
  Eigen::VectorXd gradient_at(const Eigen::VectorXd& u, const std::vector<double>& g, const Eigen::VectorXd& f) const {
    Eigen::VectorXd grad = symmetric_multiply(k(), u).col(0) - f;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (g[i] >= 0.0) continue;
      const double w = o.penalty_n_per_m3 * nodes[i].area_m2 * g[i];
      for (const auto& [r, v] : rows()[i]) grad(r) += w * v;
    }
    return grad;
  }
  double energy(const Eigen::VectorXd& u, const std::vector<double>& g, const Eigen::VectorXd& f) const {
    double e = 0.5 * u.dot(symmetric_multiply(k(), u).col(0)) - f.dot(u);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (g[i] < 0.0) e += 0.5 * o.penalty_n_per_m3 * nodes[i].area_m2 * g[i] * g[i];
    return e;
  }
  // The Newton point's right-hand side: the nodes of S as bilateral springs,
  // f - sum_{i in S} eps A_i g0_i a_i (g = g0 + a . u).
  Eigen::VectorXd newton_rhs(const Eigen::VectorXd& f, const std::vector<char>& active) const {
    Eigen::VectorXd rhs = f;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!active[i]) continue;
      const double w = o.penalty_n_per_m3 * nodes[i].area_m2 * (nodes[i].initial_gap_m + row_offset[i]);
      for (const auto& [r, v] : rows()[i]) rhs(r) -= w * v;
    }
    return rhs;
  }
  // H_S for the set S; a factorization that fails means the contact cannot carry the load.
  void use_set(const std::vector<char>& set, int it) {
    try {
      matrix->set_active(set);
    } catch (const SolverError& e) {
      const auto n_set = std::count(set.begin(), set.end(), 1);
      throw ContactError(fmt::format(
          "solve_contact: the contact cannot carry the load (iteration {}, {} of {} paired nodes in contact, "
          "clearance {} m): {}",
          it + 1, n_set, nodes.size(), o.clearance_m, e.what()));
    }
  }
  // The exact line search along d from u (gaps g, phi'(0) = c0 < 0): the root of
  //   phi'(alpha) = c0 + alpha c1 + sum_i eps A_i min(0, g_i + alpha s_i) s_i,  c1 = d^T K d,
  // increasing in alpha, bracketed by doubling from 1 and bisected to 1e-12 relative.
  double line_search(double c0, const Eigen::VectorXd& d, const std::vector<double>& g, int it) const {
    const std::size_t np = nodes.size();
    std::vector<double> slope(np);  // d g_i / d alpha
    for (std::size_t i = 0; i < np; ++i) {
      double si = 0.0;
      for (const auto& [r, v] : rows()[i]) si += v * d(r);
      slope[i] = si;
    }
    const double c1 = d.dot(symmetric_multiply(k(), d).col(0));
    auto dphi = [&](double step) {
      double v = c0 + step * c1;
      for (std::size_t i = 0; i < np; ++i) {
        const double gi = g[i] + step * slope[i];
        if (gi < 0.0) v += o.penalty_n_per_m3 * nodes[i].area_m2 * gi * slope[i];
      }
      return v;
    };
    double lo = 0.0, hi = 1.0;
    while (dphi(hi) < 0.0) {
      lo = hi;
      hi *= 2.0;
      if (hi > 1e12)
        throw ContactError(fmt::format(
            "solve_contact: the contact cannot carry the load (iteration {}: the energy decreases without bound "
            "along the Newton direction, clearance {} m)",
            it + 1, o.clearance_m));
    }
    for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (dphi(mid) < 0.0 ? lo : hi) = mid;
    }
    return hi;
  }
  // The converged state into the solution: displacements, per-node gap, contact state and
  // pressure, the total normal force, the factorization cost since `before`; the
  // penetration checked against its tolerance.
  void fill_solution(ContactSolution& sol, const Eigen::VectorXd& u_r, const std::vector<double>& g,
                     const ActiveSetMatrix::Cost& before) const {
    const ActiveSetMatrix::Cost& cost = matrix->cost();
    sol.factorizations = cost.factorizations - before.factorizations;
    sol.update_rows = cost.update_rows - before.update_rows;
    sol.factor_seconds = cost.factor_seconds - before.factor_seconds;
    sol.update_seconds = cost.update_seconds - before.update_seconds;
    sol.solve_seconds = cost.solve_seconds - before.solve_seconds;
    sol.displacement = t->expand(u_r, true).col(0);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      ContactNode& cn = sol.nodes[i];
      cn.gap_m = gap_of(i, u_r);
      cn.active = g[i] < 0.0;
      cn.pressure_pa = cn.active ? -o.penalty_n_per_m3 * cn.gap_m : 0.0;
      sol.max_penetration_m = std::max(sol.max_penetration_m, -cn.gap_m);
      sol.normal_force_n += cn.pressure_pa * cn.area_m2;
    }
    if (sol.max_penetration_m > o.penetration_tolerance_m)
      throw ContactError(
          fmt::format("solve_contact: penetration {} m exceeds the tolerance {} m (raise the penalty {} N/m^3)",
                      sol.max_penetration_m, o.penetration_tolerance_m, o.penalty_n_per_m3));
  }
};

ContactProblem::~ContactProblem() = default;
const std::vector<ContactNode>& ContactProblem::paired_nodes() const {
  return state_->nodes;
}
std::vector<char> ContactProblem::touching() const {
  const State& s = *state_;
  double min_gap = std::numeric_limits<double>::infinity();
  for (const ContactNode& n : s.nodes) min_gap = std::min(min_gap, n.initial_gap_m);
  const double touch = std::max(0.0, min_gap) + 1e-9 * s.o.search_distance_m;
  std::vector<char> out;
  out.reserve(s.nodes.size());
  for (const ContactNode& n : s.nodes) out.push_back(n.initial_gap_m <= touch ? 1 : 0);
  return out;
}
std::int64_t ContactProblem::num_reduced_dofs() const {
  return state_->t->num_reduced();
}
const std::vector<PairedInterface>& ContactProblem::interfaces() const {
  return state_->interfaces;
}
double ContactProblem::penalty_n_per_m3() const {
  return state_->o.penalty_n_per_m3;
}

namespace {
// The one interface of a ContactOptions, its clearance >= 0 as ContactOptions requires.
std::array<ContactInterface, 1> only_interface(std::span<const SurfaceFace> slave_faces,
                                               std::span<const SurfaceFace> master_faces, const ContactOptions& o) {
  validate(o);
  return {ContactInterface{slave_faces, master_faces, o.clearance_m, o.search_distance_m, o.max_tangential_offset_m}};
}
}  // namespace

ContactProblem::ContactProblem(const Model& model, std::span<const SurfaceFace> slave_faces,
                               std::span<const SurfaceFace> master_faces, const ContactOptions& o)
    : ContactProblem(model, only_interface(slave_faces, master_faces, o), o) {}

ContactProblem::ContactProblem(const Model& model, std::span<const ContactInterface> interfaces,
                               const ContactOptions& options)
    : state_(std::make_unique<State>()) {
  if (interfaces.empty()) throw InputError("solve_contact: no contact interface");
  State& s = *state_;
  s.model = &model;
  s.o = options;
  s.o.search_distance_m = 0.0;  // the largest of the interfaces' (touching())
  for (const ContactInterface& in : interfaces) {
    ContactOptions o = options;
    o.clearance_m = std::max(in.clearance_m, 0.0);
    o.search_distance_m = in.search_distance_m;
    o.max_tangential_offset_m = in.max_tangential_offset_m;
    validate(o);
    if (!(in.clearance_m > -in.search_distance_m))
      throw InputError(
          fmt::format("solve_contact: an interface's clearance {} m closes more than its search distance {} m",
                      in.clearance_m, in.search_distance_m));
    if (in.slave_faces.empty() || in.master_faces.empty())
      throw InputError(fmt::format("solve_contact: {} slave and {} master faces (need >= 1 each)",
                                   in.slave_faces.size(), in.master_faces.size()));
    s.o.search_distance_m = std::max(s.o.search_distance_m, in.search_distance_m);
  }
  auto pos = [&](NodeId n) -> const Vec3& { return model.node(n).position; };
  std::size_t slave_nodes = 0;
  for (std::size_t index = 0; index < interfaces.size(); ++index) {
    const ContactInterface& in = interfaces[index];
    const std::size_t paired_before = s.nodes.size();
    s.interfaces.push_back({{in.slave_faces.begin(), in.slave_faces.end()}, in.normal_axis});
    // Slave nodes and tributary areas.
    std::map<NodeId, double> area;
    for (const SurfaceFace& f : in.slave_faces) {
      for (const auto& st : kSubTriangles) {
        const NodeId a = f[static_cast<std::size_t>(st[0])], b = f[static_cast<std::size_t>(st[1])],
                     c = f[static_cast<std::size_t>(st[2])];
        const double ar = 0.5 * (pos(b) - pos(a)).cross(pos(c) - pos(a)).norm();
        for (NodeId n : {a, b, c}) area[n] += ar / 3.0;
      }
    }
    slave_nodes += area.size();
    // Master sub-triangles.
    std::vector<std::array<NodeId, 3>> tris;
    for (const SurfaceFace& f : in.master_faces)
      for (const auto& st : kSubTriangles)
        tris.push_back({f[static_cast<std::size_t>(st[0])], f[static_cast<std::size_t>(st[1])],
                        f[static_cast<std::size_t>(st[2])]});
    const TriangleGrid grid(tris, pos, in.search_distance_m);
    // Closest points within `tie` of the closest are a tie, which the first candidate (the
    // lowest index) takes: a slave node at a master vertex (a conforming interface's copies) is
    // at distance zero from every sub-triangle around it, to rounding, and the rounding would
    // otherwise choose among their normals, so that the pairing, and the tangent with it, would
    // jump under any motion of the nodes.
    const double tie = 1e-9 * in.search_distance_m;
    for (const auto& [node, a] : area) {
      const Vec3& x = pos(node);
      double best = std::numeric_limits<double>::infinity();
      ContactNode cn;
      for (const int ti : grid.candidates(x)) {
        const auto& t = tris[static_cast<std::size_t>(ti)];
        const Vec3 w = closest_on_triangle(x, pos(t[0]), pos(t[1]), pos(t[2]));
        const Vec3 xp = w(0) * pos(t[0]) + w(1) * pos(t[1]) + w(2) * pos(t[2]);
        const double d = (x - xp).norm();
        if (d < best - tie) {
          best = d;
          cn.master = t;
          cn.weights = w;
        }
      }
      if (!(best <= in.search_distance_m)) continue;
      cn.node = node;
      cn.area_m2 = a;
      const auto& t = cn.master;
      cn.normal = (pos(t[1]) - pos(t[0])).cross(pos(t[2]) - pos(t[0])).normalized();
      if (!in.normal_axis.isZero()) {
        // A facet normal along the axis (an end face) has no cylinder normal: it keeps its own.
        const Vec3 axis = in.normal_axis.normalized();
        const Vec3 across = cn.normal - cn.normal.dot(axis) * axis;
        if (across.norm() > 1e-6) cn.normal = across.normalized();
      }
      cn.projection = cn.weights(0) * pos(t[0]) + cn.weights(1) * pos(t[1]) + cn.weights(2) * pos(t[2]);
      const Vec3 offset = x - cn.projection;
      if ((offset - cn.normal.dot(offset) * cn.normal).norm() > in.max_tangential_offset_m)
        continue;                                                            // beyond the edge
      cn.initial_gap_m = cn.normal.dot(x - cn.projection) + in.clearance_m;  // a clearance opens the gap
      cn.interface = static_cast<int>(index);
      s.nodes.push_back(cn);
    }
    if (interfaces.size() > 1 && s.nodes.size() == paired_before) {
      throw ContactError(fmt::format(
          "solve_contact: interface {} of {}: no slave node within its search distance {} m of its master surface and "
          "within its tangential offset {} m ({} slave nodes)",
          index + 1, interfaces.size(), in.search_distance_m, in.max_tangential_offset_m, area.size()));
    }
  }
  if (s.nodes.empty()) {
    throw ContactError(
        fmt::format("solve_contact: no slave node within the search distance {} m of the master surface and within the "
                    "tangential offset {} m of its normal projection ({} slave nodes)",
                    interfaces.front().search_distance_m, interfaces.front().max_tangential_offset_m, slave_nodes));
  }

  s.dofs = std::make_unique<DofMap>(model);
  const DofMap& dofs = *s.dofs;
  s.t = std::make_unique<ConstraintTransformation>(model, dofs);
  const ConstraintTransformation& t = *s.t;
  if (t.has_offset()) throw InputError("solve_contact: prescribed non-zero displacements are not supported");
  const ReducedPattern pattern(model, dofs, t);
  SparseMatrix k = pattern.make_matrix();
  assemble(model, dofs, t, pattern, k);

  // Gap rows: a = n at the slave, -N_i n at the master nodes; reduced once.
  std::vector<SparseRow> rows(s.nodes.size());
  s.row_offset.assign(s.nodes.size(), 0.0);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const ContactNode& cn = s.nodes[i];
    std::vector<std::pair<std::int64_t, double>> a;
    for (int c = 0; c < 3; ++c) a.emplace_back(dofs.dof(cn.node, c), cn.normal(c));
    for (int m = 0; m < 3; ++m)
      for (int c = 0; c < 3; ++c)
        a.emplace_back(dofs.dof(cn.master[static_cast<std::size_t>(m)], c), -cn.weights(m) * cn.normal(c));
    rows[i] = reduce(t, a, s.row_offset[i]);
  }
  // One matrix for all iterations and loads: the contact pattern holds every paired node
  // (inactive ones with zero values), so the ordering and symbolic analysis are done once.
  std::vector<int> groups(static_cast<std::size_t>(t.num_reduced()));
  for (std::int64_t r = 0; r < t.num_reduced(); ++r)
    groups[static_cast<std::size_t>(r)] = dofs.node_of(t.full_of_reduced(r)).first;
  std::vector<double> springs(s.nodes.size());
  for (std::size_t i = 0; i < s.nodes.size(); ++i) springs[i] = options.penalty_n_per_m3 * s.nodes[i].area_m2;
  s.matrix = std::make_unique<ActiveSetMatrix>(std::move(k), std::move(rows), std::move(springs), options.solver,
                                               std::move(groups), options.low_rank_updates);
}

ContactSolution ContactProblem::solve(const LoadCase& load, std::span<const char> initial_active) {
  State& s = *state_;
  const Model& model = *s.model;
  const ContactOptions& o = s.o;
  const DofMap& dofs = *s.dofs;
  const ConstraintTransformation& t = *s.t;
  const std::size_t np = s.nodes.size();
  if (!initial_active.empty() && initial_active.size() != np)
    throw InputError(
        fmt::format("ContactProblem::solve: {} initial active flags for {} paired nodes", initial_active.size(), np));
  ContactSolution sol;
  sol.nodes = s.nodes;
  sol.num_reduced_dofs = t.num_reduced();
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(dofs.size(), 1);
  for (const NodalLoad& l : load.loads) {
    model.check_node(l.node, "solve_contact load");
    for (int c = 0; c < dofs.num_dofs(l.node); ++c) f(dofs.dof(l.node, c), 0) += l.load(c);
  }
  const Eigen::MatrixXd f_r = t.restrict(f);

  std::vector<char> active(np, 0);
  if (!initial_active.empty()) {
    for (std::size_t i = 0; i < np; ++i) active[i] = initial_active[i] != 0 ? 1 : 0;
  } else {
    active = touching();
  }

  // Damped semi-smooth Newton on the total potential energy
  //   Pi(u) = 1/2 u^T K u - f^T u + sum_i 1/2 eps A_i min(0, g_i(u))^2,
  // convex and C^1 (K positive semi-definite, each penalty term convex), so a step along any
  // direction d = -H^-1 grad Pi with H symmetric positive definite descends, and an exact line
  // search along it (Pi is a convex piecewise quadratic in the step length) makes the energy
  // decrease at every iteration: the active set cannot cycle. H = K + sum_{i in S} eps A_i a_i a_i^T
  // with S the active set at the current u (the Newton matrix; for the first step, the given
  // or touching set, which makes H non-singular for a body held by the contact alone). The
  // solution is reached when the set at the new point equals S and grad Pi vanishes there;
  // H changes only when S does (active_set_matrix.hpp). The converged solution is the unique minimiser of
  // Pi, the same as the plain active-set iteration's wherever that settles.
  const Eigen::VectorXd f_vec = f_r.col(0);
  Eigen::VectorXd u_r = Eigen::VectorXd::Zero(t.num_reduced());
  const ActiveSetMatrix::Cost cost_before = s.matrix->cost();
  std::vector<double> g = s.gaps_at(u_r);
  bool settled = false;
  for (int it = 0; it < o.max_iterations; ++it) {
    s.use_set(active, it);
    // The Newton point: the minimiser of the quadratic model in which the nodes of S are
    // bilateral springs.
    const Eigen::VectorXd u_newton = s.matrix->solve(s.newton_rhs(f_vec, active));
    sol.iterations = it + 1;
    const std::vector<double> g_newton = s.gaps_at(u_newton);
    std::vector<char> next(np, 0);
    for (std::size_t i = 0; i < np; ++i) next[i] = g_newton[i] < 0.0 ? 1 : 0;
    if (next == active) {  // the model's own set: the solution
      u_r = u_newton;
      g = g_newton;
      settled = true;
      break;
    }
    // Otherwise a step of the true energy along a descent direction d: d = u_N - u when that
    // descends (c0 = grad Pi . d < 0: always once S is the set at u, where it is the Newton
    // direction of Pi itself); else (S is not the set at u: the given or the touching start)
    // d = -H^-1 grad Pi(u), which descends because H is positive definite.
    const Eigen::VectorXd grad = s.gradient_at(u_r, g, f_vec);
    Eigen::VectorXd d = u_newton - u_r;
    double c0 = grad.dot(d);
    const bool towards_model_point = c0 < 0.0;
    if (!towards_model_point) {
      d = -s.matrix->solve(grad);
      c0 = grad.dot(d);
    }
    if (!(c0 < 0.0)) {  // grad Pi(u) = 0: u is the minimiser
      settled = true;
      break;
    }
    // The full step to the model point is taken whenever it lowers the energy (the plain
    // active-set step, fast where it works); otherwise the exact line search.
    const double alpha = towards_model_point && s.energy(u_newton, g_newton, f_vec) < s.energy(u_r, g, f_vec)
                             ? 1.0
                             : s.line_search(c0, d, g, it);
    u_r += alpha * d;
    g = s.gaps_at(u_r);
    for (std::size_t i = 0; i < np; ++i) next[i] = g[i] < 0.0 ? 1 : 0;
    // The next Newton matrix takes the set at the new point, also when it is empty (a body in
    // its clearance: then K alone must be non-singular, e.g. with a weak stabilising spring,
    // or the factorization reports that the contact cannot carry the load).
    active = next;
  }
  if (!settled)
    throw ContactError(fmt::format("solve_contact: the active set did not settle in {} iterations", o.max_iterations));
  s.fill_solution(sol, u_r, g, cost_before);
  return sol;
}

ContactSolution ContactProblem::frozen_set_increment(const LoadCase& load, std::span<const char> active) {
  State& s = *state_;
  const std::size_t np = s.nodes.size();
  if (active.size() != np)
    throw InputError(
        fmt::format("ContactProblem::frozen_set_increment: {} active flags for {} paired nodes", active.size(), np));
  const DofMap& dofs = *s.dofs;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(dofs.size(), 1);
  for (const NodalLoad& l : load.loads) {
    s.model->check_node(l.node, "frozen_set_increment load");
    for (int c = 0; c < dofs.num_dofs(l.node); ++c) f(dofs.dof(l.node, c), 0) += l.load(c);
  }
  const std::vector<char> set(active.begin(), active.end());
  const ActiveSetMatrix::Cost cost_before = s.matrix->cost();
  try {
    s.matrix->set_active(set);
  } catch (const SolverError& e) {
    throw ContactError(fmt::format(
        "ContactProblem::frozen_set_increment: the frozen set ({} of {} paired nodes) does not hold the model: {}",
        std::count(set.begin(), set.end(), 1), np, e.what()));
  }
  const Eigen::VectorXd du_r = s.matrix->solve(s.t->restrict(f).col(0));
  ContactSolution sol;
  sol.nodes = s.nodes;
  sol.num_reduced_dofs = s.t->num_reduced();
  sol.iterations = 1;
  const ActiveSetMatrix::Cost& cost = s.matrix->cost();
  sol.factorizations = cost.factorizations - cost_before.factorizations;
  sol.update_rows = cost.update_rows - cost_before.update_rows;
  sol.factor_seconds = cost.factor_seconds - cost_before.factor_seconds;
  sol.update_seconds = cost.update_seconds - cost_before.update_seconds;
  sol.solve_seconds = cost.solve_seconds - cost_before.solve_seconds;
  sol.displacement = s.t->expand(du_r, false).col(0);
  for (std::size_t i = 0; i < np; ++i) {
    ContactNode& cn = sol.nodes[i];
    double dg = 0.0;
    for (const auto& [r, v] : s.rows()[i]) dg += v * du_r(r);
    cn.gap_m = dg;
    cn.active = set[i] != 0;
    cn.pressure_pa = cn.active ? -s.o.penalty_n_per_m3 * dg : 0.0;
    sol.normal_force_n += cn.pressure_pa * cn.area_m2;
  }
  return sol;
}

ContactSolution solve_contact(const Model& model, const LoadCase& load, std::span<const SurfaceFace> slave_faces,
                              std::span<const SurfaceFace> master_faces, const ContactOptions& o) {
  ContactProblem p(model, slave_faces, master_faces, o);
  return p.solve(load);
}

}  // namespace pkm::fem
