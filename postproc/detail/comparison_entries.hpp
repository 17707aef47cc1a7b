#pragma once
// The entries of a comparison as its JSON and its document list them: K11 … K66, the upper
// triangle (the matrices are symmetric), row by row.
#include <fmt/format.h>

#include <string>

#include "postproc/stiffness_comparison.hpp"

namespace pkm::postproc::detail {

[[nodiscard]] inline std::string entry_name(int i, int j) {
  return fmt::format("K{}{}", i + 1, j + 1);
}

template <class Row>
void for_each_upper_entry(const StiffnessComparison& c, Row&& row) {
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) row(i, j, c.entries[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
}

}  // namespace pkm::postproc::detail
