#include "fem/solvers/supernodal_forward.hpp"

#include <cholmod.h>
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

extern "C" {
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb);
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc);
}

namespace pkm::fem {

SupernodalForward::SupernodalForward(const cholmod_factor_struct* factor) : factor_(factor) {
  const cholmod_factor& l = *factor;
  if (l.is_super == 0 || l.is_ll == 0 || l.itype != CHOLMOD_INT || l.xtype != CHOLMOD_REAL)
    throw std::invalid_argument(fmt::format(
        "SupernodalForward: need a real supernodal LL^T factor with int indices (is_super {}, is_ll {}, itype {})",
        l.is_super, l.is_ll, l.itype));
  const auto n = static_cast<std::size_t>(l.n);
  const auto* perm = static_cast<const int*>(l.Perm);
  inverse_perm_.resize(n);
  for (std::size_t k = 0; k < n; ++k) inverse_perm_[static_cast<std::size_t>(perm[k])] = static_cast<int>(k);
  const auto* super = static_cast<const int*>(l.super);
  const auto* pi = static_cast<const int*>(l.pi);
  const auto* ls = static_cast<const int*>(l.s);
  const auto ns = static_cast<std::size_t>(l.nsuper);
  super_of_column_.resize(n);
  parent_.assign(ns, -1);
  flops_of_.resize(ns);
  for (std::size_t s = 0; s < ns; ++s)
    for (int k = super[s]; k < super[s + 1]; ++k) super_of_column_[static_cast<std::size_t>(k)] = static_cast<int>(s);
  for (std::size_t s = 0; s < ns; ++s) {
    const int nscol = super[s + 1] - super[s];
    const int nsrow = pi[s + 1] - pi[s];
    if (nsrow > nscol) parent_[s] = super_of_column_[static_cast<std::size_t>(ls[pi[s] + nscol])];
    const double c = nscol, r = nsrow - nscol;
    flops_of_[s] = c * c + 2.0 * r * c;  // triangular solve + update, per right-hand side
  }
}

std::vector<int> SupernodalForward::reach(std::span<const int> rows) const {
  std::vector<int> out;
  std::vector<char> seen(parent_.size(), 0);
  for (int r : rows) {
    for (int s = super_of_column_[static_cast<std::size_t>(inverse_perm_[static_cast<std::size_t>(r)])];
         s >= 0 && seen[static_cast<std::size_t>(s)] == 0; s = parent_[static_cast<std::size_t>(s)]) {
      seen[static_cast<std::size_t>(s)] = 1;
      out.push_back(s);
    }
  }
  std::sort(out.begin(), out.end());  // children before parents (CHOLMOD orders supernodes so)
  return out;
}

double SupernodalForward::flops(std::span<const int> rows) const {
  double f = 0.0;
  for (int s : reach(rows)) f += flops_of_[static_cast<std::size_t>(s)];
  return f;
}

std::vector<std::pair<int, int>> SupernodalForward::support(std::span<const int> rows) const {
  const auto* super = static_cast<const int*>(factor_->super);
  std::vector<std::pair<int, int>> out;
  for (int s : reach(rows)) {
    const int first = super[static_cast<std::size_t>(s)], end = super[static_cast<std::size_t>(s) + 1];
    if (!out.empty() && out.back().second == first) {
      out.back().second = end;
    } else {
      out.emplace_back(first, end);
    }
  }
  return out;
}

std::int64_t SupernodalForward::first_pivot(std::span<const int> rows) const {
  int first = std::numeric_limits<int>::max();
  for (int r : rows) first = std::min(first, inverse_perm_[static_cast<std::size_t>(r)]);
  return first;
}

Eigen::MatrixXd SupernodalForward::solve(const Eigen::MatrixXd& b, std::span<const int> rows) const {
  const cholmod_factor& l = *factor_;
  const auto n = static_cast<Eigen::Index>(l.n);
  if (b.rows() != n)
    throw std::invalid_argument(fmt::format("SupernodalForward::solve: {} rows for a factor of {}", b.rows(), n));
  const Eigen::Index m = b.cols();
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(n, m);
  for (int r : rows) y.row(inverse_perm_[static_cast<std::size_t>(r)]) = b.row(r);
  if (m == 0) return y;
  const auto* super = static_cast<const int*>(l.super);
  const auto* pi = static_cast<const int*>(l.pi);
  const auto* px = static_cast<const int*>(l.px);
  const auto* ls = static_cast<const int*>(l.s);
  const auto* lx = static_cast<const double*>(l.x);
  const int ldy = static_cast<int>(n), nrhs = static_cast<int>(m);
  const double one = 1.0, zero = 0.0;
  std::vector<double> t;
  for (int s : reach(rows)) {
    const auto su = static_cast<std::size_t>(s);
    const int k1 = super[su];
    const int nscol = super[su + 1] - k1;
    const int nsrow = pi[su + 1] - pi[su];
    const double* ls_block = lx + px[su];  // nsrow x nscol, column-major
    double* ys = y.data() + k1;
    dtrsm_("L", "L", "N", "N", &nscol, &nrhs, &one, ls_block, &nsrow, ys, &ldy);
    const int below = nsrow - nscol;
    if (below == 0) continue;
    t.resize(static_cast<std::size_t>(below) * static_cast<std::size_t>(m));
    dgemm_("N", "N", &below, &nrhs, &nscol, &one, ls_block + nscol, &nsrow, ys, &ldy, &zero, t.data(), &below);
    const int* rows_below = ls + pi[su] + nscol;
    for (Eigen::Index c = 0; c < m; ++c) {
      double* yc = y.data() + c * n;
      const double* tc = t.data() + c * below;
      for (int i = 0; i < below; ++i) yc[rows_below[i]] -= tc[i];
    }
  }
  return y;
}

}  // namespace pkm::fem
