#pragma once
// Wall-clock seconds for progress lines and timings (steady clock: never goes back).
#include <chrono>

namespace pkm::core {

[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace pkm::core
