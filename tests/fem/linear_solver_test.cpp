// Every solver back-end against a dense Eigen solve on small random systems, and the
// typed errors on indefinite and singular matrices.
#include "fem/solvers/linear_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

#include "fem/error.hpp"

namespace pkm::fem {
namespace {

SparseMatrix upper_of(const Eigen::MatrixXd& dense) {
  const Eigen::MatrixXd up = dense.triangularView<Eigen::Upper>();
  SparseMatrix a = up.sparseView();
  a.makeCompressed();
  return a;
}

// Random sparse symmetric matrix (upper triangle) with a chosen diagonal shift.
SparseMatrix random_symmetric(int n, double density, double shift, unsigned seed, Eigen::MatrixXd& dense) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pick(0.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (pick(gen) < density) b(i, j) = u(gen);
  dense = b.transpose() * b;
  dense.diagonal().array() += shift;
  return upper_of(dense);
}

class BackendTest : public ::testing::TestWithParam<SolverBackend> {};

TEST_P(BackendTest, MatchesDenseSolveOnRandomSpd) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Eigen::MatrixXd dense;
    const SparseMatrix a = random_symmetric(60, 0.05, 0.5, seed, dense);
    auto solver = make_linear_solver({.backend = GetParam(), .min_rcond = 1e-14});
    solver->factorize(a);
    std::mt19937 gen(seed + 10);
    std::normal_distribution<double> nd;
    Eigen::MatrixXd rhs(60, 4);
    for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs.data()[i] = nd(gen);
    const Eigen::MatrixXd x = solver->solve(rhs);
    const Eigen::MatrixXd ref = dense.llt().solve(rhs);
    EXPECT_LT((x - ref).norm(), 1e-10 * ref.norm());
    // Refactorization on the same pattern with new values reuses the analysis.
    SparseMatrix a2 = a;
    for (Eigen::Index i = 0; i < a2.nonZeros(); ++i) a2.valuePtr()[i] *= 2.0;
    solver->factorize(a2);
    EXPECT_LT((solver->solve(rhs) - 0.5 * ref).norm(), 1e-10 * ref.norm());
    EXPECT_GT(solver->stats().factor_nonzeros, 0.0);
  }
}

TEST_P(BackendTest, SingularMatrixIsATypedError) {
  // A matrix with an exact null vector (1, 1, ..., 1): a Laplacian of a path graph.
  const int n = 20;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    dense(i, i) += 1;
    dense(i + 1, i + 1) += 1;
    dense(i, i + 1) -= 1;
    dense(i + 1, i) -= 1;
  }
  const SparseMatrix a = upper_of(dense);
  auto solver = make_linear_solver({.backend = GetParam(), .min_rcond = 1e-14});
  EXPECT_THROW(solver->factorize(a), SolverError);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, BackendTest,
                         ::testing::Values(SolverBackend::CholmodSupernodal, SolverBackend::CholmodSimplicial,
                                           SolverBackend::Umfpack),
                         [](const auto& param_info) {
                           std::string s = backend_name(param_info.param);
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(LinearSolver, CholeskyRejectsIndefiniteAndNamesTheColumn) {
  Eigen::MatrixXd dense;
  SparseMatrix a = random_symmetric(40, 0.05, 0.5, 7, dense);
  a.coeffRef(17, 17) = -5.0;  // diagonal entry made negative: indefinite
  dense(17, 17) = -5.0;
  for (SolverBackend b : {SolverBackend::CholmodSupernodal, SolverBackend::CholmodSimplicial}) {
    auto solver = make_linear_solver({.backend = b, .min_rcond = 1e-14});
    try {
      solver->factorize(a);
      FAIL() << "expected SolverError";
    } catch (const SolverError& e) {
      EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
      EXPECT_GE(e.column(), 0);
    }
  }
  // UMFPACK solves the symmetric indefinite (but regular) system.
  auto lu = make_linear_solver({.backend = SolverBackend::Umfpack, .min_rcond = 1e-14});
  lu->factorize(a);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(40, 1.0, 2.0);
  const Eigen::VectorXd ref = dense.fullPivLu().solve(rhs);
  EXPECT_LT((lu->solve(rhs) - ref).norm(), 1e-9 * ref.norm());
}

TEST(LinearSolver, OptionsAreValidated) {
  EXPECT_THROW(make_linear_solver({.backend = SolverBackend::CholmodSupernodal, .min_rcond = -1.0}), InputError);
}

}  // namespace
}  // namespace pkm::fem

namespace pkm::fem {
namespace {
// Every ordering (and METIS on column groups of three, as for 3-DOF nodes) gives the
// dense solution.
TEST(LinearSolver, AllOrderingsMatchDenseSolve) {
  Eigen::MatrixXd dense;
  const SparseMatrix a = random_symmetric(90, 0.04, 0.5, 11, dense);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(90, 3);
  const Eigen::MatrixXd ref = dense.llt().solve(rhs);
  for (Ordering o : {Ordering::Default, Ordering::Amd, Ordering::Metis}) {
    for (bool grouped : {false, true}) {
      auto solver = make_linear_solver({.backend = SolverBackend::CholmodSupernodal, .ordering = o});
      if (grouped) {
        std::vector<int> g(90);
        for (int i = 0; i < 90; ++i) g[static_cast<std::size_t>(i)] = i / 3;
        solver->set_column_groups(g);
      }
      solver->factorize(a);
      EXPECT_LT((solver->solve(rhs) - ref).norm(), 1e-10 * ref.norm());
    }
  }
}
}  // namespace
}  // namespace pkm::fem
