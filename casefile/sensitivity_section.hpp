#pragma once
// [sensitivity]: the uncertain inputs of a case and how their spread is propagated.
//
//   [sensitivity]
//   monte_carlo_samples = 2000        # 0 .. 1e7; 0: first order only (default 1000)
//   seed = 20261220                   # of the Monte Carlo samples (default 20261220)
//   [sensitivity.uncertain]           # each key an input: its case key or its symbol
//   Ksp = { interval = [4.488e8, 5.171e8] }                  # uniform on [lower, upper]
//   "physical.link_outer_diameter_mm" = { normal = [10.0, 0.02] }   # mean, standard deviation
// Values are in the unit of the input's case key (mm for the _mm keys). Errors name the file,
// line, key and values.
#include "casefile/table_reader.hpp"
#include "sensitivity/uncertainty.hpp"

namespace pkm::casefile {

[[nodiscard]] sensitivity::UncertaintySpec parse_sensitivity(TableReader r);

}  // namespace pkm::casefile
