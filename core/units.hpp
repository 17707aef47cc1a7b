#pragma once
// Units at the edges. Inside pkmfem every quantity is SI (m, rad, N, Pa); case files and
// reports speak mm and degrees in keys that say so (_mm, _deg), converted here, once.
#include <numbers>

namespace pkm::core {

inline constexpr double kPi = std::numbers::pi;

/// Degrees to radians, as deg * pi / 180 (in this order, so every stored result is reproduced bit for bit).
[[nodiscard]] constexpr double deg_to_rad(double deg) noexcept {
  return deg * kPi / 180.0;
}

/// Degrees per radian, 180 / pi: rad * kDegreesPerRadian is an angle in degrees.
inline constexpr double kDegreesPerRadian = 180.0 / kPi;

/// Millimetres to metres and back.
[[nodiscard]] constexpr double mm_to_m(double mm) noexcept {
  return mm * 1e-3;
}
[[nodiscard]] constexpr double m_to_mm(double m) noexcept {
  return m * 1e3;
}

}  // namespace pkm::core
