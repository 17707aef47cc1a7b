#include "postproc/document.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace pkm::postproc {

Document& Document::heading(int level, std::string text) {
  if (level < 1 || level > 3) throw std::invalid_argument(fmt::format("Document: a heading of level {}", level));
  blocks.emplace_back(Heading{level, std::move(text)});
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

}  // namespace pkm::postproc
