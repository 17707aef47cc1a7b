#include "postproc/document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace pkm::postproc {

Document& Document::heading(int level, std::string text, std::string id) {
  if (level < 1 || level > 3) throw std::invalid_argument(fmt::format("Document: a heading of level {}", level));
  blocks.emplace_back(Heading{level, std::move(text), std::move(id)});
  return *this;
}

Document& Document::paragraph(Inline text) {
  blocks.emplace_back(Paragraph{std::move(text)});
  return *this;
}

Document& Document::facts(std::vector<std::pair<std::string, Inline>> items) {
  blocks.emplace_back(Facts{std::move(items)});
  return *this;
}

Document& Document::bullets(std::vector<Inline> items) {
  blocks.emplace_back(Bullets{std::move(items)});
  return *this;
}

Document& Document::preformatted(std::string text) {
  blocks.emplace_back(Preformatted{std::move(text)});
  return *this;
}

void validate(const DocTable& t) {
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != t.columns.size()) {
      throw std::invalid_argument(fmt::format("Document: row {} of a table has {} cells for {} columns", r,
                                              t.rows[r].size(), t.columns.size()));
    }
  }
  if (!t.row_class.empty() && t.row_class.size() != t.rows.size()) {
    throw std::invalid_argument(
        fmt::format("Document: a table of {} rows with {} row classes", t.rows.size(), t.row_class.size()));
  }
  if (!t.values.empty()) {
    if (t.values.size() != t.rows.size()) {
      throw std::invalid_argument(
          fmt::format("Document: a table of {} rows with values for {} rows", t.rows.size(), t.values.size()));
    }
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (t.values[r].size() != t.columns.size()) {
        throw std::invalid_argument(fmt::format("Document: row {} of a table has {} values for {} columns", r,
                                                t.values[r].size(), t.columns.size()));
      }
    }
  }
  for (const auto& [name, value] : t.attributes) {
    const bool ok = !name.empty() && std::isalpha(static_cast<unsigned char>(name[0])) &&
                    std::all_of(name.begin(), name.end(),
                                [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
    if (!ok) throw std::invalid_argument(fmt::format("Document: a table attribute named \"{}\"", name));
  }
}

Document& Document::table(DocTable t) {
  validate(t);
  blocks.emplace_back(std::move(t));
  return *this;
}

Document& Document::figure(std::string svg, std::string caption) {
  blocks.emplace_back(Figure{std::move(svg), std::move(caption)});
  return *this;
}

Document& Document::png_figure(std::string png, std::string caption) {
  blocks.emplace_back(Figure{{}, std::move(caption), std::move(png)});
  return *this;
}

}  // namespace pkm::postproc
