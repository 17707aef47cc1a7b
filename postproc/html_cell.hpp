#pragma once
// A report table cell: the exact value (17 significant digits) in data-value, which the
// browser tests read back, and `format` (fmt syntax) for the eye.
#include <fmt/format.h>

#include <string>

namespace pkm::postproc {

[[nodiscard]] inline std::string html_value_cell(double v, const char* format) {
  return fmt::format("<td data-value=\"{:.17g}\">{}</td>", v, fmt::format(fmt::runtime(format), v));
}

}  // namespace pkm::postproc
