#pragma once
// A 6x6 matrix as printed in a paper: values to a fixed number of decimals times a scale,
// and the entry-by-entry comparison of a model against it at half a unit of the last digit.
#include <Eigen/Core>
#include <string>

#include "analytic/screw.hpp"

namespace pkm::analytic {

struct PrintedMatrix {
  std::string name;                  ///< e.g. "K10"
  Matrix6 values = Matrix6::Zero();  ///< SI (printed number times scale)
  double scale = 1.0;                ///< the printed factor (1e8 for K10)
  int decimals = 4;                  ///< digits after the decimal point as printed
  /// Half a unit of the last printed digit, in SI: 0.5 10^-decimals scale.
  [[nodiscard]] double half_unit() const noexcept;
};

/// (K - P) / half_unit, entry by entry: |r_ij| <= 1 means K_ij rounds to the printed value.
[[nodiscard]] Matrix6 normalised_residual(const Matrix6& k, const PrintedMatrix& printed) noexcept;

/// How a printed matrix compares with a model (counts over all 36 entries).
struct PrintedComparison {
  Matrix6 normalised = Matrix6::Zero();
  int entries_within = 0;  ///< |r_ij| <= 1
  double max_abs_normalised = 0.0;
};
[[nodiscard]] PrintedComparison compare_with_printed(const Matrix6& k, const PrintedMatrix& printed) noexcept;

}  // namespace pkm::analytic
