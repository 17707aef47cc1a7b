#pragma once
// The two non-finite doubles by name: +inf (an unbounded range, an infinite compliance) and
// the quiet NaN (a value that does not exist, e.g. the derivative of a repeated eigenvalue).
#include <limits>

namespace pkm::core {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace pkm::core
