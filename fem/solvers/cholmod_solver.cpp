// CHOLMOD back-end of LinearSolver (SuiteSparse stays inside this file).
#include <cholmod.h>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "core/stopwatch.hpp"
#include "fem/error.hpp"
#include "fem/solvers/linear_solver.hpp"
#include "fem/solvers/supernodal_forward.hpp"

namespace pkm::fem {
namespace {

// Sets the calling thread's OpenMP thread count for one scope and restores it.
class OmpThreads {
 public:
  explicit OmpThreads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~OmpThreads() { omp_set_num_threads(saved_); }
  OmpThreads(const OmpThreads&) = delete;
  OmpThreads& operator=(const OmpThreads&) = delete;

 private:
  int saved_;
};

using core::seconds_since;

// From this size on, Ordering::Default with column groups uses grouped METIS.
constexpr Eigen::Index kGroupedMetisMinColumns = 20000;

class CholmodSolver final : public LinearSolver, public ForwardSubstitution {
 public:
  CholmodSolver(const SolverOptions& o, bool supernodal) : options_(o), supernodal_(supernodal) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    common_.final_ll = 1;  // LL^T also for simplicial: a negative pivot is reported
    if (o.ordering != Ordering::Default) {
      common_.nmethods = 1;
      common_.method[0].ordering = o.ordering == Ordering::Amd ? CHOLMOD_AMD : CHOLMOD_METIS;
      common_.postorder = 1;
    }
  }
  ~CholmodSolver() override {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  void factorize(const SparseMatrix& a) override {
    const OmpThreads omp(options_.openmp_threads);
    if (!a.isCompressed() || a.rows() != a.cols()) throw InputError("cholmod: need a compressed square matrix");
    cholmod_sparse m = view(a);
    forward_.reset();
    const auto t0 = std::chrono::steady_clock::now();
    if (factor_ == nullptr || factor_->n != static_cast<std::size_t>(a.rows())) {
      if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
      std::vector<int> perm = grouped_metis_permutation(a);
      if (perm.empty()) {
        factor_ = cholmod_analyze(&m, &common_);
      } else {
        const int nmethods = common_.nmethods;
        const int ordering = common_.method[0].ordering;
        common_.nmethods = 1;
        common_.method[0].ordering = CHOLMOD_GIVEN;
        factor_ = cholmod_analyze_p(&m, perm.data(), nullptr, 0, &common_);
        common_.nmethods = nmethods;
        common_.method[0].ordering = ordering;
      }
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
      valid_ = false;  // a partial factor: no solve on it
      const auto k = static_cast<std::int64_t>(factor_->minor);
      const auto* perm = static_cast<const int*>(factor_->Perm);
      const std::int64_t col = (perm != nullptr && k < a.rows()) ? perm[k] : k;
      throw SolverError(
          fmt::format(
              "{}: matrix is not positive definite, i.e. singular or indefinite (pivot {} of {}, input column {})",
              backend_name(backend()), k, a.rows(), col),
          col);
    }
    check_status("factorize");
    check_conditioning(a.rows());
    // The sparse forward substitution over the factor's supernodes (LL^T, int indices).
    if (factor_->is_super != 0 && factor_->is_ll != 0) forward_ = std::make_unique<SupernodalForward>(factor_);
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) override {
    const OmpThreads omp(options_.openmp_threads);
    if (factor_ == nullptr || !valid_) throw SolverError("cholmod: solve() without a valid factorization");
    Eigen::MatrixXd b = rhs;
    cholmod_dense bd = dense_view(b);
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &bd, &common_);
    check_status("solve");
    return take_dense(x);
  }

  Eigen::MatrixXd solve_forward(const Eigen::MatrixXd& rhs) override {
    const OmpThreads omp(options_.openmp_threads);
    if (factor_ == nullptr || !valid_) throw SolverError("cholmod: solve_forward() without a valid factorization");
    if (factor_->is_ll == 0) return {};  // LDL^T: not L L^T
    Eigen::MatrixXd b = rhs;
    cholmod_dense bd = dense_view(b);
    cholmod_dense* pb = cholmod_solve(CHOLMOD_P, factor_, &bd, &common_);
    check_status("solve (P)");
    cholmod_dense* y = cholmod_solve(CHOLMOD_L, factor_, pb, &common_);
    cholmod_free_dense(&pb, &common_);
    check_status("solve (L)");
    return take_dense(y);
  }

  Eigen::MatrixXd solve_forward(const Eigen::MatrixXd& rhs, std::span<const int> rows) override {
    if (factor_ == nullptr || !valid_) throw SolverError("cholmod: solve_forward() without a valid factorization");
    if (!forward_) return solve_forward(rhs);
    return forward_->solve(rhs, rows);
  }
  bool sparse_forward() const override { return forward_ != nullptr; }
  double forward_flops(std::span<const int> rows) const override {
    return forward_ ? forward_->flops(rows) : 2.0 * stats_.factor_nonzeros;
  }
  std::vector<std::pair<int, int>> forward_support(std::span<const int> rows) const override {
    if (forward_) return forward_->support(rows);
    if (rows.empty()) return {};
    return {{0, static_cast<int>(stats_.n)}};
  }
  std::int64_t forward_order(std::span<const int> rows) const override {
    return forward_ ? forward_->first_pivot(rows) : 0;
  }

  const SolverStats& stats() const override { return stats_; }
  ForwardSubstitution* forward_substitution() override { return this; }

  void set_column_groups(std::vector<int> groups) override { groups_ = std::move(groups); }

 private:
  // METIS on the graph of column groups, expanded to columns (empty: not applicable).
  std::vector<int> grouped_metis_permutation(const SparseMatrix& a) {
    const bool metis = options_.ordering == Ordering::Metis ||
                       (options_.ordering == Ordering::Default && a.rows() >= kGroupedMetisMinColumns);
    if (!metis || groups_.size() != static_cast<std::size_t>(a.rows())) return {};
    const int ng = 1 + *std::max_element(groups_.begin(), groups_.end());
    // Upper pattern of the group graph: entry (min, max) for every matrix entry.
    std::vector<std::vector<int>> cols(static_cast<std::size_t>(ng));
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      for (int p = a.outerIndexPtr()[j]; p < a.outerIndexPtr()[j + 1]; ++p) {
        int gi = groups_[static_cast<std::size_t>(a.innerIndexPtr()[p])];
        int gj = groups_[static_cast<std::size_t>(j)];
        if (gi > gj) std::swap(gi, gj);
        cols[static_cast<std::size_t>(gj)].push_back(gi);
      }
    }
    std::vector<int> bp(static_cast<std::size_t>(ng) + 1, 0);
    std::vector<int> bi;
    for (int g = 0; g < ng; ++g) {
      auto& c = cols[static_cast<std::size_t>(g)];
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      bi.insert(bi.end(), c.begin(), c.end());
      bp[static_cast<std::size_t>(g) + 1] = static_cast<int>(bi.size());
      std::vector<int>().swap(c);
    }
    cholmod_sparse b{};
    b.nrow = b.ncol = static_cast<std::size_t>(ng);
    b.nzmax = bi.size();
    b.p = bp.data();
    b.i = bi.data();
    b.stype = 1;
    b.itype = CHOLMOD_INT;
    b.xtype = CHOLMOD_PATTERN;
    b.dtype = CHOLMOD_DOUBLE;
    b.sorted = 1;
    b.packed = 1;
    std::vector<int> gperm(static_cast<std::size_t>(ng));
    if (!cholmod_metis(&b, nullptr, 0, 1, gperm.data(), &common_)) return {};
    // Expand: the columns of each group, groups in METIS order.
    std::vector<int> start(static_cast<std::size_t>(ng) + 1, 0);
    for (int g : groups_) ++start[static_cast<std::size_t>(g) + 1];
    for (int g = 0; g < ng; ++g) start[static_cast<std::size_t>(g) + 1] += start[static_cast<std::size_t>(g)];
    std::vector<int> members(groups_.size());
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (std::size_t c = 0; c < groups_.size(); ++c)
        members[static_cast<std::size_t>(fill[static_cast<std::size_t>(groups_[c])]++)] = static_cast<int>(c);
    }
    std::vector<int> perm;
    perm.reserve(groups_.size());
    for (int g : gperm)
      for (int q = start[static_cast<std::size_t>(g)]; q < start[static_cast<std::size_t>(g) + 1]; ++q)
        perm.push_back(members[static_cast<std::size_t>(q)]);
    return perm;
  }

  SolverBackend backend() const {
    return supernodal_ ? SolverBackend::CholmodSupernodal : SolverBackend::CholmodSimplicial;
  }

  // A CHOLMOD view of a column-major dense matrix (no copy).
  static cholmod_dense dense_view(Eigen::MatrixXd& b) {
    cholmod_dense d{};
    d.nrow = static_cast<std::size_t>(b.rows());
    d.ncol = static_cast<std::size_t>(b.cols());
    d.nzmax = d.nrow * d.ncol;
    d.d = d.nrow;
    d.x = b.data();
    d.xtype = CHOLMOD_REAL;
    d.dtype = CHOLMOD_DOUBLE;
    return d;
  }

  // Copies a CHOLMOD result into an Eigen matrix and frees it.
  Eigen::MatrixXd take_dense(cholmod_dense* x) {
    Eigen::MatrixXd out = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(x->x), static_cast<Eigen::Index>(x->nrow),
                                                      static_cast<Eigen::Index>(x->ncol));
    cholmod_free_dense(&x, &common_);
    return out;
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
      throw SolverError(
          fmt::format("{}: {} failed with CHOLMOD status {}", backend_name(backend()), step, common_.status));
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
      throw SolverError(fmt::format("{}: matrix is singular or ill-conditioned (rcond estimate {:.3e} < {:.1e}; "
                                    "smallest pivot at input column {})",
                                    backend_name(backend()), rcond, options_.min_rcond, col),
                        col);
    }
  }

  SolverOptions options_;
  std::vector<int> groups_;
  bool supernodal_;
  bool valid_ = false;
  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  std::unique_ptr<SupernodalForward> forward_;
  SolverStats stats_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_cholmod_solver(const SolverOptions& o, bool supernodal) {
  return std::make_unique<CholmodSolver>(o, supernodal);
}

}  // namespace pkm::fem
