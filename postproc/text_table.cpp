#include "postproc/text_table.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace pkm::postproc {

namespace {

std::string markdown_line(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const auto& c : cells) line += c.empty() ? std::string(" |") : " " + c + " |";
  return line + "\n";
}

std::string text_line(const TextTable& t, const std::vector<std::string>& cells) {
  std::string line = t.text_indent;
  bool first = true;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const TableColumn& c = t.columns[i];
    if (!c.in_text) continue;
    if (!first) line += ' ';
    first = false;
    line += c.text_width == 0 ? cells[i]
            : c.text_right    ? fmt::format("{:>{}}", cells[i], c.text_width)
                              : fmt::format("{:<{}}", cells[i], c.text_width);
  }
  return line + "\n";
}

void check(const TextTable& t) {
  for (const auto& r : t.rows) {
    if (r.size() != t.columns.size())
      throw std::invalid_argument(
          fmt::format("TextTable: a row of {} cells for {} columns", r.size(), t.columns.size()));
  }
}

}  // namespace

std::string render_markdown(const TextTable& t) {
  check(t);
  std::vector<std::string> header;
  std::string rule = "|";
  for (const auto& c : t.columns) {
    header.push_back(c.markdown_header);
    rule += "---|";
  }
  std::string out = markdown_line(header) + rule + "\n";
  for (const auto& r : t.rows) out += markdown_line(r);
  return out;
}

std::string render_text(const TextTable& t) {
  check(t);
  std::string out;
  if (t.text_header) {
    std::vector<std::string> header;
    for (const auto& c : t.columns) header.push_back(c.text_header);
    out += text_line(t, header);
  }
  for (const auto& r : t.rows) out += text_line(t, r);
  return out;
}

}  // namespace pkm::postproc
