#pragma once
// The paper's closed-form inverse kinematics, Eqs. 10 (configuration I) and 11
// (configuration III), reconstructed from the garbled text and written out term by term in
// pkmfem's frame (docs/theory.md). An independent computation for the vector IK to meet.
#include <array>
#include <cmath>

namespace pkm::test {

/// Eq. 10: slider positions D1, D2, D3 (m) at (alpha, beta, zc).
inline std::array<double, 3> eq10_slider_positions(double a, double l1, double l, double alpha, double beta,
                                                   double zc) {
  const double r3 = std::sqrt(3.0);
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const double z1 = zc - a / 2 * sb - r3 / 6 * a * sa * cb;
  const double z2 = zc + a / 2 * sb - r3 / 6 * a * sa * cb;
  const double z3 = zc + r3 / 3 * a * sa * cb;
  return {std::sqrt(l1 * l1 - z1 * z1) + a / 2 * cb - r3 / 2 * a * sa * sb,
          std::sqrt(l1 * l1 - z2 * z2) + a / 2 * cb + r3 / 2 * a * sa * sb,
          std::sqrt(l * l - z3 * z3) + r3 / 2 * a * ca};
}

/// Eq. 11: slider positions D1, D2, D3 (m) at (alpha', gamma, yc).
inline std::array<double, 3> eq11_slider_positions(double a, double l1, double L, double alpha, double gamma,
                                                   double yc) {
  const double r3 = std::sqrt(3.0);
  const double ca = std::cos(alpha), sa = std::sin(alpha), cg = std::cos(gamma), sg = std::sin(gamma);
  const double y1 = yc + a / 2 * sg - r3 / 6 * a * ca * cg;
  const double y2 = yc - a / 2 * sg - r3 / 6 * a * ca * cg;
  const double z3 = r3 / 2 * a * sa;
  return {std::sqrt(l1 * l1 - y1 * y1) + a / 2 * cg + r3 / 2 * a * ca * sg,
          std::sqrt(l1 * l1 - y2 * y2) + a / 2 * cg - r3 / 2 * a * ca * sg,
          std::sqrt(L * L - z3 * z3) + yc + r3 / 3 * a * ca * cg};
}

}  // namespace pkm::test
