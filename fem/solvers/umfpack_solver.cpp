// UMFPACK back-end of LinearSolver (SuiteSparse stays inside this file). Expands the
// upper triangle to the full matrix and factorizes P A Q = L U.
#include <fmt/format.h>
#include <umfpack.h>

#include <chrono>
#include <vector>

#include "fem/error.hpp"
#include "fem/solvers/linear_solver.hpp"

namespace pkm::fem {
namespace {

class UmfpackSolver final : public LinearSolver {
 public:
  explicit UmfpackSolver(const SolverOptions& o) : options_(o) { umfpack_di_defaults(control_); }
  ~UmfpackSolver() override { release(); }
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;

  void factorize(const SparseMatrix& upper) override {
    release();
    full_ = SparseMatrix(upper.selfadjointView<Eigen::Upper>());
    full_.makeCompressed();
    const int n = static_cast<int>(full_.rows());
    double info[UMFPACK_INFO];
    const auto t0 = std::chrono::steady_clock::now();
    int status = umfpack_di_symbolic(n, n, full_.outerIndexPtr(), full_.innerIndexPtr(), full_.valuePtr(), &symbolic_,
                                     control_, info);
    check(status, "symbolic");
    const auto t1 = std::chrono::steady_clock::now();
    status = umfpack_di_numeric(full_.outerIndexPtr(), full_.innerIndexPtr(), full_.valuePtr(), symbolic_, &numeric_,
                                control_, info);
    const auto t2 = std::chrono::steady_clock::now();
    stats_.n = n;
    stats_.matrix_nonzeros = upper.nonZeros();
    stats_.analyze_seconds = std::chrono::duration<double>(t1 - t0).count();
    stats_.factor_seconds = std::chrono::duration<double>(t2 - t1).count();
    stats_.factor_flops = info[UMFPACK_FLOPS];
    stats_.factor_nonzeros = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
    stats_.rcond = info[UMFPACK_RCOND];
    stats_.peak_memory_bytes = info[UMFPACK_PEAK_MEMORY] * info[UMFPACK_SIZE_OF_UNIT];
    if (status == UMFPACK_WARNING_singular_matrix || !(stats_.rcond >= options_.min_rcond)) {
      release();
      throw SolverError(fmt::format("umfpack: matrix is singular or ill-conditioned (rcond {:.3e} < {:.1e})",
                                    info[UMFPACK_RCOND], options_.min_rcond));
    }
    check(status, "numeric");
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) override {
    if (numeric_ == nullptr) throw SolverError("umfpack: solve() without a valid factorization");
    Eigen::MatrixXd x(rhs.rows(), rhs.cols());
    double info[UMFPACK_INFO];
    for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
      const int status = umfpack_di_solve(UMFPACK_A, full_.outerIndexPtr(), full_.innerIndexPtr(), full_.valuePtr(),
                                          x.col(c).data(), rhs.col(c).data(), numeric_, control_, info);
      check(status, "solve");
    }
    return x;
  }

  const SolverStats& stats() const override { return stats_; }

 private:
  void check(int status, const char* step) {
    if (status == UMFPACK_OK) return;
    release();
    if (status == UMFPACK_ERROR_out_of_memory) throw SolverError(fmt::format("umfpack: out of memory in {}", step));
    throw SolverError(fmt::format("umfpack: {} failed with status {}", step, status));
  }
  void release() {
    if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
    if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
    numeric_ = nullptr;
    symbolic_ = nullptr;
  }

  SolverOptions options_;
  double control_[UMFPACK_CONTROL]{};
  SparseMatrix full_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  SolverStats stats_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_umfpack_solver(const SolverOptions& o) {
  return std::make_unique<UmfpackSolver>(o);
}

}  // namespace pkm::fem
