#pragma once
// Reading a printed 6x6 matrix ([K10], [K30] of data/paper/tian2019-printed-values.toml, or any
// file with a table {scale = s, rows = [[...] x 6]}).
#include <string>

#include "analytic/printed_matrix.hpp"

namespace pkm::casefile {

/// Reads table `name` of the TOML file at `path`: `scale` (number) and `rows` (6 arrays of
/// 6 numbers, printed values). `decimals` is the number of printed decimals (4 for the
/// paper). Throws CaseError naming the file, the table and the problem.
[[nodiscard]] analytic::PrintedMatrix read_printed_matrix(const std::string& path, const std::string& name,
                                                          int decimals = 4);

}  // namespace pkm::casefile
