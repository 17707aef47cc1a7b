#pragma once
// Shared test helpers: the 10/7 mm tube of the leg and its steel, and tolerance helpers.
#include <cmath>

#include "fem/material.hpp"
#include "fem/section.hpp"

namespace pkm::fem::test {

inline IsotropicMaterial steel() {
  return {2.03e11, 0.3};
}

/// Relative difference |a - b| / |b|.
inline double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

}  // namespace pkm::fem::test
