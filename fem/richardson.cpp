#include "fem/richardson.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include "core/error.hpp"

namespace pkm::fem {

RichardsonEstimate richardson(double f1, double f2, double f3, double r) {
  if (!(r > 1.0))
    throw core::Error(core::ErrorKind::input, "richardson: refinement ratio must exceed 1, got " + std::to_string(r));
  RichardsonEstimate e;
  const double d12 = f1 - f2, d23 = f2 - f3;
  e.monotone = d12 * d23 > 0.0;
  if (!e.monotone) {
    e.order = std::numeric_limits<double>::quiet_NaN();
    e.extrapolated = f3;
    return e;
  }
  e.order = std::log(d12 / d23) / std::log(r);
  e.extrapolated = f3 + (f3 - f2) / (std::pow(r, e.order) - 1.0);
  return e;
}

}  // namespace pkm::fem
