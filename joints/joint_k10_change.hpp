#pragma once
// How K10 (configuration I at its home pose, the analytic paper model with its default
// options, docs/analytic.md) changes when extracted joint stiffnesses replace the paper's
// Ksp = 2.5e8 N/m and Krp = 0.8e8 N/m (Table 2). Everything else of the case's [mechanism]
// and [physical] is kept.
#include <array>

#include <Eigen/Core>

#include "casefile/case_file.hpp"

namespace pkm::joints {

inline constexpr double kPaperKsp = 2.5e8;  ///< N/m, Table 2
inline constexpr double kPaperKrp = 0.8e8;  ///< N/m, Table 2

struct K10Change {
  double ksp_n_per_m = 0.0, krp_n_per_m = 0.0;  ///< the extracted values used
  Eigen::Matrix<double, 6, 6> paper;            ///< K10 with Ksp, Krp of Table 2
  Eigen::Matrix<double, 6, 6> extracted;        ///< K10 with the extracted Ksp, Krp
  /// extracted / paper - 1 entry by entry (> 0: the entry's magnitude grows); NaN where
  /// |paper| <= 1e-9 max|paper| (an entry that is zero by symmetry).
  Eigen::Matrix<double, 6, 6> relative_change;
  std::array<double, 6> eigenvalues_paper{}, eigenvalues_extracted{};  ///< of the symmetric part, ascending
};

/// Throws what the analytic model throws (OptionsError, PoseError).
[[nodiscard]] K10Change k10_change(const casefile::CaseFile& c, double ksp_n_per_m, double krp_n_per_m);

}  // namespace pkm::joints
