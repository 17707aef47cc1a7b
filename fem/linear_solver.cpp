#include "fem/linear_solver.hpp"

#include <fmt/format.h>

#include "fem/error.hpp"

namespace pkm::fem {

std::unique_ptr<LinearSolver> make_cholmod_solver(const SolverOptions& options, bool supernodal);
std::unique_ptr<LinearSolver> make_umfpack_solver(const SolverOptions& options);

const char* backend_name(SolverBackend b) {
  switch (b) {
    case SolverBackend::CholmodSupernodal: return "cholmod-supernodal";
    case SolverBackend::CholmodSimplicial: return "cholmod-simplicial";
    case SolverBackend::Umfpack: return "umfpack";
  }
  return "?";
}

void validate(const SolverOptions& o) {
  if (!(o.min_rcond >= 0.0 && o.min_rcond < 1.0)) {
    throw InputError(fmt::format("SolverOptions: min_rcond must be in [0, 1), got {}", o.min_rcond));
  }
  if (o.backend != SolverBackend::CholmodSupernodal && o.backend != SolverBackend::CholmodSimplicial &&
      o.backend != SolverBackend::Umfpack) {
    throw InputError("SolverOptions: unknown backend");
  }
  if (o.openmp_threads < 1) {
    throw InputError(fmt::format("SolverOptions: openmp_threads must be >= 1, got {}", o.openmp_threads));
  }
  if (o.ordering != Ordering::Default && o.ordering != Ordering::Amd && o.ordering != Ordering::Metis) {
    throw InputError("SolverOptions: unknown ordering");
  }
}

std::unique_ptr<LinearSolver> make_linear_solver(const SolverOptions& o) {
  validate(o);
  switch (o.backend) {
    case SolverBackend::CholmodSupernodal: return make_cholmod_solver(o, true);
    case SolverBackend::CholmodSimplicial: return make_cholmod_solver(o, false);
    case SolverBackend::Umfpack: return make_umfpack_solver(o);
  }
  return nullptr;
}

Eigen::MatrixXd symmetric_multiply(const SparseMatrix& upper, const Eigen::MatrixXd& x) {
  // y = (U + U^T - diag) x, one pass over the stored upper triangle per column of x.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(upper.rows(), x.cols());
  const int* cp = upper.outerIndexPtr();
  const int* ri = upper.innerIndexPtr();
  const double* v = upper.valuePtr();
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double* xc = x.col(c).data();
    double* yc = y.col(c).data();
    for (Eigen::Index j = 0; j < upper.cols(); ++j) {
      double acc = 0.0;
      const double xj = xc[j];
      for (int p = cp[j]; p < cp[j + 1]; ++p) {
        const int i = ri[p];
        acc += v[p] * xc[i];
        if (i != j) yc[i] += v[p] * xj;
      }
      yc[j] += acc;
    }
  }
  return y;
}

}  // namespace pkm::fem
