#pragma once
// The stiffness indices of Section 4 of the paper, in one named convention.
#include <array>

#include "analytic/stiffness_matrix.hpp"

namespace pkm::analytic {

/// Indices of a 6x6 stiffness, computed on the matrix exactly as given (its reference
/// point, frame and homogenisation; with the paper's homogenisation (divide) every entry
/// is in N/m, which is what makes the eigenvalues, determinant and KSI meaningful).
///  diagonal:        (kx, ky, kz, ku, kv, kw) = K11 ... K66
///  eigenvalues:     of the symmetric part (K + K^T)/2, ascending
///  determinant:     det K
///  compliance_trace: trace(K^-1) (infinite when K is singular: min eigenvalue <= 0)
///  ksi:             min eigenvalue / max eigenvalue (Refs. [24, 39])
///  symmetry_error:  max |K - K^T| / max |K|
struct StiffnessIndices {
  std::array<double, 6> diagonal{};
  std::array<double, 6> eigenvalues{};
  double determinant = 0.0;
  double compliance_trace = 0.0;
  double ksi = 0.0;
  double symmetry_error = 0.0;
  bool positive_definite = false;
};

[[nodiscard]] StiffnessIndices stiffness_indices(const Matrix6& k);

}  // namespace pkm::analytic
