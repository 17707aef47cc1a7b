#include "postproc/document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace pkm::postproc {

namespace {

// An attribute name or an id: a lower-case letter, then lower-case letters, digits and '-'.
bool is_name(const std::string& s) {
  return !s.empty() && s[0] >= 'a' && s[0] <= 'z' && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

}  // namespace

Document& Document::heading(int level, std::string text, std::string id) {
  if (level < 1 || level > 3) throw std::invalid_argument(fmt::format("Document: a heading of level {}", level));
  if (!id.empty() && !is_name(id)) throw std::invalid_argument(fmt::format("Document: a heading id \"{}\"", id));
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
  for (std::size_t i = 0; i < t.attributes.size(); ++i) {
    const std::string& name = t.attributes[i].first;
    if (!is_name(name)) throw std::invalid_argument(fmt::format("Document: a table attribute named \"{}\"", name));
    for (std::size_t j = 0; j < i; ++j) {
      if (t.attributes[j].first == name)
        throw std::invalid_argument(fmt::format("Document: the table attribute \"{}\" given twice", name));
    }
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

Document& Document::png_figure(std::string png, std::string caption, std::string file) {
  blocks.emplace_back(Figure{{}, std::move(caption), std::move(png), std::move(file)});
  return *this;
}

}  // namespace pkm::postproc
