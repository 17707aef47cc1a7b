#pragma once
// A table written once and rendered two ways: as Markdown (| a | b |, a header and its
// |---| rule) and as aligned plain text for a terminal (each cell padded to its column's
// width, cells separated by one space, every line after an indent). Cells are text already
// formatted with their precision; the units are in the headers, which may differ between
// the renderings ("h [mm]" in Markdown, "h_mm" where a terminal wants one word).
#include <string>
#include <vector>

namespace pkm::postproc {

struct TableColumn {
  std::string markdown_header;
  std::string text_header;
  int text_width = 0;      ///< plain text: padded to this many characters (0: as it is)
  bool text_right = true;  ///< plain text: right-aligned (numbers) or left-aligned (names)
  bool in_text = true;     ///< false: a Markdown-only column (a row label the text omits)
};

struct TextTable {
  std::vector<TableColumn> columns;
  std::vector<std::vector<std::string>> rows;  ///< one cell per column
  std::string text_indent;                     ///< plain text: before every line
  bool text_header = true;                     ///< plain text: a header line first
};

/// The Markdown table: "| h1 | h2 |", "|---|---|", then a line per row; an empty cell is "| |".
[[nodiscard]] std::string render_markdown(const TextTable& t);
/// The plain-text table: the header line (when text_header), then a line per row.
[[nodiscard]] std::string render_text(const TextTable& t);

}  // namespace pkm::postproc
