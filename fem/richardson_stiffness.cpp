#include "fem/richardson_stiffness.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.hpp"

#include "fem/richardson.hpp"

namespace pkm::fem {

namespace {

bool in_band(const RichardsonEstimate& e, OrderBand band) {
  return e.monotone && e.order >= band.min && e.order <= band.max;
}

}  // namespace

ExtrapolatedStiffness extrapolate_stiffness(const std::array<core::Matrix6, 3>& levels, double ratio, OrderBand band) {
  if (!(band.min > 0.0 && band.min < band.max)) {
    throw core::Error(
        core::ErrorKind::input,
        fmt::format("extrapolate_stiffness: the order band [{}, {}] is not 0 < min < max", band.min, band.max));
  }
  std::array<core::Matrix6, 3> sym;
  for (std::size_t l = 0; l < 3; ++l) sym[l] = 0.5 * (levels[l] + levels[l].transpose());
  ExtrapolatedStiffness out;
  out.stiffness = sym[2];
  const double big = sym[2].cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      const double fine = sym[2](i, j);
      // The ratio is checked here too, so that a bad ratio fails even for an all-zero K.
      const RichardsonEstimate e = richardson(sym[0](i, j), sym[1](i, j), fine, ratio);
      if (!(std::abs(fine) >= kSignificance * big)) continue;
      ++out.significant_entries;
      if (!in_band(e, band)) continue;
      ++out.extrapolated_entries;
      out.stiffness(i, j) = out.stiffness(j, i) = e.extrapolated;
    }
  }
  for (std::size_t l = 0; l < 3; ++l) {
    out.eigenvalues[l] = Eigen::SelfAdjointEigenSolver<core::Matrix6>(sym[l], Eigen::EigenvaluesOnly).eigenvalues();
  }
  for (int k = 0; k < 6; ++k) {
    const RichardsonEstimate e = richardson(out.eigenvalues[0][k], out.eigenvalues[1][k], out.eigenvalues[2][k], ratio);
    const auto s = static_cast<std::size_t>(k);
    out.eigenvalue_orders[k] = e.order;
    out.eigenvalue_extrapolated[s] = in_band(e, band);
    out.extrapolated_eigenvalues[k] = in_band(e, band) ? e.extrapolated : out.eigenvalues[2][k];
  }
  return out;
}

}  // namespace pkm::fem
