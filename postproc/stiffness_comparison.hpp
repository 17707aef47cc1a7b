#pragma once
// Entry-by-entry comparison of two 6x6 stiffnesses expressed in the same convention (same
// reference point, frame, homogenisation): an FE condensation and an analytic model.
#include <Eigen/Core>
#include <array>
#include <string>

#include "analytic/stiffness_matrix.hpp"
#include "core/matrix6.hpp"

namespace pkm::postproc {

using core::Matrix6;
using core::Vector6;

struct ComparisonOptions {
  /// An entry agrees when |fe - analytic| <= relative_tolerance * |analytic|.
  double relative_tolerance = 1e-6;
  /// Entries with |analytic| and |fe| below significance * max|analytic| are "near zero":
  /// they agree when |fe - analytic| <= relative_tolerance * max|analytic|.
  double significance = 1e-6;
};
/// Throws std::invalid_argument naming the option unless both lie in (0, 1).
void validate(const ComparisonOptions& o);

struct EntryComparison {
  double fe = 0.0, analytic = 0.0;
  double absolute_difference = 0.0;  ///< fe - analytic
  /// (fe - analytic) / max(|analytic|, significance * max|K_analytic|), 0 for near-zero
  /// entries: the floor keeps it finite where the analytic entry is zero (e.g. by symmetry)
  /// but the FE one is not, which then shows as a large difference instead of infinity.
  double relative_difference = 0.0;
  bool near_zero = false;
  bool agrees = false;
};

/// Eigen-decomposition side by side. Eigenvalues ascending; FE eigenvector j is paired with
/// the analytic one it is most parallel to; alignment = |v_fe . v_analytic| (1 = same direction).
struct EigenComparison {
  Vector6 fe_values, analytic_values;
  Matrix6 fe_vectors, analytic_vectors;  ///< columns, unit
  std::array<int, 6> paired{};           ///< analytic index paired with FE index j
  Vector6 alignment;
};

struct StiffnessComparison {
  ComparisonOptions options;
  Matrix6 fe, analytic;
  std::array<std::array<EntryComparison, 6>, 6> entries{};
  int significant_entries = 0;
  int disagreeing_entries = 0;
  double max_relative_difference = 0.0;  ///< over significant entries
  EigenComparison eigen;
  double fe_symmetry_error = 0.0;  ///< ||K - K^T||_F / ||K||_F
  double fe_min_eigenvalue = 0.0;  ///< positive-definite iff > 0
  [[nodiscard]] bool all_agree() const noexcept { return disagreeing_entries == 0; }
};

/// Compares `fe` with `analytic` (both symmetric 6x6 in one convention).
/// The eigenvalues of K's symmetric part, ascending: the order in which every report pairs
/// eigenvalues (the weakest with the weakest).
[[nodiscard]] Eigen::Matrix<double, 6, 1> symmetric_eigenvalues(const Matrix6& k);

[[nodiscard]] StiffnessComparison compare_stiffness(const Matrix6& fe, const Matrix6& analytic,
                                                    const ComparisonOptions& options = {});
/// The same for two stiffnesses that carry their conventions: they must be expressed in the same
/// one (analytic::same_convention), or the comparison is refused (an internal error: the
/// pipeline puts every model in the analytic model's convention before comparing).
[[nodiscard]] StiffnessComparison compare_stiffness(const analytic::StiffnessMatrix& fe,
                                                    const analytic::StiffnessMatrix& analytic,
                                                    const ComparisonOptions& options = {});

/// Axis names of the 6 entries, in order (x, y, z, u, v, w).
inline constexpr std::array<const char*, 6> kAxisNames{"x", "y", "z", "u", "v", "w"};

}  // namespace pkm::postproc
