#pragma once
// Sparse symmetric linear solvers behind one small interface.
//
// Back-ends: CHOLMOD supernodal Cholesky (default; BLAS-3 on supernodes, OpenBLAS),
// CHOLMOD simplicial Cholesky (LL^T, for small systems and as a cross-check), UMFPACK LU
// (for symmetric matrices that are not positive definite). One factorize(), then any
// number of solve() calls with many right-hand sides.
// Failures become SolverError: not positive definite (with the failing column of the
// input matrix from CHOLMOD's L->minor mapped through the fill-reducing permutation),
// singular or ill-conditioned (reciprocal condition estimate below min_rcond, naming the
// column with the smallest pivot), out of memory.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fem/assembly.hpp"

namespace pkm::fem {

enum class SolverBackend : std::uint8_t { CholmodSupernodal, CholmodSimplicial, Umfpack };
const char* backend_name(SolverBackend backend);

/// Fill-reducing ordering. Default = METIS on the column-group graph (see
/// set_column_groups) for systems of >= 20000 columns with groups, else CHOLMOD's own
/// strategy (AMD, then METIS if AMD's fill is high, keeping the better);
/// Metis = METIS nested dissection only (best for large 3D solids); Amd = AMD only (fastest
/// to compute, best for small or beam models). UMFPACK uses its own default.
enum class Ordering : std::uint8_t { Default, Amd, Metis };

struct SolverOptions {
  SolverBackend backend = SolverBackend::CholmodSupernodal;
  Ordering ordering = Ordering::Default;
  /// Factorizations with a reciprocal condition estimate below this are rejected as
  /// singular. CHOLMOD's estimate is (min diag L / max diag L)^2, UMFPACK's min|U_ii|/max|U_ii|.
  double min_rcond = 1e-14;
  /// OpenMP threads for CHOLMOD's own loops during factorize/solve (set and restored
  /// around each call). BLAS threading is OpenBLAS's (OPENBLAS_NUM_THREADS); 1 keeps the
  /// OpenMP threads from spinning next to OpenBLAS's on the same cores.
  int openmp_threads = 1;
};
/// Throws InputError unless 0 <= min_rcond < 1.
void validate(const SolverOptions& options);

struct SolverStats {
  std::int64_t n = 0;
  std::int64_t matrix_nonzeros = 0;  ///< stored (upper triangle for Cholesky input)
  double factor_nonzeros = 0.0;      ///< nnz(L) (Cholesky) or nnz(L)+nnz(U) (LU)
  double factor_flops = 0.0;         ///< floating-point operations of the numeric factorization
  double analyze_seconds = 0.0;      ///< ordering + symbolic
  double factor_seconds = 0.0;       ///< numeric factorization
  double rcond = 0.0;
  double peak_memory_bytes = 0.0;  ///< back-end's own peak allocation
};

/// The forward substitution of a Cholesky factor P A P^T = L L^T: what the contact code's
/// low-rank updates need (fem/contact/active_set_matrix.hpp), offered by the Cholesky
/// back-ends only (LinearSolver::forward_substitution).
class ForwardSubstitution {
 public:
  virtual ~ForwardSubstitution() = default;
  /// Y = L^-1 P B (half of solve()), so that B^T A^-1 C = Y_B^T Y_C; an empty matrix when the
  /// factor is L D L^T rather than L L^T.
  virtual Eigen::MatrixXd solve_forward(const Eigen::MatrixXd& rhs) = 0;
  /// solve_forward() for a right-hand side block that is nonzero only in `rows`: the
  /// supernodal CHOLMOD back-end then visits only the supernodes these rows reach in the
  /// elimination tree (supernodal_forward.hpp); the simplicial one does the dense substitution.
  virtual Eigen::MatrixXd solve_forward(const Eigen::MatrixXd& rhs, std::span<const int> rows) = 0;
  /// True when solve_forward(rhs, rows) visits only what the rows reach (else it is the dense
  /// substitution).
  [[nodiscard]] virtual bool sparse_forward() const = 0;
  /// Flops per right-hand side of solve_forward(rhs, rows) (after a factorization; the dense
  /// substitution: 2 nnz(L)).
  [[nodiscard]] virtual double forward_flops(std::span<const int> rows) const = 0;
  /// The row ranges [first, end) of solve_forward(rhs, rows)'s result that can be nonzero (in
  /// L's order; increasing, disjoint; empty when `rows` is; a dense substitution: all rows).
  [[nodiscard]] virtual std::vector<std::pair<int, int>> forward_support(std::span<const int> rows) const = 0;
  /// A sort key for right-hand sides (nonzero in `rows`): blocks of nearby keys share their
  /// substitution paths (0 where it does not matter).
  [[nodiscard]] virtual std::int64_t forward_order(std::span<const int> rows) const = 0;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Factorizes the symmetric matrix given by its upper triangle. A second call with the
  /// same pattern reuses the ordering and symbolic analysis.
  virtual void factorize(const SparseMatrix& upper) = 0;
  /// Solves A X = B for all columns of B (non-const: the back-end's workspace is used).
  virtual Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) = 0;
  [[nodiscard]] virtual const SolverStats& stats() const = 0;
  /// Optional hint before the first factorize(): columns with the same group id (e.g.
  /// the DOFs of one node) are ordered together. With Ordering::Metis CHOLMOD then runs
  /// METIS on the much smaller group graph and expands it (same fill, a fraction of the
  /// ordering time). Used by CHOLMOD with Ordering::Metis, or Default on large systems;
  /// ignored otherwise.
  virtual void set_column_groups(std::vector<int> group_of_column) { (void)group_of_column; }
  /// The factor's forward substitution, or nullptr for a back-end without a Cholesky
  /// factor (UMFPACK's LU). Owned by the solver.
  [[nodiscard]] virtual ForwardSubstitution* forward_substitution() { return nullptr; }
};

std::unique_ptr<LinearSolver> make_linear_solver(const SolverOptions& options);

/// y = A x for A given by its upper triangle.
Eigen::MatrixXd symmetric_multiply(const SparseMatrix& upper, const Eigen::MatrixXd& x);

}  // namespace pkm::fem
