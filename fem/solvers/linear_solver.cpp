#include "fem/solvers/linear_solver.hpp"

#include <fmt/format.h>

#include "fem/error.hpp"

namespace pkm::fem {

std::unique_ptr<LinearSolver> make_cholmod_solver(const SolverOptions& options, bool supernodal);
std::unique_ptr<LinearSolver> make_umfpack_solver(const SolverOptions& options);

const char* backend_name(SolverBackend b) {
  switch (b) {
    case SolverBackend::CholmodSupernodal:
      return "cholmod-supernodal";
    case SolverBackend::CholmodSimplicial:
      return "cholmod-simplicial";
    case SolverBackend::Umfpack:
      return "umfpack";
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
    case SolverBackend::CholmodSupernodal:
      return make_cholmod_solver(o, true);
    case SolverBackend::CholmodSimplicial:
      return make_cholmod_solver(o, false);
    case SolverBackend::Umfpack:
      return make_umfpack_solver(o);
  }
  return nullptr;
}

Eigen::MatrixXd symmetric_multiply(const SparseMatrix& upper, const Eigen::MatrixXd& x) {
  // y = (U + U^T - diag) x in one pass over the stored upper triangle; x and y row-major so
  // that each nonzero updates all right-hand sides with contiguous loads.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMajor xr = x;
  RowMajor yr = RowMajor::Zero(x.rows(), x.cols());
  const Eigen::Index nc = x.cols();
  const int* cp = upper.outerIndexPtr();
  const int* ri = upper.innerIndexPtr();
  const double* v = upper.valuePtr();
  for (Eigen::Index j = 0; j < upper.cols(); ++j) {
    const double* xj = xr.data() + j * nc;
    double* yj = yr.data() + j * nc;
    for (int p = cp[j]; p < cp[j + 1]; ++p) {
      const Eigen::Index i = ri[p];
      const double a = v[p];
      const double* xi = xr.data() + i * nc;
      for (Eigen::Index c = 0; c < nc; ++c) yj[c] += a * xi[c];
      if (i != j) {
        double* yi = yr.data() + i * nc;
        for (Eigen::Index c = 0; c < nc; ++c) yi[c] += a * xj[c];
      }
    }
  }
  return yr;
}

}  // namespace pkm::fem
