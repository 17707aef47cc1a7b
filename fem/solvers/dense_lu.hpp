#pragma once
// LU factorization with partial pivoting of a dense square matrix, by LAPACK (OpenBLAS's
// dgetrf, BLAS-3 and threaded: the capacitance matrices of active_set_matrix.hpp reach a few
// thousand rows, where it is several times faster than Eigen's PartialPivLU), with the
// reciprocal condition estimate in the 1-norm (dgecon).
#include <vector>

#include <Eigen/Core>

namespace pkm::fem {

class DenseLu {
 public:
  /// Factorizes `a` (taken by value: LAPACK overwrites it). An exactly singular matrix gives
  /// min_abs_pivot() = 0 and rcond() = 0; solve() is then not allowed.
  void compute(Eigen::MatrixXd a);
  [[nodiscard]] double min_abs_pivot() const { return min_abs_pivot_; }
  [[nodiscard]] double rcond() const { return rcond_; }
  /// x = A^-1 b. Throws std::logic_error without a non-singular factorization.
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  Eigen::MatrixXd lu_;
  std::vector<int> pivots_;
  double min_abs_pivot_ = 0.0;
  double rcond_ = 0.0;
};

}  // namespace pkm::fem
