#include "analytic/printed_matrix.hpp"

#include <cmath>

namespace pkm::analytic {

double PrintedMatrix::half_unit() const noexcept {
  return 0.5 * std::pow(10.0, -decimals) * scale;
}

Matrix6 normalised_residual(const Matrix6& k, const PrintedMatrix& printed) noexcept {
  return (k - printed.values) / printed.half_unit();
}

PrintedComparison compare_with_printed(const Matrix6& k, const PrintedMatrix& printed) noexcept {
  PrintedComparison c;
  c.normalised = normalised_residual(k, printed);
  // A tiny slack absorbs the rounding of the difference itself (values exactly on a half).
  for (int i = 0; i < 36; ++i) c.entries_within += std::abs(c.normalised(i)) <= 1.0 + 1e-9 ? 1 : 0;
  c.max_abs_normalised = c.normalised.cwiseAbs().maxCoeff();
  return c;
}

}  // namespace pkm::analytic
