#include "postproc/stiffness_comparison.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>
#include "core/error.hpp"

namespace pkm::postproc {

void validate(const ComparisonOptions& o) {
  if (!(o.relative_tolerance > 0.0 && o.relative_tolerance < 1.0)) {
    throw core::Error(core::ErrorKind::input,
                      "comparison: relative_tolerance must lie in (0, 1), got " + std::to_string(o.relative_tolerance));
  }
  if (!(o.significance > 0.0 && o.significance < 1.0)) {
    throw core::Error(core::ErrorKind::input,
                      "comparison: significance must lie in (0, 1), got " + std::to_string(o.significance));
  }
}

Eigen::Matrix<double, 6, 1> symmetric_eigenvalues(const Matrix6& k) {
  return Eigen::SelfAdjointEigenSolver<Matrix6>(0.5 * (k + k.transpose()), Eigen::EigenvaluesOnly).eigenvalues();
}

namespace {
EigenComparison compare_eigen(const Matrix6& fe, const Matrix6& analytic) {
  EigenComparison e;
  const Eigen::SelfAdjointEigenSolver<Matrix6> sf(0.5 * (fe + fe.transpose()));
  const Eigen::SelfAdjointEigenSolver<Matrix6> sa(0.5 * (analytic + analytic.transpose()));
  e.fe_values = sf.eigenvalues();
  e.analytic_values = sa.eigenvalues();
  e.fe_vectors = sf.eigenvectors();
  e.analytic_vectors = sa.eigenvectors();
  for (int j = 0; j < 6; ++j) {
    int best = 0;
    double best_dot = -1.0;
    for (int k = 0; k < 6; ++k) {
      const double d = std::abs(e.fe_vectors.col(j).dot(e.analytic_vectors.col(k)));
      if (d > best_dot) {
        best_dot = d;
        best = k;
      }
    }
    e.paired[static_cast<std::size_t>(j)] = best;
    e.alignment[j] = best_dot;
  }
  return e;
}
}  // namespace

StiffnessComparison compare_stiffness(const analytic::StiffnessMatrix& fe, const analytic::StiffnessMatrix& analytic,
                                      const ComparisonOptions& options) {
  if (!analytic::same_convention(fe, analytic)) {
    throw core::Error(core::ErrorKind::internal,
                      "compare_stiffness: the two stiffnesses are in different conventions (reference point, "
                      "homogenisation, a or units)");
  }
  return compare_stiffness(fe.k, analytic.k, options);
}

StiffnessComparison compare_stiffness(const Matrix6& fe, const Matrix6& analytic, const ComparisonOptions& options) {
  validate(options);
  StiffnessComparison c;
  c.options = options;
  c.fe = fe;
  c.analytic = analytic;
  const double scale = analytic.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      auto& e = c.entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      e.fe = fe(i, j);
      e.analytic = analytic(i, j);
      e.absolute_difference = e.fe - e.analytic;
      e.near_zero =
          std::abs(e.analytic) < options.significance * scale && std::abs(e.fe) < options.significance * scale;
      if (e.near_zero) {
        e.agrees = std::abs(e.absolute_difference) <= options.relative_tolerance * scale;
      } else {
        ++c.significant_entries;
        e.relative_difference = e.absolute_difference / std::max(std::abs(e.analytic), options.significance * scale);
        e.agrees = std::abs(e.relative_difference) <= options.relative_tolerance;
        c.max_relative_difference = std::max(c.max_relative_difference, std::abs(e.relative_difference));
      }
      if (!e.agrees) ++c.disagreeing_entries;
    }
  }
  c.eigen = compare_eigen(fe, analytic);
  c.fe_symmetry_error = (fe - fe.transpose()).norm() / fe.norm();
  c.fe_min_eigenvalue = c.eigen.fe_values.minCoeff();
  return c;
}

}  // namespace pkm::postproc
