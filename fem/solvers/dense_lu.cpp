#include "fem/solvers/dense_lu.hpp"

#include <fmt/format.h>

#include <stdexcept>

extern "C" {
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
             double* work, int* iwork, int* info);
}

namespace pkm::fem {

void DenseLu::compute(Eigen::MatrixXd a) {
  if (a.rows() != a.cols())
    throw std::invalid_argument(fmt::format("DenseLu: {} x {} is not square", a.rows(), a.cols()));
  const int n = static_cast<int>(a.rows());
  min_abs_pivot_ = 0.0;
  rcond_ = 0.0;
  lu_ = std::move(a);
  pivots_.assign(static_cast<std::size_t>(n), 0);
  if (n == 0) return;
  const double anorm = lu_.cwiseAbs().colwise().sum().maxCoeff();  // 1-norm, before dgetrf overwrites
  int info = 0;
  dgetrf_(&n, &n, lu_.data(), &n, pivots_.data(), &info);
  if (info < 0) throw std::logic_error(fmt::format("DenseLu: dgetrf argument {} is invalid", -info));
  if (info > 0) return;  // U(info, info) = 0: exactly singular
  min_abs_pivot_ = lu_.diagonal().cwiseAbs().minCoeff();
  std::vector<double> work(4 * static_cast<std::size_t>(n));
  std::vector<int> iwork(static_cast<std::size_t>(n));
  dgecon_("1", &n, lu_.data(), &n, &anorm, &rcond_, work.data(), iwork.data(), &info);
  if (info != 0) rcond_ = 0.0;
}

Eigen::VectorXd DenseLu::solve(const Eigen::VectorXd& b) const {
  if (!(min_abs_pivot_ > 0.0)) throw std::logic_error("DenseLu::solve: no non-singular factorization");
  if (b.size() != lu_.rows())
    throw std::invalid_argument(fmt::format("DenseLu::solve: {} entries for {} rows", b.size(), lu_.rows()));
  Eigen::VectorXd x = b;
  const int n = static_cast<int>(lu_.rows()), one = 1;
  int info = 0;
  dgetrs_("N", &n, &one, lu_.data(), &n, pivots_.data(), x.data(), &n, &info);
  if (info != 0) throw std::logic_error(fmt::format("DenseLu::solve: dgetrs info {}", info));
  return x;
}

}  // namespace pkm::fem
