#pragma once
// Richardson extrapolation of a quantity computed on three meshes refined by a constant
// ratio r (h1 = r h2 = r^2 h3): observed order p = ln((f1 - f2)/(f2 - f3)) / ln r and the
// extrapolated value f* = f3 + (f3 - f2)/(r^p - 1) (Roache's generalised Richardson).
// Valid only in the asymptotic range, when the differences keep their sign (monotone).
namespace pkm::fem {

struct RichardsonEstimate {
  bool monotone = false;      ///< (f1 - f2)(f2 - f3) > 0
  double order = 0.0;         ///< observed order p (NaN when not monotone)
  double extrapolated = 0.0;  ///< f*, or f3 when not monotone
};

/// Throws std::invalid_argument unless ratio > 1.
[[nodiscard]] RichardsonEstimate richardson(double f_coarse, double f_medium, double f_fine, double ratio);

}  // namespace pkm::fem
