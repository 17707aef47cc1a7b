// fem::ActiveSetMatrix: the Newton matrix H_S = K + sum_{i in S} k_i a_i a_i^T reached by
// low-rank (Woodbury) updates of a reference factor, against an independent sparse Cholesky
// (Eigen's SimplicialLDLT) of the explicitly assembled H_S.
//
// K is the 7-point graph Laplacian of an n^3 grid with unit edge weights, made positive
// definite by tying the z = 0 layer to ground (unit springs) unless said; the rows a_i are
// contact-like: 4-12 scattered entries of either sign, springs 1e3 (stiff against K's unit
// weights, like a penalty).
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cstdio>
#include <random>

#include "fem/contact/active_set_matrix.hpp"
#include "fem/error.hpp"
#include "grid_laplacian.hpp"

namespace pkm::fem {
namespace {

constexpr double kSpring = 1e3;

using test::grid_laplacian;

std::vector<SparseRow> random_rows(int count, int size, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> col(0, size - 1), len(4, 12);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  std::vector<SparseRow> rows(static_cast<std::size_t>(count));
  for (auto& r : rows) {
    const int m = len(gen);
    for (int e = 0; e < m; ++e) r.emplace_back(col(gen), val(gen));
  }
  return rows;
}

// The reference solution: H_S assembled explicitly, Eigen's own sparse LDL^T.
Eigen::VectorXd direct_solve(const SparseMatrix& k_full, const std::vector<SparseRow>& rows,
                             const std::vector<char>& set, const Eigen::VectorXd& b) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (set[i] == 0) continue;
    for (const auto& [r, v] : rows[i])
      for (const auto& [q, w] : rows[i]) t.emplace_back(r, q, kSpring * v * w);
  }
  SparseMatrix kc(k_full.rows(), k_full.cols());
  kc.setFromTriplets(t.begin(), t.end());
  const SparseMatrix h = k_full + kc;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(h);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.solve(b);
}

struct Fixture {
  SparseMatrix k_full;
  std::vector<SparseRow> rows;
  std::unique_ptr<ActiveSetMatrix> matrix;
  Eigen::VectorXd b;
};

Fixture make_fixture(int n, int num_rows, bool grounded, bool low_rank, SolverOptions solver = {}) {
  Fixture f;
  f.k_full = grid_laplacian(n, grounded);
  const SparseMatrix upper = f.k_full.triangularView<Eigen::Upper>();
  f.rows = random_rows(num_rows, n * n * n, 7u);
  f.matrix = std::make_unique<ActiveSetMatrix>(upper, f.rows, std::vector<double>(f.rows.size(), kSpring), solver,
                                               std::vector<int>{}, low_rank);
  f.b = Eigen::VectorXd::LinSpaced(n * n * n, -1.0, 2.0);
  return f;
}

// The reference set of the update tests: rows 0-39 active.
std::vector<char> reference_set(std::size_t rows) {
  std::vector<char> s(rows, 0);
  for (std::size_t i = 0; i < 40; ++i) s[i] = 1;
  return s;
}
// It with 5 rows removed (0-4) and 10 added (100-109): 15 changed rows.
std::vector<char> changed_set(std::vector<char> s) {
  for (std::size_t i = 0; i < 5; ++i) s[i] = 0;
  for (std::size_t i = 100; i < 110; ++i) s[i] = 1;
  return s;
}

double relative_difference(const Eigen::VectorXd& x, const Eigen::VectorXd& ref) {
  return (x - ref).norm() / ref.norm();
}

// Rows 0-39 active, then 5 of them removed and 10 others added: 15 changed rows, fewer than
// a factorization's worth on an 8000-DOF 3D grid (whose factorization costs as much as the
// substitutions of a few dozen rows), so the factor is updated, not redone; the solutions equal the independent
// direct ones to 1e-10, removals included (an indefinite capacitance). Back to the reference
// set: no update rows, no factorization.
TEST(ActiveSetMatrix, AFewChangedRowsAreALowRankUpdateWithTheDirectSolution) {
  Fixture f = make_fixture(20, 200, true, true);
  const std::vector<char> ref = reference_set(f.rows.size());
  f.matrix->set_active(ref);
  EXPECT_EQ(f.matrix->factorizations(), 1);
  const Eigen::VectorXd x_ref = f.matrix->solve(f.b);
  const double e_ref = relative_difference(x_ref, direct_solve(f.k_full, f.rows, ref, f.b));

  const std::vector<char> s = changed_set(ref);
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->factorizations(), 1);
  EXPECT_EQ(f.matrix->changed_rows(), 15u);
  EXPECT_EQ(f.matrix->update_rows(), 15);
  const Eigen::VectorXd x = f.matrix->solve(f.b);
  const Eigen::VectorXd x_direct = direct_solve(f.k_full, f.rows, s, f.b);
  const double e = relative_difference(x, x_direct);
  std::printf(
      "reference set: |x - x_direct| / |x_direct| = %.3e; after 15 changed rows: %.3e (the change itself: %.3e)\n",
      e_ref, e, relative_difference(x_ref, x_direct));
  EXPECT_LT(e_ref, 1e-10);
  EXPECT_LT(e, 1e-10);
  EXPECT_GT(relative_difference(x_ref, x_direct), 1e3 * e);  // the update did change the solution

  f.matrix->set_active(ref);
  EXPECT_EQ(f.matrix->changed_rows(), 0u);
  EXPECT_EQ(f.matrix->factorizations(), 1);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), x_ref), 1e-12);
  // A second visit to the changed set needs no new rows.
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->update_rows(), 15);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), x_direct), 1e-10);
}

// The same update on an LU back-end (UMFPACK: no L L^T factor, so the capacitance entries
// come from full solves a_i^T H_R^-1 a_j instead of the forward substitutions' y_i^T y_j).
TEST(ActiveSetMatrix, AnLuBackEndGivesTheSameUpdate) {
  SolverOptions lu;
  lu.backend = SolverBackend::Umfpack;
  Fixture f = make_fixture(20, 200, true, true, lu);
  f.matrix->set_active(reference_set(f.rows.size()));
  const std::vector<char> s = changed_set(reference_set(f.rows.size()));
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->factorizations(), 1);
  EXPECT_EQ(f.matrix->update_rows(), 15);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), direct_solve(f.k_full, f.rows, s, f.b)), 1e-10);
}

// Every row toggled (200 rows at once) would cost more in substitutions than a new
// factorization: the set is factorized instead and becomes the reference.
TEST(ActiveSetMatrix, AChangeDearerThanAFactorizationRefactorizes) {
  Fixture f = make_fixture(16, 400, true, true);
  std::vector<char> s(f.rows.size(), 0);
  for (std::size_t i = 0; i < s.size(); i += 2) s[i] = 1;
  f.matrix->set_active(s);
  for (auto& c : s) c = c != 0 ? 0 : 1;
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->factorizations(), 2);
  EXPECT_EQ(f.matrix->update_rows(), 0);
  EXPECT_EQ(f.matrix->changed_rows(), 0u);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), direct_solve(f.k_full, f.rows, s, f.b)), 1e-10);
  // A small change against the new reference: its rows are solved anew (stale columns of the
  // old reference would give a wrong solution), no factorization.
  s[0] = s[0] != 0 ? 0 : 1;
  s[1] = s[1] != 0 ? 0 : 1;
  s[2] = s[2] != 0 ? 0 : 1;
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->factorizations(), 2);
  EXPECT_EQ(f.matrix->update_rows(), 3);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), direct_solve(f.k_full, f.rows, s, f.b)), 1e-10);
}

// Without low-rank updates every change of the set is a factorization (the reference
// behaviour), with the same solution.
TEST(ActiveSetMatrix, WithoutLowRankUpdatesEveryChangeIsAFactorization) {
  Fixture f = make_fixture(16, 200, true, false);
  std::vector<char> s(f.rows.size(), 0);
  s[0] = 1;
  f.matrix->set_active(s);
  s[1] = 1;
  f.matrix->set_active(s);
  EXPECT_EQ(f.matrix->factorizations(), 2);
  EXPECT_EQ(f.matrix->update_rows(), 0);
  EXPECT_LT(relative_difference(f.matrix->solve(f.b), direct_solve(f.k_full, f.rows, s, f.b)), 1e-10);
}

// A free-floating grid (no ground) held only by one row pinning node 0: removing that row
// leaves H_S = K singular. The capacitance is then singular (-1/k + a^T H_R^-1 a = 0), so
// the set is factorized, and the factorization reports it: SolverError, and no set is held.
TEST(ActiveSetMatrix, ASetWhoseMatrixIsSingularIsReportedNotSolved) {
  Fixture f = make_fixture(12, 3, false, true);
  f.rows[0] = {{0, 1.0}};
  f.matrix =
      std::make_unique<ActiveSetMatrix>(SparseMatrix(f.k_full.triangularView<Eigen::Upper>()), f.rows,
                                        std::vector<double>(3, kSpring), SolverOptions{}, std::vector<int>{}, true);
  f.matrix->set_active({1, 0, 0});
  EXPECT_NO_THROW((void)f.matrix->solve(f.b));
  EXPECT_THROW(f.matrix->set_active({0, 0, 0}), SolverError);
  EXPECT_EQ(f.matrix->update_rows(), 1);     // the update was computed and its pivot refused it
  EXPECT_EQ(f.matrix->factorizations(), 1);  // the failed factorization is not counted
  EXPECT_THROW((void)f.matrix->solve(f.b), std::logic_error);
  EXPECT_THROW(f.matrix->set_active({1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace pkm::fem

namespace pkm::fem {
namespace {

// Contact-like rows localized in two patches under the top face of an n^3 grid: row r has
// entries at (i, j, k), (i+1, j, k), (i, j+1, k), (i, j, k+1), k = n - 3, (i, j) in the patch
// [i0, i0 + 6) x [i0, i0 + 6) of row r's patch (A: i0 = 2, B: i0 = n - 8).
std::vector<SparseRow> patch_rows(int n, int per_patch) {
  std::mt19937 gen(11);
  std::uniform_int_distribution<int> pos(0, 5);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  auto id = [n](int i, int j, int k) { return i + n * (j + n * k); };
  std::vector<SparseRow> rows;
  for (const int i0 : {2, n - 8}) {
    for (int r = 0; r < per_patch; ++r) {
      const int i = i0 + pos(gen), j = i0 + pos(gen), k = n - 3;
      rows.push_back({{id(i, j, k), val(gen)},
                      {id(i + 1, j, k), val(gen)},
                      {id(i, j + 1, k), val(gen)},
                      {id(i, j, k + 1), val(gen)}});
    }
  }
  return rows;
}

// Localized rows reach a part of the factor only (sparse substitutions, kept on their
// supports): 100 rows in two patches (two blocks of 64 and 36), then 40 more (a third block
// whose entries against the two kept blocks are taken over the shared rows). With wrong
// entries between blocks the update's residual would need refinement or a refactorization:
// asserted neither, one factorization, the direct solutions to 1e-10.
TEST(ActiveSetMatrix, UpdateRowsInSeveralBlocksKeepTheirEntriesAcrossBlocks) {
  const int n = 22;
  const SparseMatrix k_full = grid_laplacian(n, true);
  const SparseMatrix upper = k_full.triangularView<Eigen::Upper>();
  const std::vector<SparseRow> rows = patch_rows(n, 70);
  ActiveSetMatrix matrix(upper, rows, std::vector<double>(rows.size(), kSpring), SolverOptions{}, std::vector<int>{},
                         true);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n * n * n, -1.0, 2.0);
  std::vector<char> s(rows.size(), 0);
  matrix.set_active(s);  // K alone (grounded)
  for (std::size_t i = 0; i < 100; ++i) s[i] = 1;
  matrix.set_active(s);
  EXPECT_EQ(matrix.update_rows(), 100);
  const Eigen::VectorXd x1 = matrix.solve(b);
  EXPECT_LT(relative_difference(x1, direct_solve(k_full, rows, s, b)), 1e-10);
  for (std::size_t i = 100; i < 140; ++i) s[i] = 1;
  matrix.set_active(s);
  EXPECT_EQ(matrix.update_rows(), 140);
  EXPECT_EQ(matrix.changed_rows(), 140u);
  const Eigen::VectorXd x2 = matrix.solve(b);
  EXPECT_LT(relative_difference(x2, direct_solve(k_full, rows, s, b)), 1e-10);
  EXPECT_EQ(matrix.factorizations(), 1);
  EXPECT_EQ(matrix.cost().refinements, 0);
}

}  // namespace
}  // namespace pkm::fem
