#pragma once
// A report written once as a small document and rendered three ways: Markdown (to read, and
// for docs/generated), a self-contained HTML page, and plain text for a terminal. The blocks
// are headings, paragraphs, key-value facts, bullet lists, preformatted text, tables with
// units, and figures. Every rendering shows every block with the same text, except:
// - figures (an inline SVG, or a PNG embedded in base64) are drawn in HTML only; Markdown links
//   a figure that names its file (an image beside the document), text leaves figures out;
// - a table row's class (`ok`, `bad`) only colours the HTML row; the text says the verdict;
// - the HTML carries what a program reads back: a table's attributes (an id, data-*), each
//   cell's exact value (data-value, 17 significant digits) and a heading's id (an anchor).
// Cells are text already formatted with their precision; a column's unit is written in its
// header as "name [unit]".
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace pkm::postproc {

/// A run of inline text: plain, strong (bold in Markdown and HTML) or code (a literal: a
/// path, a case key). Text renders each as its plain text.
struct Span {
  enum class Style { plain, strong, code };
  Style style = Style::plain;
  std::string text;
};
using Inline = std::vector<Span>;
[[nodiscard]] inline Span plain(std::string s) {
  return {Span::Style::plain, std::move(s)};
}
[[nodiscard]] inline Span strong(std::string s) {
  return {Span::Style::strong, std::move(s)};
}
[[nodiscard]] inline Span code(std::string s) {
  return {Span::Style::code, std::move(s)};
}

struct DocColumn {
  std::string name;
  std::string unit;   ///< empty: none (the header is the name alone)
  bool right = true;  ///< numbers right-aligned, names left-aligned
};

/// An HTML attribute of a table: a lower-case name (`id`, `data-set`) and its value.
using DocAttribute = std::pair<std::string, std::string>;

struct DocTable {
  std::vector<DocColumn> columns;
  std::vector<std::vector<std::string>> rows;  ///< one cell per column
  std::vector<std::string> row_class;          ///< HTML only: per row, "" for none; empty: none
  /// HTML only: per row and cell, the exact number the cell's text rounds (data-value); empty:
  /// none, else one entry per cell, std::nullopt for a cell that is not a number.
  std::vector<std::vector<std::optional<double>>> values = {};
  std::string caption = {};                   ///< above the table; empty: none
  bool row_headers = false;                   ///< the first column names the rows (HTML th)
  std::vector<DocAttribute> attributes = {};  ///< HTML only, on the table element
};

struct Heading {
  int level = 1;  ///< 1 to 3
  std::string text;
  std::string id = {};  ///< HTML only: the anchor (named as a table attribute is); empty: none
};
struct Paragraph {
  Inline text;
};
/// "key: value" lines (a Markdown list, an HTML list with the key in bold).
struct Facts {
  std::vector<std::pair<std::string, Inline>> items;
};
struct Bullets {
  std::vector<Inline> items;
};
/// Text shown as it is, in a monospace block (conventions, legends).
struct Preformatted {
  std::string text;
};
/// A figure with its caption: an inline SVG, or a PNG image embedded in the page (base64 in a
/// data: URL, so that the page stands alone); consecutive figures sit side by side.
struct Figure {
  std::string svg;
  std::string caption;
  std::string png = {};   ///< the PNG file's bytes; drawn instead of `svg` when not empty
  std::string file = {};  ///< Markdown only: the image's path relative to the document; empty: none
};

/// Throws std::invalid_argument for a row whose cell count is not the column count, a
/// row_class or values that are neither empty nor one per row (and cell), or an attribute name
/// that is not a lower-case letter followed by lower-case letters, digits and '-', or is given
/// twice (a defect of the report's code). The renderers check every table so, also one put
/// into `blocks` directly.
void validate(const DocTable& t);

using Block = std::variant<Heading, Paragraph, Facts, Bullets, Preformatted, DocTable, Figure>;

struct Document {
  std::string title;  ///< the HTML page's title
  std::vector<Block> blocks;

  Document& heading(int level, std::string text, std::string id = {});
  Document& paragraph(Inline text);
  Document& facts(std::vector<std::pair<std::string, Inline>> items);
  Document& bullets(std::vector<Inline> items);
  Document& preformatted(std::string text);
  /// Throws as validate(t) does.
  Document& table(DocTable t);
  Document& figure(std::string svg, std::string caption);
  /// `png`: the bytes of a PNG file; `file`: its path relative to the document (for Markdown).
  Document& png_figure(std::string png, std::string caption, std::string file = {});
};

/// Blocks separated by an empty line; in a table cell `|` is escaped as `\|` and a line break
/// becomes a space; a table's caption is a bold line above it.
[[nodiscard]] std::string to_markdown(const Document& d);
/// A complete page: a doctype, UTF-8, the title, one style sheet, the blocks; all text escaped.
[[nodiscard]] std::string to_html(const Document& d);
/// Headings underlined (= for level 1, - for level 2, . below), tables in columns padded to
/// their widest cell (counted in code points) and separated by two spaces, a rule under the
/// header, its caption a line above it.
[[nodiscard]] std::string to_text(const Document& d);

}  // namespace pkm::postproc
