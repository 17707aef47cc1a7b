#include "fem/contact/active_set_matrix.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/SparseCore>
#include "core/stopwatch.hpp"

extern "C" void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
                       const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace pkm::fem {
namespace {

using core::seconds_since;

double dot(const SparseRow& a, const Eigen::Ref<const Eigen::VectorXd>& x) {
  double v = 0.0;
  for (const auto& [r, c] : a) v += c * x(r);
  return v;
}

// Right-hand sides per multi-column solve of H_R (a 212k-DOF block of 64 is ~110 MB; with the
// solver's copies of the right-hand side and the solution, ~4-5 times that at the peak).
constexpr Eigen::Index kColumnBlock = 64;
// The kept columns L^-1 P a_j (on the rows they reach) may take this much memory; a change that
// needs more is refactorized.
constexpr double kMaxColumnBytes = 4e9;
// A scaled capacitance matrix with a smaller pivot or reciprocal condition estimate is not
// trusted: H_S is factorized instead (which reports a singular H_S itself). A removed row
// whose structure stiffness along it is k_s has the scaled pivot ~ k_s / (2 k) (~5e-3 for a
// penalty 100 times the local stiffness); 0 when the row was the only support.
constexpr double kMinScaledPivot = 1e-10;
constexpr double kMinCapacitanceRcond = 1e-12;
// Relative residual above which one step of iterative refinement follows an updated solve.
constexpr double kRefineResidual = 1e-10;

}  // namespace

std::vector<int> ActiveSetMatrix::pattern_of(const std::vector<int>& rows) const {
  std::vector<int> cols;
  for (int row : rows)
    for (const auto& [c, v] : rows_[static_cast<std::size_t>(row)]) cols.push_back(c);
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  return cols;
}

ActiveSetMatrix::ActiveSetMatrix(SparseMatrix k_upper, std::vector<SparseRow> rows, std::vector<double> springs,
                                 const SolverOptions& solver, std::vector<int> groups, bool low_rank)
    : k_(std::move(k_upper)),
      rows_(std::move(rows)),
      springs_(std::move(springs)),
      solver_(make_linear_solver(solver)),
      low_rank_(low_rank),
      column_of_(rows_.size(), -1) {
  if (springs_.size() != rows_.size())
    throw std::invalid_argument(fmt::format("ActiveSetMatrix: {} springs for {} rows", springs_.size(), rows_.size()));
  for (std::size_t i = 0; i < springs_.size(); ++i)
    if (!(springs_[i] > 0.0))
      throw std::invalid_argument(fmt::format("ActiveSetMatrix: spring {} of row {} is not > 0", springs_[i], i));
  if (!groups.empty()) solver_->set_column_groups(std::move(groups));
}

ActiveSetMatrix::~ActiveSetMatrix() = default;

void ActiveSetMatrix::factorize(const std::vector<char>& set) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::Triplet<double, int>> trip;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    // Every row enters the pattern (zero when not in the set): one symbolic analysis.
    const double k = set[i] != 0 ? springs_[i] : 0.0;
    for (const auto& [r, v] : rows_[i])
      for (const auto& [q, w] : rows_[i])
        if (r <= q) trip.emplace_back(r, q, k * v * w);
  }
  SparseMatrix kc(k_.rows(), k_.cols());
  kc.setFromTriplets(trip.begin(), trip.end());
  SparseMatrix kt = k_ + kc;
  kt.makeCompressed();
  reference_.clear();  // invalid until the factorization succeeds
  has_set_ = false;
  changed_.clear();
  std::fill(column_of_.begin(), column_of_.end(), -1);
  row_of_column_.clear();
  blocks_.clear();
  column_bytes_ = 0.0;
  num_columns_ = 0;
  try {
    solver_->factorize(kt);
  } catch (...) {
    cost_.factor_seconds += seconds_since(t0);
    throw;
  }
  ++cost_.factorizations;
  cost_.factor_seconds += seconds_since(t0);
  reference_ = set;
  current_ = set;
  has_set_ = true;
}

void ActiveSetMatrix::compute_columns(const std::vector<int>& new_rows) {
  const Eigen::Index n = k_.rows();
  const auto total = static_cast<Eigen::Index>(new_rows.size());
  const Eigen::Index end = num_columns_ + total;
  if (end > g_.cols()) {
    const Eigen::Index cap = std::max<Eigen::Index>(2 * g_.cols(), end);
    g_.conservativeResize(cap, cap);
  }
  for (Eigen::Index start = 0; start < total; start += kColumnBlock) {
    const Eigen::Index nb = std::min(kColumnBlock, total - start);
    const Eigen::Index c0 = num_columns_, m = c0 + nb;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, nb);
    std::vector<int> block_rows;
    for (Eigen::Index c = 0; c < nb; ++c) {
      const int row = new_rows[static_cast<std::size_t>(start + c)];
      for (const auto& [r, v] : rows_[static_cast<std::size_t>(row)]) b(r, c) += v;
      block_rows.push_back(row);
    }
    const std::vector<int> pattern = pattern_of(block_rows);
    ForwardSubstitution* forward = solver_->forward_substitution();
    const Eigen::MatrixXd y = forward != nullptr ? forward->solve_forward(b, pattern) : Eigen::MatrixXd();
    if (y.size() != 0) {
      // Cholesky: a_i^T H_R^-1 a_j = y_i^T y_j, y = L^-1 P a (one substitution per row), kept
      // on the rows the block can reach; its entries against every kept block (and itself)
      // over the rows both reach, by OpenBLAS.
      ColumnBlock kept;
      kept.support = forward->forward_support(pattern);
      Eigen::Index rows = 0;
      for (const auto& [first, last] : kept.support) rows += last - first;
      kept.y.resize(rows, nb);
      rows = 0;
      for (const auto& [first, last] : kept.support) {
        kept.y.middleRows(rows, last - first) = y.middleRows(first, last - first);
        rows += last - first;
      }
      kept.first_column = c0;
      // All entries first, then the block is kept (a throw here leaves the kept ones as they were).
      std::vector<Eigen::MatrixXd> against(blocks_.size());
      for (std::size_t q = 0; q < blocks_.size(); ++q) against[q] = gram(blocks_[q], kept);
      const Eigen::MatrixXd self = gram(kept, kept);
      for (std::size_t q = 0; q < blocks_.size(); ++q) {
        const ColumnBlock& a = blocks_[q];
        g_.block(a.first_column, c0, a.y.cols(), nb) = against[q];
        g_.block(c0, a.first_column, nb, a.y.cols()) = against[q].transpose();
      }
      g_.block(c0, c0, nb, nb) = self;
      column_bytes_ += 8.0 * static_cast<double>(kept.y.size());
      blocks_.push_back(std::move(kept));
    } else {
      // LU: x = H_R^-1 a_j, then a_i^T x for every kept column's row.
      auto row_of = [&](Eigen::Index q) {
        return q < c0 ? row_of_column_[static_cast<std::size_t>(q)] : block_rows[static_cast<std::size_t>(q - c0)];
      };
      const Eigen::MatrixXd x = solver_->solve(b);
      for (Eigen::Index c = 0; c < nb; ++c)
        for (Eigen::Index q = 0; q < m; ++q) g_(q, c0 + c) = dot(rows_[static_cast<std::size_t>(row_of(q))], x.col(c));
      g_.block(c0, 0, nb, c0) = g_.block(0, c0, c0, nb).transpose();
      column_bytes_ += 8.0 * static_cast<double>(n * nb);
    }
    // Kept only once computed (a failed solve leaves the kept columns as they were).
    for (Eigen::Index c = 0; c < nb; ++c) {
      row_of_column_.push_back(block_rows[static_cast<std::size_t>(c)]);
      column_of_[static_cast<std::size_t>(block_rows[static_cast<std::size_t>(c)])] = static_cast<int>(c0 + c);
    }
    num_columns_ = static_cast<int>(m);
    cost_.update_rows += nb;
  }
}

Eigen::MatrixXd ActiveSetMatrix::gram(const ColumnBlock& a, const ColumnBlock& b) {
  // The row ranges both blocks reach (increasing, disjoint in each), gathered, then Y_a^T Y_b.
  struct Piece {
    Eigen::Index at_a, at_b, length;
  };
  std::vector<Piece> pieces;
  Eigen::Index shared = 0;
  Eigen::Index off_a = 0, off_b = 0;  // compact row of the current range's first row
  for (std::size_t p = 0, q = 0; p < a.support.size() && q < b.support.size();) {
    const auto [fa, la] = a.support[p];
    const auto [fb, lb] = b.support[q];
    const int lo = std::max(fa, fb), hi = std::min(la, lb);
    if (lo < hi) {
      pieces.push_back({off_a + lo - fa, off_b + lo - fb, hi - lo});
      shared += hi - lo;
    }
    if (la <= lb) {
      off_a += la - fa;
      ++p;
    } else {
      off_b += lb - fb;
      ++q;
    }
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(a.y.cols(), b.y.cols());
  if (shared == 0) return out;
  Eigen::MatrixXd ya(shared, a.y.cols()), yb(shared, b.y.cols());
  Eigen::Index at = 0;
  for (const Piece& piece : pieces) {
    ya.middleRows(at, piece.length) = a.y.middleRows(piece.at_a, piece.length);
    yb.middleRows(at, piece.length) = b.y.middleRows(piece.at_b, piece.length);
    at += piece.length;
  }
  const int ma = static_cast<int>(ya.cols()), mb = static_cast<int>(yb.cols()), k = static_cast<int>(shared);
  const double one = 1.0, zero = 0.0;
  dgemm_("T", "N", &ma, &mb, &k, &one, ya.data(), &k, yb.data(), &k, &zero, out.data(), &ma);
  return out;
}

double ActiveSetMatrix::update_flops(const std::vector<char>& set, std::vector<int>& changed,
                                     std::vector<int>& fresh) const {
  changed.clear();
  fresh.clear();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if ((set[i] != 0) == (reference_[i] != 0)) continue;
    changed.push_back(static_cast<int>(i));
    if (column_of_[i] < 0) fresh.push_back(static_cast<int>(i));
  }
  const double d = static_cast<double>(changed.size());
  const double n = static_cast<double>(k_.rows());
  // Fresh rows in the order of their first pivot, so that a block's rows share their paths in
  // the elimination tree. A block costs its substitution flops per right-hand side (those of
  // the union of its rows' paths) times (its columns + kBlockOverheadColumns), and its entries
  // against all kept columns at most 2 x support x columns x kept.
  std::vector<std::pair<std::int64_t, int>> keyed;
  keyed.reserve(fresh.size());
  // Without a Cholesky factor (LU) the cost model takes a full solve per right-hand side:
  // every row reached, 2 nnz(L U) flops, no order.
  const ForwardSubstitution* forward = solver_->forward_substitution();
  for (int row : fresh)
    keyed.emplace_back(forward != nullptr ? forward->forward_order(pattern_of(std::vector<int>{row})) : 0, row);
  std::sort(keyed.begin(), keyed.end());
  double flops = 2.0 / 3.0 * d * d * d;
  double bytes = column_bytes_;
  double kept = num_columns_;
  for (std::size_t start = 0; start < keyed.size(); start += kColumnBlock) {
    std::vector<int> block;
    for (std::size_t q = start; q < std::min(keyed.size(), start + kColumnBlock); ++q) block.push_back(keyed[q].second);
    for (std::size_t q = 0; q < block.size(); ++q) fresh[start + q] = block[q];
    const std::vector<int> pattern = pattern_of(block);
    const auto nb = static_cast<double>(block.size());
    double rows = 0.0;
    if (forward != nullptr) {
      for (const auto& [first, last] : forward->forward_support(pattern)) rows += last - first;
    } else if (!pattern.empty()) {
      rows = static_cast<double>(solver_->stats().n);
    }
    const double substitution_flops =
        forward != nullptr ? forward->forward_flops(pattern) : 2.0 * solver_->stats().factor_nonzeros;
    kept += nb;
    if (forward != nullptr && forward->sparse_forward()) {
      flops +=
          substitution_flops * (nb + kBlockOverheadColumns) * kSubstitutionRate + 2.0 * rows * nb * kept * kGramRate;
    } else {  // dense substitutions (or full LU solves) and a plain GEMM (or dot products)
      flops += substitution_flops * nb * kDenseSubstitutionRate + 2.0 * n * nb * kept;
    }
    bytes += 8.0 * rows * nb;
  }
  if (bytes > kMaxColumnBytes) return std::numeric_limits<double>::infinity();
  return flops;
}

void ActiveSetMatrix::set_active(const std::vector<char>& set) {
  if (set.size() != rows_.size())
    throw std::invalid_argument(
        fmt::format("ActiveSetMatrix::set_active: {} flags for {} rows", set.size(), rows_.size()));
  if (has_set_ && set == current_) return;
  if (!low_rank_ || reference_.empty()) {
    factorize(set);
    return;
  }
  std::vector<int> changed;
  std::vector<int> fresh;
  const double flops = update_flops(set, changed, fresh);
  if (changed.empty()) {
    current_ = set;
    changed_.clear();
    return;
  }
  const SolverStats& st = solver_->stats();
  if (flops > st.factor_flops) {
    factorize(set);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  compute_columns(fresh);
  const auto nd = static_cast<Eigen::Index>(changed.size());
  Eigen::MatrixXd c(nd, nd);
  for (Eigen::Index q = 0; q < nd; ++q) {
    const int col = column_of_[static_cast<std::size_t>(changed[static_cast<std::size_t>(q)])];
    for (Eigen::Index p = 0; p < nd; ++p)
      c(p, q) = g_(column_of_[static_cast<std::size_t>(changed[static_cast<std::size_t>(p)])], col);
  }
  // Symmetric diagonal scaling by s_p = 1/k_p + |W_pp| (the two terms whose difference is
  // C_pp for a removed row): a removal that leaves H_S singular cancels them exactly, which
  // the scaled pivots show (an unscaled 1 x 1 C would look perfectly conditioned).
  capacitance_scale_.resize(nd);
  for (Eigen::Index p = 0; p < nd; ++p) {
    const auto j = static_cast<std::size_t>(changed[static_cast<std::size_t>(p)]);
    capacitance_scale_(p) = 1.0 / std::sqrt(1.0 / springs_[j] + std::abs(c(p, p)));
    c(p, p) += (set[j] != 0 ? 1.0 : -1.0) / springs_[j];
  }
  c = capacitance_scale_.asDiagonal() * c * capacitance_scale_.asDiagonal();
  capacitance_.compute(std::move(c));
  const double min_pivot = capacitance_.min_abs_pivot();
  cost_.update_seconds += seconds_since(t0);
  if (!(min_pivot >= kMinScaledPivot && capacitance_.rcond() >= kMinCapacitanceRcond)) {
    factorize(set);
    return;
  }
  current_ = set;
  changed_ = std::move(changed);
}

Eigen::VectorXd ActiveSetMatrix::woodbury_solve(const Eigen::VectorXd& b) {
  Eigen::VectorXd y = solver_->solve(b).col(0);
  if (changed_.empty()) return y;
  const auto nd = static_cast<Eigen::Index>(changed_.size());
  Eigen::VectorXd r(nd);
  for (Eigen::Index p = 0; p < nd; ++p)
    r(p) = dot(rows_[static_cast<std::size_t>(changed_[static_cast<std::size_t>(p)])], y);
  const Eigen::VectorXd z =
      capacitance_scale_.asDiagonal() * capacitance_.solve(capacitance_scale_.asDiagonal() * r).eval();
  Eigen::VectorXd b2 = b;
  for (Eigen::Index p = 0; p < nd; ++p)
    for (const auto& [col, v] : rows_[static_cast<std::size_t>(changed_[static_cast<std::size_t>(p)])])
      b2(col) -= v * z(p);
  return solver_->solve(b2).col(0);
}

Eigen::VectorXd ActiveSetMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = symmetric_multiply(k_, x).col(0);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (current_[i] == 0) continue;
    const double t = springs_[i] * dot(rows_[i], x);
    for (const auto& [r, v] : rows_[i]) y(r) += t * v;
  }
  return y;
}

Eigen::VectorXd ActiveSetMatrix::solve(const Eigen::VectorXd& b) {
  if (!has_set_) throw std::logic_error("ActiveSetMatrix::solve: no active set (set_active first)");
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd x = woodbury_solve(b);
  if (!changed_.empty()) {  // else the factor of H_S itself
    const double tolerance = kRefineResidual * b.norm();
    const Eigen::VectorXd residual = b - multiply(x);
    if (residual.norm() > tolerance) {
      ++cost_.refinements;
      x += woodbury_solve(residual);
      if ((b - multiply(x)).norm() > tolerance) {
        // The update is not accurate enough (an ill-conditioned capacitance): H_S itself is
        // factorized (and becomes the reference), which also applies the linear solver's own
        // conditioning check to it.
        cost_.solve_seconds += seconds_since(t0);
        factorize(std::vector<char>(current_));
        const auto t1 = std::chrono::steady_clock::now();
        x = woodbury_solve(b);
        cost_.solve_seconds += seconds_since(t1);
        return x;
      }
    }
  }
  cost_.solve_seconds += seconds_since(t0);
  return x;
}

}  // namespace pkm::fem
