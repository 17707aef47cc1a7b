#pragma once
// Richardson extrapolation of a 6x6 stiffness computed on three meshes refined by a constant
// ratio r (h1 = r h2 = r^2 h3), entry by entry and eigenvalue by eigenvalue, with
// fem::richardson (Roache's generalised form, the observed order p from the three values).
//
// An entry of the symmetric part (K + K^T)/2 is extrapolated when it is significant
// (|K3_ij| >= kSignificance max|K3|), monotone and its observed order lies in the caller's band
// (the element's formal order give or take, what makes the three values plausibly asymptotic:
// outside it, and above all near p = 0, where f3 + (f3 - f2)/(r^p - 1) is unbounded, they are
// not); otherwise it keeps its finest-mesh value. The eigenvalues (of the symmetric parts,
// ascending, paired weakest with weakest across the levels) are extrapolated by the same rule,
// each with its own order.
#include <array>

#include "core/matrix6.hpp"

namespace pkm::fem {

inline constexpr double kSignificance = 1e-6;

/// The observed orders accepted as asymptotic, min < max.
struct OrderBand {
  double min = 0.0;
  double max = 0.0;
};

struct ExtrapolatedStiffness {
  core::Matrix6 stiffness;                   ///< symmetric; the finest level where not extrapolated
  std::array<core::Vector6, 3> eigenvalues;  ///< per level, coarse to fine, ascending
  core::Vector6 extrapolated_eigenvalues;    ///< the finest level's where not extrapolated
  core::Vector6 eigenvalue_orders;           ///< observed order p (NaN when not monotone)
  std::array<bool, 6> eigenvalue_extrapolated{};
  int significant_entries = 0;   ///< of the upper triangle's 21
  int extrapolated_entries = 0;  ///< of those, the ones in the asymptotic band
};

/// `levels` coarse to fine. Throws core::Error (input) unless ratio > 1 and 0 < band.min < band.max.
[[nodiscard]] ExtrapolatedStiffness extrapolate_stiffness(const std::array<core::Matrix6, 3>& levels, double ratio,
                                                          OrderBand band);

}  // namespace pkm::fem
