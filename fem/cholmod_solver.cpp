// CHOLMOD back-end of LinearSolver (SuiteSparse stays inside this file).
#include <cholmod.h>
#include <fmt/format.h>

#include <chrono>

#include "fem/error.hpp"
#include "fem/linear_solver.hpp"

namespace pkm::fem {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class CholmodSolver final : public LinearSolver {
 public:
  CholmodSolver(const SolverOptions& o, bool supernodal) : options_(o), supernodal_(supernodal) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    common_.final_ll = 1;  // LL^T also for simplicial: a negative pivot is reported
  }
  ~CholmodSolver() override {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  void factorize(const SparseMatrix& a) override {
    if (!a.isCompressed() || a.rows() != a.cols()) throw InputError("cholmod: need a compressed square matrix");
    cholmod_sparse m = view(a);
    const auto t0 = std::chrono::steady_clock::now();
    if (factor_ == nullptr || factor_->n != static_cast<std::size_t>(a.rows())) {
      if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
      factor_ = cholmod_analyze(&m, &common_);
      check_status("analyze");
      stats_.factor_flops = common_.fl;
      stats_.factor_nonzeros = common_.lnz;
    }
    stats_.analyze_seconds = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    cholmod_factorize(&m, factor_, &common_);
    stats_.factor_seconds = seconds_since(t1);
    stats_.n = a.rows();
    stats_.matrix_nonzeros = a.nonZeros();
    stats_.peak_memory_bytes = static_cast<double>(common_.memory_usage);
    if (common_.status == CHOLMOD_NOT_POSDEF) {
      const auto k = static_cast<std::int64_t>(factor_->minor);
      const auto* perm = static_cast<const int*>(factor_->Perm);
      const std::int64_t col = (perm != nullptr && k < a.rows()) ? perm[k] : k;
      throw SolverError(fmt::format("{}: matrix is not positive definite, i.e. singular or indefinite (pivot {} of {}, input column {})",
                                    backend_name(backend()), k, a.rows(), col),
                        col);
    }
    check_status("factorize");
    check_conditioning(a.rows());
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) override {
    if (factor_ == nullptr || !valid_) throw SolverError("cholmod: solve() without a valid factorization");
    Eigen::MatrixXd b = rhs;
    cholmod_dense bd{};
    bd.nrow = static_cast<std::size_t>(b.rows());
    bd.ncol = static_cast<std::size_t>(b.cols());
    bd.nzmax = bd.nrow * bd.ncol;
    bd.d = bd.nrow;
    bd.x = b.data();
    bd.xtype = CHOLMOD_REAL;
    bd.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &bd, &common_);
    check_status("solve");
    Eigen::MatrixXd out = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(x->x), b.rows(), b.cols());
    cholmod_free_dense(&x, &common_);
    return out;
  }

  const SolverStats& stats() const override { return stats_; }

 private:
  SolverBackend backend() const {
    return supernodal_ ? SolverBackend::CholmodSupernodal : SolverBackend::CholmodSimplicial;
  }

  static cholmod_sparse view(const SparseMatrix& a) {
    cholmod_sparse m{};
    m.nrow = static_cast<std::size_t>(a.rows());
    m.ncol = static_cast<std::size_t>(a.cols());
    m.nzmax = static_cast<std::size_t>(a.nonZeros());
    m.p = const_cast<int*>(a.outerIndexPtr());
    m.i = const_cast<int*>(a.innerIndexPtr());
    m.x = const_cast<double*>(a.valuePtr());
    m.stype = 1;  // upper triangle stored
    m.itype = CHOLMOD_INT;
    m.xtype = CHOLMOD_REAL;
    m.dtype = CHOLMOD_DOUBLE;
    m.sorted = 1;
    m.packed = 1;
    return m;
  }

  void check_status(const char* step) {
    valid_ = false;
    if (common_.status == CHOLMOD_OUT_OF_MEMORY) {
      throw SolverError(fmt::format("{}: out of memory in {}", backend_name(backend()), step));
    }
    if (common_.status < CHOLMOD_OK) {
      throw SolverError(fmt::format("{}: {} failed with CHOLMOD status {}", backend_name(backend()), step,
                                    common_.status));
    }
    valid_ = true;
  }

  // Smallest and largest diagonal of L; the column of the smallest is named on failure.
  void check_conditioning(std::int64_t n) {
    double dmin = std::numeric_limits<double>::infinity();
    double dmax = 0.0;
    std::int64_t kmin = -1;
    const auto* lx = static_cast<const double*>(factor_->x);
    if (factor_->is_super) {
      const auto* super = static_cast<const int*>(factor_->super);
      const auto* pi = static_cast<const int*>(factor_->pi);
      const auto* px = static_cast<const int*>(factor_->px);
      for (std::size_t s = 0; s < factor_->nsuper; ++s) {
        const int nrow = pi[s + 1] - pi[s];
        for (int k = super[s]; k < super[s + 1]; ++k) {
          const int j = k - super[s];
          const double d = std::abs(lx[px[s] + static_cast<std::int64_t>(j) * nrow + j]);
          if (d < dmin) {
            dmin = d;
            kmin = k;
          }
          dmax = std::max(dmax, d);
        }
      }
    } else {
      const auto* lp = static_cast<const int*>(factor_->p);
      for (std::int64_t k = 0; k < n; ++k) {
        const double d = std::abs(lx[lp[k]]);
        if (d < dmin) {
          dmin = d;
          kmin = k;
        }
        dmax = std::max(dmax, d);
      }
    }
    const double rcond = (dmax > 0.0) ? (dmin / dmax) * (dmin / dmax) : 0.0;
    stats_.rcond = rcond;
    if (!(rcond >= options_.min_rcond)) {
      valid_ = false;
      const auto* perm = static_cast<const int*>(factor_->Perm);
      const std::int64_t col = (perm != nullptr && kmin >= 0) ? perm[kmin] : kmin;
      throw SolverError(
          fmt::format("{}: matrix is singular or ill-conditioned (rcond estimate {:.3e} < {:.1e}; "
                      "smallest pivot at input column {})",
                      backend_name(backend()), rcond, options_.min_rcond, col),
          col);
    }
  }

  SolverOptions options_;
  bool supernodal_;
  bool valid_ = false;
  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  SolverStats stats_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_cholmod_solver(const SolverOptions& o, bool supernodal) {
  return std::make_unique<CholmodSolver>(o, supernodal);
}

}  // namespace pkm::fem
