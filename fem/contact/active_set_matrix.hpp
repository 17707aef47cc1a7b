#pragma once
// The Newton matrix of an active-set (contact) iteration and its inverse:
//     H_S = K + sum_{i in S} k_i a_i a_i^T,
// K symmetric positive semi-definite (sparse, upper triangle), a_i sparse constraint rows
// (the contact gap rows), k_i > 0 their penalty springs, S the current active set.
//
// The set changes at every iteration of the contact loop, usually by a few nodes at the
// rim of the contact zone, while a numeric Cholesky factorization of H_S costs as much as
// hundreds of solves. So H_R is factorized for a reference set R and a new set S is
// reached by a low-rank update (Sherman-Morrison-Woodbury): with D = S xor R (the changed
// rows), A = [a_j, j in D], Sigma = diag(s_j k_j), s_j = +1 (added) or -1 (removed),
//     H_S = H_R + A Sigma A^T,
//     H_S^-1 b = H_R^-1 (b - A z),   C z = A^T H_R^-1 b,   C = Sigma^-1 + A^T H_R^-1 A,
// the capacitance C being a dense |D| x |D| matrix (symmetric, indefinite when rows are
// removed: LU by LAPACK, after a diagonal scaling). Its entries a_i^T H_R^-1 a_j = y_i^T y_j,
// y = L^-1 P a (P H_R P^T = L L^T: one forward substitution per row, 64 rows per
// multi-right-hand-side solve; an LU back-end takes a full solve per row instead), are kept
// for every row solved and reused by every later set with the same reference. A gap row
// touches a few nodes, so its y is nonzero only on the supernodes on the paths from them to
// the root of the elimination tree: the supernodal CHOLMOD back-end substitutes over those
// only (supernodal_forward.hpp; 0.23-0.63 of L's flops for a block of 64 contact rows of the
// S joint, against all of L), and y is kept on those rows only (its support), the entries y_i^T y_j
// taken over the rows both supports share. Rows are blocked in the order of their first
// pivot, so that a block's rows share their paths. A set is refactorized instead (and
// becomes the reference) when the rows it would need cost more than a factorization: per
// block of nb new rows, the substitution flops of its supernodes per right-hand side times
// (nb + kBlockOverheadColumns) kSubstitutionRate, plus 2 x support x nb x m kGramRate for its
// entries against the m kept columns, plus (2/3)|D|^3 for C, against the factorization's flop
// count (or when the kept y would pass 4 GB); or when the scaled C has a pivot below 1e-10 or is
// ill-conditioned (then H_S is factorized, so a singular H_S is reported by the linear
// solver, not hidden in C). Each updated solve is checked by
// its residual ||H_S x - b|| / ||b||: above 1e-10, one refinement step; still above, H_S is
// factorized and solved directly. The rule is greedy: it weighs only the rows a change
// adds, not those already solved for the same reference nor the second substitution of
// every updated solve; update_rows() counts every row solved, also those of a change
// that the pivot test then sends to a factorization. Limits: the scaled pivot of a removed
// row is (W_jj - 1/k_j) / (W_jj + 1/k_j), known to ~ machine epsilon x cond(H_R), so the pivot
// test tells a singular H_S only while cond(H_R) is well below 1e6; beyond that the residual
// test is the guard, and an updated set does not get the linear solver's conditioning check.
//
// The result equals the refactorized one to round-off; the choice of update or
// refactorization depends only on counts (flops), never on timing, so runs are repeatable.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "fem/assembly.hpp"
#include "fem/solvers/dense_lu.hpp"
#include "fem/solvers/linear_solver.hpp"

namespace pkm::fem {

/// A sparse row: (column, value) pairs.
using SparseRow = std::vector<std::pair<int, double>>;

class ActiveSetMatrix {
 public:
  /// `k_upper`: K's upper triangle; `rows`, `springs`: a_i and k_i > 0, one per candidate
  /// row; `groups`: the solver's column groups (may be empty); `low_rank`: false
  /// refactorizes at every change of the set (the reference behaviour).
  ActiveSetMatrix(SparseMatrix k_upper, std::vector<SparseRow> rows, std::vector<double> springs,
                  const SolverOptions& solver, std::vector<int> groups, bool low_rank);
  ~ActiveSetMatrix();
  ActiveSetMatrix(const ActiveSetMatrix&) = delete;
  ActiveSetMatrix& operator=(const ActiveSetMatrix&) = delete;

  /// Makes S (one flag per row) the matrix's set: nothing when it already is, else a
  /// low-rank update of the reference factor or a numeric factorization. Throws
  /// SolverError when H_S cannot be factorized (then no set is held).
  void set_active(const std::vector<char>& set);
  /// x = H_S^-1 b for the set last given. Throws std::logic_error without a set.
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b);

  /// Counts and wall-clock seconds since construction.
  struct Cost {
    int factorizations = 0;
    std::int64_t update_rows = 0;  ///< rows whose H_R^-1 a_j were solved for low-rank updates
    double factor_seconds = 0.0;   ///< assembling and factorizing H_S
    double update_seconds = 0.0;   ///< the update rows' solves and the capacitance LU
    double solve_seconds = 0.0;    ///< solve() (both substitutions, the update, refinement)
    int refinements = 0;           ///< updated solves whose residual needed a refinement step
  };
  [[nodiscard]] const Cost& cost() const { return cost_; }
  [[nodiscard]] const SparseMatrix& stiffness() const { return k_; }  ///< K's upper triangle
  [[nodiscard]] const std::vector<SparseRow>& rows() const { return rows_; }
  [[nodiscard]] int factorizations() const { return cost_.factorizations; }
  [[nodiscard]] std::int64_t update_rows() const { return cost_.update_rows; }
  /// Rows changed against the reference factor in the current set (0 after a factorization).
  [[nodiscard]] std::size_t changed_rows() const { return changed_.size(); }

  /// The cost of the update rows' forward substitutions in factorization flops: a block of
  /// nb rows costs f (nb + kBlockOverheadColumns) kSubstitutionRate, f the substitution flops per
  /// right-hand side over the block's supernodes (ForwardSubstitution::forward_flops), the overhead
  /// standing for the pass over those supernodes' share of L, which costs the same for any nb.
  /// Measured on this machine (2 cores, OpenBLAS): see docs/joints.md section 2.
  static constexpr double kSubstitutionRate = 1.0;
  static constexpr double kBlockOverheadColumns = 24.0;
  /// The cost of a new block's entries against the kept columns, per flop of the bound
  /// 2 x support x columns x kept columns (the intersection of the supports is gathered first).
  static constexpr double kGramRate = 2.0;
  /// Back-ends without sparse substitutions (CHOLMOD simplicial: the dense substitution;
  /// UMFPACK: a full solve per row) keep the dense rule: 2 nnz(factor) flops per row times
  /// this (measured with CHOLMOD's dense substitution at 212k DOFs: 761 rows in 18.2 s, ~3.0 x
  /// 2 nnz(L) at the factorization's rate), plus 2 n m per row for its entries.
  static constexpr double kDenseSubstitutionRate = 3.0;

 private:
  void factorize(const std::vector<char>& set);
  /// The flops of reaching `set` by an update (rows changed against the reference in `changed`,
  /// those without a column yet in `fresh`).
  [[nodiscard]] double update_flops(const std::vector<char>& set, std::vector<int>& changed,
                                    std::vector<int>& fresh) const;
  /// Kept columns y = L^-1 P a_i of one multi-right-hand-side substitution, on the rows they
  /// can reach (support, in L's order; all n rows for a dense substitution).
  struct ColumnBlock {
    std::vector<std::pair<int, int>> support;  // row ranges [first, end) of L's order, increasing
    Eigen::MatrixXd y;                         // the support's rows (in order) x columns
    Eigen::Index first_column = 0;
  };
  void compute_columns(const std::vector<int>& new_rows);
  /// Y_a^T Y_b over the rows both blocks reach.
  [[nodiscard]] static Eigen::MatrixXd gram(const ColumnBlock& a, const ColumnBlock& b);
  /// The columns in which any of the rows is nonzero (sorted).
  [[nodiscard]] std::vector<int> pattern_of(const std::vector<int>& rows) const;
  Eigen::VectorXd woodbury_solve(const Eigen::VectorXd& b);
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;  // H_S x

  SparseMatrix k_;
  std::vector<SparseRow> rows_;
  std::vector<double> springs_;
  std::unique_ptr<LinearSolver> solver_;
  bool low_rank_ = true;
  std::vector<char> reference_;  // R (empty: no factorization)
  std::vector<char> current_;    // S
  bool has_set_ = false;
  std::vector<int> changed_;         // D = S xor R
  std::vector<int> column_of_;       // row -> its column (-1: not computed)
  std::vector<int> row_of_column_;   // column -> its row
  Eigen::MatrixXd g_;                // g_(c, c') = a_i^T H_R^-1 a_j, i, j the rows of columns c, c' (kept columns)
  std::vector<ColumnBlock> blocks_;  // y = L^-1 P a_i of the kept columns (Cholesky back-ends; none for LU)
  double column_bytes_ = 0.0;        // of blocks_ (LU: n per kept column, the solves' size)
  int num_columns_ = 0;
  Eigen::VectorXd capacitance_scale_;  // s^-1/2
  DenseLu capacitance_;                // s^-1/2 C s^-1/2, for the rows of changed_
  Cost cost_;
};

}  // namespace pkm::fem
