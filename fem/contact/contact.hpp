#pragma once
// Frictionless unilateral contact with small sliding, node-to-surface, penalty, in an
// active-set loop around fem/'s linear solver.
//
// Surfaces are lists of tri6 faces of solid elements (corners 0-2, mid-edge nodes 3 (0,1),
// 4 (1,2), 5 (2,0)), oriented with the corner order's right-hand normal pointing out of
// the body (boundary_faces() gives them so). Each tri6 is split into four flat
// sub-triangles (0,3,5) (3,1,4) (5,4,2) (3,4,5): the master surface is their union; a slave
// node's tributary area is a third of each slave sub-triangle it is a vertex of (corners
// A/12, mid-edge nodes A/4 per face: the lumped, all-positive weights a tet10 surface needs).
//
// Pairing (small sliding): once, in the reference configuration, each slave node is paired
// with the closest point x_p = sum N_i x_i of the closest master sub-triangle (i = 1..3)
// with outward normal n; slave nodes farther than search_distance are never in contact, and
// neither are those whose closest point is more than max_tangential_offset from their normal
// projection on that sub-triangle's plane (nodes beyond the master surface's edge: a face
// overhanging the edge of a smaller flat face; the default, infinity, pairs them all, which
// a curved faceted master needs where a node's closest point falls on a facet edge).
// The gap, linear in the displacement,
//     g = n . (x_s - x_p) + clearance + n . (u_s - sum N_i u_i),
// must stay >= 0. Penalty: an active node adds the energy 1/2 eps A_s g^2, i.e. a normal
// pressure p = eps max(0, -g). The solution minimises the convex, C^1 total potential energy
// Pi(u) = 1/2 u^T K u - f^T u + sum 1/2 eps A min(0, g)^2. Each iteration solves the model in
// which the current set S of nodes are bilateral springs, T^T (K + K_c) T u_N = T^T f + f_c
// (a low-rank update of the last factor, or a factorization, when S changed:
// active_set_matrix.hpp); when the set at u_N is S, u_N is the solution. Otherwise
// the step to u_N is taken if it lowers Pi (the plain active-set iteration), else an exact
// line search of Pi along a descent direction (u_N - u, or -H^-1 grad Pi) sets the step, so the
// energy decreases at every iteration and the set cannot swing back and forth; S becomes the
// set at the new point (possibly empty: a body in its clearance needs a non-singular K, e.g.
// a weak spring, or the factorization reports that the contact cannot carry the load).
//
// Limits: small displacements and sliding (fixed pairing, fixed normals), no friction, the
// penalty penetration -g = p / eps (checked against penetration_tolerance_m), no prescribed
// non-zero displacements. Knows no Gmsh: the faces come from the model's solids.
#include <array>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "fem/error.hpp"
#include "fem/model.hpp"
#include "fem/solvers/linear_solver.hpp"
#include "fem/static_analysis.hpp"

namespace pkm::fem {

/// A contact problem that has no solution: the contact cannot close (no active node and a
/// free body), the active set does not settle, or the penetration exceeds the tolerance.
class ContactError : public FemError {
 public:
  using FemError::FemError;
};

/// tri6 surface face: corners 0-2, mid-edge nodes 3 (0,1), 4 (1,2), 5 (2,0).
using SurfaceFace = std::array<NodeId, 6>;

/// The faces of the model's tet10 elements that are on the body's boundary (belong to one
/// element only) and whose six nodes are all in `nodes`, oriented outward (away from the
/// element's fourth corner).
std::vector<SurfaceFace> boundary_faces(const Model& model, std::span<const NodeId> nodes);

struct ContactOptions {
  double penalty_n_per_m3 = 0.0;   ///< eps; e.g. 100 E / h of the contact mesh
  double clearance_m = 0.0;        ///< added to every initial gap (opens it)
  double search_distance_m = 0.0;  ///< pairing radius (> 0)
  /// Pair only nodes whose closest master point is within this of their normal projection
  /// (> 0; infinity: no edge filter).
  double max_tangential_offset_m = std::numeric_limits<double>::infinity();
  double penetration_tolerance_m = 0.0;  ///< a converged -g above this throws (> 0)
  int max_iterations = 40;
  /// Reach a changed active set by a low-rank update of the last factor where that costs
  /// fewer flops than a factorization (see active_set_matrix.hpp); false refactorizes at
  /// every change (the same solution to round-off).
  bool low_rank_updates = true;
  SolverOptions solver;
};
/// Throws InputError unless eps, search distance, tangential offset and tolerance are > 0,
/// clearance >= 0 and max_iterations >= 1.
void validate(const ContactOptions& options);

struct ContactNode {
  NodeId node = -1;
  double area_m2 = 0.0;
  Vec3 normal = Vec3::Zero();      ///< master outward normal
  Vec3 projection = Vec3::Zero();  ///< x_p in the reference configuration
  double initial_gap_m = 0.0;      ///< n . (x_s - x_p) + clearance
  double gap_m = 0.0;              ///< at the solution
  double pressure_pa = 0.0;        ///< eps max(0, -g)
  bool active = false;
  /// The pairing: the master sub-triangle's corners, the closest point's weights on them
  /// (x_p = sum w_i x_i) and the interface (index into ContactProblem::interfaces()).
  std::array<NodeId, 3> master{};
  Vec3 weights = Vec3::Zero();
  int interface = 0;
};

struct ContactSolution {
  Eigen::VectorXd displacement;    ///< full DOFs
  std::vector<ContactNode> nodes;  ///< the paired slave nodes
  int iterations = 0;              ///< linear solves
  int factorizations = 0;          ///< numeric factorizations (none when every set was reached by low-rank updates)
  std::int64_t update_rows = 0;    ///< rows whose H_R^-1 a_j were solved for low-rank updates
  double factor_seconds = 0.0;     ///< of this solve: factorizations (ActiveSetMatrix::Cost)
  double update_seconds = 0.0;     ///< low-rank update rows and capacitance
  double solve_seconds = 0.0;      ///< substitutions
  double max_penetration_m = 0.0;  ///< max(0, -g) over the paired nodes
  double normal_force_n = 0.0;     ///< sum p A
  std::int64_t num_reduced_dofs = 0;
};

/// One interface of a contact problem with several (e.g. a pin in its bore and a thrust face):
/// its faces, and the pairing options that are its own (ContactOptions' clearance_m,
/// search_distance_m and max_tangential_offset_m, same meaning and ranges, except that a
/// negative clearance, above -search_distance_m, closes every initial gap by that much: a play
/// already taken up, which small sliding cannot cross while another interface holds the body).
/// A slave node pairs only with its own interface's master faces.
struct ContactInterface {
  std::span<const SurfaceFace> slave_faces, master_faces;
  double clearance_m = 0.0;
  double search_distance_m = 0.0;
  double max_tangential_offset_m = std::numeric_limits<double>::infinity();
  /// Non-zero: each pairing's normal loses its component along this axis (renormalised): the
  /// exact normals of a cylinder about it, where the faceted master's sub-triangle normals
  /// would make a frictionless pin resist sliding along its axis.
  Vec3 normal_axis = Vec3::Zero();
};

/// What a contact problem keeps of each interface beside its paired nodes: the slave faces (the
/// tributary areas) and the normal axis (see ContactInterface).
struct PairedInterface {
  std::vector<SurfaceFace> slave_faces;
  Vec3 normal_axis = Vec3::Zero();
};

/// One contact problem solved for several loads (a load-deflection curve): the pairing, the
/// gap rows, the stiffness and the solver's ordering and symbolic analysis are built once;
/// each active-set change is a low-rank update of the last factor or a numeric
/// refactorization, whichever costs fewer flops, and the factor and its update columns are
/// kept from solve() to solve() (a warm start from the previous load's set reuses them).
/// The model must outlive the problem. Throws like solve_contact.
class ContactProblem {
 public:
  ContactProblem(const Model& model, std::span<const SurfaceFace> slave_faces,
                 std::span<const SurfaceFace> master_faces, const ContactOptions& options);
  /// Several interfaces: each paired with its own options, the penalty, tolerance, iterations
  /// and solver `options`' (whose clearance, search distance and tangential offset are not
  /// used). The paired nodes are in interface order. Throws InputError for an interface with
  /// no faces or bad options.
  ContactProblem(const Model& model, std::span<const ContactInterface> interfaces, const ContactOptions& options);
  ~ContactProblem();
  ContactProblem(const ContactProblem&) = delete;
  ContactProblem& operator=(const ContactProblem&) = delete;

  /// Solves the load case. `initial_active` (one flag per paired node, in the order of
  /// ContactSolution::nodes; empty: the nodes whose initial gap is the smallest, i.e. the
  /// touching ones) starts the active-set iteration: pass the previous load step's set
  /// (warm start). Throws ContactError, SolverError.
  [[nodiscard]] ContactSolution solve(const LoadCase& load, std::span<const char> initial_active = {});
  /// The response to a load increment on the frozen set `active` (one flag per paired node): the
  /// linear model in which those nodes are bilateral springs, H_S du = df (their gaps' constant
  /// parts drop out of an increment), solved on the last factor (a low-rank update or a
  /// factorization when the set differs). displacement is du, each node's gap_m its gap's
  /// increment a . du and pressure_pa its pressure's (-eps a . du when active, else 0), active the
  /// set given; iterations 1. The set is not checked: whether it holds along the increment is
  /// the caller's question (a state's gaps plus a multiple of these). Throws ContactError when
  /// H_S is singular, InputError for flags of the wrong size.
  [[nodiscard]] ContactSolution frozen_set_increment(const LoadCase& load, std::span<const char> active);
  /// The paired slave nodes (gap_m, pressure_pa, active unset), in solve()'s order.
  [[nodiscard]] const std::vector<ContactNode>& paired_nodes() const;
  /// The paired nodes at the smallest initial gap (within 1e-9 of the search distance), in
  /// solve()'s order: solve()'s start when no initial set is given.
  [[nodiscard]] std::vector<char> touching() const;
  [[nodiscard]] std::int64_t num_reduced_dofs() const;
  /// The interfaces, in the constructor's order (ContactNode::interface indexes them).
  [[nodiscard]] const std::vector<PairedInterface>& interfaces() const;
  /// eps, N/m^3.
  [[nodiscard]] double penalty_n_per_m3() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Solves the load case with contact between the slave and master surfaces (one
/// ContactProblem, one solve). Throws ContactError (see above), InputError for bad input,
/// SolverError from the solver.
ContactSolution solve_contact(const Model& model, const LoadCase& load, std::span<const SurfaceFace> slave_faces,
                              std::span<const SurfaceFace> master_faces, const ContactOptions& options);

}  // namespace pkm::fem
