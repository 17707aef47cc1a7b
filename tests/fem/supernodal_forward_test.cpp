// ForwardSubstitution::solve_forward for sparse right-hand sides (the supernodal CHOLMOD back-end
// substitutes over the supernodes the right-hand sides reach, supernodal_forward.hpp), against
// the back-end's dense substitution (cholmod_solve) and against Eigen's own sparse LDL^T
// (y_i^T y_j = b_i^T A^-1 b_j); and fem::DenseLu against Eigen's PartialPivLU.
//
// A is the 7-point graph Laplacian of a 16^3 grid (unit weights) plus I on the z = 0 layer
// (positive definite); each right-hand side is nonzero at three neighbouring grid points, like
// a contact gap row.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <random>
#include <stdexcept>

#include "fem/solvers/dense_lu.hpp"
#include "fem/solvers/linear_solver.hpp"
#include "grid_laplacian.hpp"

namespace pkm::fem {
namespace {

constexpr int kGrid = 16;

SparseMatrix grounded_grid_laplacian() {
  return test::grid_laplacian(kGrid, true);
}

struct SparseRhs {
  Eigen::MatrixXd b;
  std::vector<int> rows;  // union of the nonzero rows, increasing
};

// `count` right-hand sides, each at grid points (i, j, k), (i+1, j, k), (i, j+1, k) near the
// top face (k = 15), i, j in [4, 8): a local patch like a contact zone.
SparseRhs local_rhs(int count) {
  const int n = kGrid;
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> pos(4, 7);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  SparseRhs r{Eigen::MatrixXd::Zero(n * n * n, count), {}};
  for (int c = 0; c < count; ++c) {
    const int i = pos(gen), j = pos(gen), k = n - 1;
    for (const int p : {i + n * (j + n * k), i + 1 + n * (j + n * k), i + n * (j + 1 + n * k)}) {
      r.b(p, c) = val(gen);
      r.rows.push_back(p);
    }
  }
  std::sort(r.rows.begin(), r.rows.end());
  r.rows.erase(std::unique(r.rows.begin(), r.rows.end()), r.rows.end());
  return r;
}

std::unique_ptr<LinearSolver> factorized(SolverBackend backend, const SparseMatrix& a) {
  SolverOptions o;
  o.backend = backend;
  auto s = make_linear_solver(o);
  const SparseMatrix upper = a.triangularView<Eigen::Upper>();
  s->factorize(upper);
  return s;
}

TEST(SparseForward, SupernodalMatchesTheDenseSubstitutionOnTheReachedRowsOnly) {
  const SparseMatrix a = grounded_grid_laplacian();
  const auto solver = factorized(SolverBackend::CholmodSupernodal, a);
  const SparseRhs r = local_rhs(10);
  const Eigen::MatrixXd dense = solver->forward_substitution()->solve_forward(r.b);
  const Eigen::MatrixXd sparse = solver->forward_substitution()->solve_forward(r.b, r.rows);
  ASSERT_EQ(dense.rows(), a.rows());
  ASSERT_EQ(sparse.rows(), a.rows());
  ASSERT_EQ(sparse.cols(), 10);
  EXPECT_LE((sparse - dense).norm(), 1e-13 * dense.norm());
  // The support holds every nonzero of the dense result, and is a part of the rows only.
  EXPECT_TRUE(solver->forward_substitution()->sparse_forward());
  const std::vector<std::pair<int, int>> support = solver->forward_substitution()->forward_support(r.rows);
  ASSERT_FALSE(support.empty());
  Eigen::MatrixXd outside = dense;
  int covered = 0, previous_end = -1;
  for (const auto& [first, end] : support) {
    EXPECT_LT(previous_end, first);  // increasing, disjoint, adjacent ones merged
    EXPECT_LT(first, end);
    previous_end = end;
    covered += end - first;
    outside.middleRows(first, end - first).setZero();
  }
  EXPECT_LT(covered, a.rows());
  EXPECT_EQ(outside.norm(), 0.0);
  // Fewer flops than the dense substitution (2 nnz(L) per right-hand side), more than none.
  const double flops = solver->forward_substitution()->forward_flops(r.rows);
  EXPECT_GT(flops, 0.0);
  EXPECT_LT(flops, 2.0 * solver->stats().factor_nonzeros);
  // y_i^T y_j = b_i^T A^-1 b_j, against Eigen's own factorization.
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(a);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::MatrixXd w = r.b.transpose() * ldlt.solve(r.b);
  EXPECT_LE((sparse.transpose() * sparse - w).norm(), 1e-12 * w.norm());
}

TEST(SparseForward, SortKeyIsTheFirstPivotOfTheRows) {
  const SparseMatrix a = grounded_grid_laplacian();
  const auto solver = factorized(SolverBackend::CholmodSupernodal, a);
  // The pivot position of row r is the first nonzero of L^-1 P e_r (P e_r = e_pivot, L lower
  // triangular with a nonzero diagonal), read off the dense substitution.
  std::int64_t smallest = std::numeric_limits<std::int64_t>::max();
  const SparseRhs r = local_rhs(1);
  for (int row : r.rows) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(a.rows(), 1);
    e(row, 0) = 1.0;
    const Eigen::MatrixXd y = solver->forward_substitution()->solve_forward(e);
    Eigen::Index first = 0;
    while (first < y.rows() && y(first, 0) == 0.0) ++first;
    EXPECT_EQ(solver->forward_substitution()->forward_order(std::vector<int>{row}), first) << "row " << row;
    smallest = std::min<std::int64_t>(smallest, first);
  }
  EXPECT_EQ(solver->forward_substitution()->forward_order(r.rows), smallest);  // of a set: its first member's
}

TEST(SparseForward, SimplicialBackendDoesTheDenseSubstitution) {
  const SparseMatrix a = grounded_grid_laplacian();
  const auto solver = factorized(SolverBackend::CholmodSimplicial, a);
  const SparseRhs r = local_rhs(4);
  const Eigen::MatrixXd dense = solver->forward_substitution()->solve_forward(r.b);
  ASSERT_EQ(dense.rows(), a.rows());
  EXPECT_LE((solver->forward_substitution()->solve_forward(r.b, r.rows) - dense).norm(), 1e-14 * dense.norm());
  EXPECT_FALSE(solver->forward_substitution()->sparse_forward());
  const std::vector<std::pair<int, int>> all{{0, static_cast<int>(a.rows())}};
  EXPECT_EQ(solver->forward_substitution()->forward_support(r.rows), all);
  EXPECT_TRUE(solver->forward_substitution()->forward_support(std::vector<int>{}).empty());
  EXPECT_EQ(solver->forward_substitution()->forward_flops(r.rows), 2.0 * solver->stats().factor_nonzeros);
}

TEST(DenseLu, SolvesLikeEigenAndFlagsASingularMatrix) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  Eigen::MatrixXd a(60, 60);
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, j) = val(gen);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(60, -1.0, 2.0);
  DenseLu lu;
  lu.compute(a);
  EXPECT_GT(lu.min_abs_pivot(), 0.0);
  EXPECT_GT(lu.rcond(), 0.0);
  EXPECT_LE(lu.rcond(), 1.0);
  const Eigen::VectorXd x = lu.solve(b);
  const Eigen::VectorXd x_eigen = a.partialPivLu().solve(b);
  EXPECT_LE((x - x_eigen).norm(), 1e-10 * x_eigen.norm());
  EXPECT_LE((a * x - b).norm(), 1e-12 * b.norm() * a.norm());
  // 1-norm condition: rcond = 1 / (||A||_1 ||A^-1||_1), LAPACK's estimate within a factor 10.
  const double exact =
      1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() * a.inverse().cwiseAbs().colwise().sum().maxCoeff());
  EXPECT_GT(lu.rcond(), 0.1 * exact);
  EXPECT_LT(lu.rcond(), 10.0 * exact);
  // A zero column stays zero under row operations: U(5, 5) = 0 exactly, singular.
  Eigen::MatrixXd s = a;
  s.col(5).setZero();
  lu.compute(s);
  EXPECT_EQ(lu.min_abs_pivot(), 0.0);
  EXPECT_EQ(lu.rcond(), 0.0);
  EXPECT_THROW((void)lu.solve(b), std::logic_error);
}

}  // namespace
}  // namespace pkm::fem
