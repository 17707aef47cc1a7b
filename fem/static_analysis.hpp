#pragma once
// Linear static analysis: constraint elimination, assembly, one factorization, many load
// cases, condensation onto a reference node, with equilibrium (residual and backward
// error) and symmetry (element matrices; condensed compliance) checked and reported on
// every solve.
//
//   Model m = ...;                         // nodes, elements, supports, couplings
//   StaticAnalysis analysis(m);            // T, pattern, K_r = T^T K T, factorization
//   StaticSolution s = analysis.solve(cases);
//   Vector6 u = analysis.displacement(s, tip, 0);
//   Condensation c = analysis.condense(reference);   // 6x6 stiffness at that node
//
// The Model must outlive the analysis. After changing node positions or element values
// (not the topology), call update(): it reuses the sparsity pattern and CHOLMOD's
// symbolic analysis when the constraint structure is unchanged.
#include <span>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "fem/solvers/linear_solver.hpp"

namespace pkm::fem {

/// Load at a node: forces [N] then moments [N m], global axes. A 3-DOF node takes forces only.
struct NodalLoad {
  NodeId node;
  Vector6 load;
};
struct LoadCase {
  std::string name;
  std::vector<NodalLoad> loads;
};

struct AnalysisOptions {
  SolverOptions solver;
  /// A solve whose normwise backward error ||K_r u_r - f_r||_inf /
  /// (||K_r||_inf ||u_r||_inf + ||f_r||_inf) exceeds this throws. (The relative residual
  /// ||r|| / ||f|| is reported too; it is up to cond(K) times larger and is not a
  /// meaningful pass/fail criterion for stiff solids.)
  double max_backward_error = 1e-12;
  /// An element matrix with ||K_e - K_e^T||_max / ||K_e||_max above this throws.
  double max_element_asymmetry = 1e-10;
};
void validate(const AnalysisOptions& options);

struct StaticSolution {
  Eigen::MatrixXd displacements;          ///< full DOFs x cases (u = T u_r + g)
  Eigen::MatrixXd reactions;              ///< full DOFs x cases: K u - f (constraint forces)
  std::vector<double> strain_energy;      ///< 1/2 u^T K u per case [J]
  std::vector<double> relative_residual;  ///< ||K_r u_r - f_r||_2 / ||f_r||_2 per case
  std::vector<double> backward_error;     ///< ||r||_inf / (||K_r||_inf ||u_r||_inf + ||f_r||_inf)
};

/// 6x6 stiffness of the structure seen at a 6-DOF reference node, from the six unit load
/// cases at that node: C(:, j) = displacement of the node under unit load j (global axes,
/// forces then moments), K = C^-1. Rotation columns are not homogenised.
struct Condensation {
  NodeId reference = -1;
  Matrix6 compliance;
  Matrix6 stiffness;
  double symmetry_error = 0.0;         ///< ||C - C^T||_F / ||C||_F
  double max_relative_residual = 0.0;  ///< ||r||_2/||f||_2, max over the six solves
  double max_backward_error = 0.0;     ///< as in StaticSolution, max over the six solves
};

class StaticAnalysis {
 public:
  explicit StaticAnalysis(const Model& model, const AnalysisOptions& options = {});

  /// Re-assembles and re-factorizes after numeric changes to the model.
  void update();

  /// Solves all load cases with the one factorization (prescribed supports included).
  [[nodiscard]] StaticSolution solve(std::span<const LoadCase> cases);

  /// Condenses onto the 6 DOFs of `reference` (homogeneous constraints: prescribed support
  /// values are ignored). Throws InputError if the node has 3 DOFs or is itself supported
  /// (singular compliance).
  [[nodiscard]] Condensation condense(NodeId reference);

  /// Displacement (translations, rotations) of a node in a solution; zeros pad 3-DOF nodes.
  [[nodiscard]] Vector6 displacement(const StaticSolution& s, NodeId node, Eigen::Index load_case) const;
  [[nodiscard]] Vector6 reaction(const StaticSolution& s, NodeId node, Eigen::Index load_case) const;

  /// "uz of node 12" for a reduced DOF.
  [[nodiscard]] std::string describe_reduced_dof(std::int64_t reduced) const;

  [[nodiscard]] const DofMap& dofs() const { return dofs_; }
  [[nodiscard]] const ConstraintTransformation& transformation() const { return *t_; }
  [[nodiscard]] const SparseMatrix& reduced_stiffness() const { return k_; }
  [[nodiscard]] const SolverStats& solver_stats() const { return solver_->stats(); }
  [[nodiscard]] const AssemblyReport& assembly_report() const { return assembly_; }
  [[nodiscard]] const Model& model() const { return model_; }

  /// Full load vectors (full DOFs x cases) of the load cases.
  [[nodiscard]] Eigen::MatrixXd load_matrix(std::span<const LoadCase> cases) const;

 private:
  void assemble_and_factorize();
  void set_groups();
  [[nodiscard]] double backward_error(const Eigen::VectorXd& r, const Eigen::VectorXd& u,
                                      const Eigen::VectorXd& f) const;

  const Model& model_;
  AnalysisOptions options_;
  DofMap dofs_;
  std::unique_ptr<ConstraintTransformation> t_;
  std::unique_ptr<ReducedPattern> pattern_;
  SparseMatrix k_;
  std::unique_ptr<LinearSolver> solver_;
  AssemblyReport assembly_;
  double k_norm_inf_ = 0.0;
};

}  // namespace pkm::fem
