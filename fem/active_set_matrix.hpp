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
// removed: LU, after a diagonal scaling). Its entries a_i^T H_R^-1 a_j = y_i^T y_j, y = L^-1 P a
// (P H_R P^T = L L^T: one forward substitution per row, many rows per multi-right-hand-side
// solve; an LU back-end takes a full solve per row instead), are kept for every row solved
// and reused by every later set with the same reference. A set is refactorized instead (and
// becomes the reference) when the rows it would need cost more than a factorization:
// 2 nnz(factor) flops per new row times kSolveToFactorRate, plus 2 n m per new row for its
// entries against the m kept ones, plus (2/3)|D|^3 for C, against the factorization's flop
// count (or when the kept y columns would pass 4 GB); or when the scaled C has a pivot below 1e-10 or is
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
#include <Eigen/LU>

#include "fem/assembly.hpp"
#include "fem/linear_solver.hpp"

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
  };
  [[nodiscard]] const Cost& cost() const { return cost_; }
  [[nodiscard]] const SparseMatrix& stiffness() const { return k_; }  ///< K's upper triangle
  [[nodiscard]] const std::vector<SparseRow>& rows() const { return rows_; }
  [[nodiscard]] int factorizations() const { return cost_.factorizations; }
  [[nodiscard]] std::int64_t update_rows() const { return cost_.update_rows; }
  /// Rows changed against the reference factor in the current set (0 after a factorization).
  [[nodiscard]] std::size_t changed_rows() const { return changed_.size(); }

  /// The cost of one update row (a column of a multi-right-hand-side forward substitution,
  /// 2 nnz(L) flops) in factorization flops: substitutions run at a lower rate than the
  /// factorization. Measured on this machine (2 cores, OpenBLAS) on the S joint contact model
  /// at 212k DOFs, nnz(L) = 2.40e8, factorization 8.88e11 flops in 12.9 s (69 GFLOP/s):
  /// full solves (forward and back) took 31-35 ms per row in blocks of 64, i.e. 2.2-2.5 x
  /// 4 nnz(L) at the factorization's rate; the forward substitutions with their entries
  /// against the kept rows take 24 ms per row (761 rows in 18.2 s), ~21 ms of it the
  /// substitution, i.e. ~3.0 x 2 nnz(L) at the factorization's rate: a factorization costs
  /// as much as ~550 update rows.
  static constexpr double kSolveToFactorRate = 3.0;

 private:
  void factorize(const std::vector<char>& set);
  /// The flops of reaching `set` by an update (rows changed against the reference in `changed`,
  /// those without a column yet in `fresh`).
  [[nodiscard]] double update_flops(const std::vector<char>& set, std::vector<int>& changed,
                                    std::vector<int>& fresh) const;
  void compute_columns(const std::vector<int>& new_rows);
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
  std::vector<int> changed_;        // D = S xor R
  std::vector<int> column_of_;      // row -> its column (-1: not computed)
  std::vector<int> row_of_column_;  // column -> its row
  Eigen::MatrixXd g_;               // g_(c, c') = a_i^T H_R^-1 a_j, i, j the rows of columns c, c' (kept columns)
  Eigen::MatrixXd y_;               // y_(:, c) = L^-1 P a_i (Cholesky back-ends; empty for LU)
  int num_columns_ = 0;
  Eigen::VectorXd capacitance_scale_;                 // s^-1/2
  Eigen::PartialPivLU<Eigen::MatrixXd> capacitance_;  // s^-1/2 C s^-1/2, for the rows of changed_
  Cost cost_;
};

}  // namespace pkm::fem
