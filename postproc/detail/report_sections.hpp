#pragma once
// The parts of the batch report's document (postproc/report_builder.hpp), each built from its
// part of the report data (batch/report_data.hpp), and a table row that keeps each number's
// exact value beside its rounded text.
#include <fmt/format.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "postproc/document.hpp"

namespace pkm::postproc::detail {

/// One table row: cell texts and, per cell, the exact number (std::nullopt for text).
struct ValueRow {
  std::vector<std::string> cells;
  std::vector<std::optional<double>> values;

  ValueRow& text(std::string s) {
    cells.push_back(std::move(s));
    values.emplace_back();
    return *this;
  }
  /// `format`: fmt syntax for the eye, e.g. "{:.4e}".
  ValueRow& number(double v, const char* format) {
    cells.push_back(fmt::format(fmt::runtime(format), v));
    values.emplace_back(v);
    return *this;
  }
  /// A JSON value that is not a number (null: not computed) is shown as "–" without a value.
  ValueRow& number(const nlohmann::json& v, const char* format) {
    return v.is_number() ? number(v.get<double>(), format) : text("–");
  }
};

inline void add_row(DocTable& t, ValueRow row) {
  t.rows.push_back(std::move(row.cells));
  t.values.push_back(std::move(row.values));
}

/// "12.3 %" (three significant digits) of a fraction.
[[nodiscard]] inline std::string percent(double fraction) {
  return fmt::format("{:.3g} %", 100.0 * fraction);
}

/// The PNG figures among `figures` whose file name satisfies `wanted`, embedded, each captioned
/// with its name (the SVG beside it in figures/ is named too).
void append_png_figures(Document& d, const std::vector<std::string>& figures,
                        const std::function<bool(const std::string&)>& wanted);

/// One pose set: the verdict and diagonal statistics of each FE:analytic comparison, the
/// assumption that moves them, FE against FE, the Richardson summary, the dominant inputs, and
/// the set's figures (postproc/report_figures.hpp; `set_names`: every set of the report).
void append_set_section(Document& d, const nlohmann::json& set, const std::vector<std::string>& figures,
                        double tolerance, const std::vector<std::string>& set_names);

/// One set's summary of the Richardson-extrapolated solid leg (batch/report_extrapolation.hpp).
void append_extrapolation(Document& d, const std::string& set_name, const nlohmann::json& summary);

/// Per mesh-convergence study (postproc/report_convergence.hpp): its table and figure.
void append_convergence(Document& d, const nlohmann::json& studies, const std::vector<std::string>& figures);

}  // namespace pkm::postproc::detail
