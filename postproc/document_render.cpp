// The three renderings of a Document (postproc/document.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "core/text_escape.hpp"
#include "postproc/document.hpp"

namespace pkm::postproc {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string header_text(const DocColumn& c) {
  return c.unit.empty() ? c.name : fmt::format("{} [{}]", c.name, c.unit);
}

// Code points of UTF-8 text: what a terminal's column count is for the text these reports hold
// (Latin, Greek and mathematical signs; no double-width characters).
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U; }));
}

std::string with_newline(std::string s) {
  if (s.empty() || s.back() != '\n') s += '\n';
  return s;
}

// --- Markdown

std::string markdown_inline(const Inline& text) {
  std::string s;
  for (const auto& span : text) {
    switch (span.style) {
      case Span::Style::plain:
        s += span.text;
        break;
      case Span::Style::strong:
        s += fmt::format("**{}**", span.text);
        break;
      case Span::Style::code:
        s += fmt::format("`{}`", span.text);
        break;
    }
  }
  return s;
}

std::string markdown_cell(const std::string& text) {
  std::string s;
  for (const char c : text) {
    if (c == '\n' || c == '\r') {  // a line break would end the table row
      s += ' ';
      continue;
    }
    if (c == '|') s += '\\';
    s += c;
  }
  return s;
}

std::string markdown_table(const DocTable& t) {
  validate(t);
  std::string s = t.caption.empty() ? "|" : fmt::format("**{}**\n\n|", t.caption), rule = "|";
  for (const auto& c : t.columns) {
    s += fmt::format(" {} |", markdown_cell(header_text(c)));
    rule += c.right ? "---:|" : "---|";
  }
  s += fmt::format("\n{}\n", rule);
  for (const auto& row : t.rows) {
    s += "|";
    for (const auto& cell : row) s += fmt::format(" {} |", markdown_cell(cell));
    s += "\n";
  }
  return s;
}

std::string markdown_block(const Block& b) {
  return std::visit(Overloaded{
                        [](const Heading& h) {
                          return fmt::format("{} {}\n", std::string(static_cast<std::size_t>(h.level), '#'), h.text);
                        },
                        [](const Paragraph& p) { return markdown_inline(p.text) + "\n"; },
                        [](const Facts& f) {
                          std::string s;
                          for (const auto& [key, value] : f.items)
                            s += fmt::format("- {}: {}\n", key, markdown_inline(value));
                          return s;
                        },
                        [](const Bullets& l) {
                          std::string s;
                          for (const auto& item : l.items) s += fmt::format("- {}\n", markdown_inline(item));
                          return s;
                        },
                        [](const Preformatted& p) { return fmt::format("```\n{}```\n", with_newline(p.text)); },
                        [](const DocTable& t) { return markdown_table(t); },
                        [](const Figure& f) {
                          return f.file.empty() ? std::string() : fmt::format("![{}]({})\n", f.caption, f.file);
                        },
                    },
                    b);
}

// --- HTML

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:75em;margin:1em auto;padding:0 1em}"
    "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
    "td.l,th.l,tr>th:first-child{text-align:left}tr.ok{background:#dfd}tr.bad{background:#fdd}"
    "caption{font-weight:bold;text-align:left}code{background:#f3f3f3}"
    "pre{background:#f4f4f4;padding:0.5em;overflow-x:auto}figure{display:inline-block;margin:0.5em;"
    "vertical-align:top}img{max-width:100%}";

std::string html_inline(const Inline& text) {
  std::string s;
  for (const auto& span : text) {
    const std::string t = core::html_escape(span.text);
    switch (span.style) {
      case Span::Style::plain:
        s += t;
        break;
      case Span::Style::strong:
        s += fmt::format("<b>{}</b>", t);
        break;
      case Span::Style::code:
        s += fmt::format("<code>{}</code>", t);
        break;
    }
  }
  return s;
}

// One body cell: a row header (th, aligned by the style sheet) or a td with its alignment and
// exact value.
std::string html_cell(const DocTable& t, std::size_t r, std::size_t i) {
  const std::string text = core::html_escape(t.rows[r][i]);
  const std::string value =
      t.values.empty() || !t.values[r][i] ? std::string() : fmt::format(" data-value=\"{:.17g}\"", *t.values[r][i]);
  if (i == 0 && t.row_headers) return fmt::format("<th{}>{}</th>", value, text);
  return fmt::format("<td{}{}>{}</td>", t.columns[i].right ? "" : " class=\"l\"", value, text);
}

std::string html_table(const DocTable& t) {
  validate(t);
  std::string s = "<table";
  for (const auto& [name, value] : t.attributes) s += fmt::format(" {}=\"{}\"", name, core::html_escape(value));
  s += ">";
  if (!t.caption.empty()) s += fmt::format("<caption>{}</caption>", core::html_escape(t.caption));
  s += "<tr>";
  for (const auto& c : t.columns)
    s += fmt::format("<th{}>{}</th>", c.right ? "" : " class=\"l\"", core::html_escape(header_text(c)));
  s += "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string cls = t.row_class.empty() ? std::string() : t.row_class[r];
    s += cls.empty() ? std::string("<tr>") : fmt::format("<tr class=\"{}\">", core::html_escape(cls));
    for (std::size_t i = 0; i < t.columns.size(); ++i) s += html_cell(t, r, i);
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

// RFC 4648 base64 (the alphabet with + and /, padded with =): a PNG inside a data: URL.
std::string base64(const std::string& bytes) {
  static constexpr const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((bytes.size() + 2) / 3));
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8U) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0U);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63U] : '=';
  }
  return out;
}

std::string html_figure(const Figure& f) {
  const std::string caption = core::html_escape(f.caption);
  if (f.png.empty()) return fmt::format("<figure>{}<figcaption>{}</figcaption></figure>\n", f.svg, caption);
  return fmt::format(
      "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption>"
      "</figure>\n",
      caption, base64(f.png));
}

std::string html_block(const Block& b) {
  return std::visit(
      Overloaded{
          [](const Heading& h) {
            const std::string id = h.id.empty() ? std::string() : fmt::format(" id=\"{}\"", core::html_escape(h.id));
            return fmt::format("<h{0}{1}>{2}</h{0}>\n", h.level, id, core::html_escape(h.text));
          },
          [](const Paragraph& p) { return fmt::format("<p>{}</p>\n", html_inline(p.text)); },
          [](const Facts& f) {
            std::string s = "<ul>\n";
            for (const auto& [key, value] : f.items)
              s += fmt::format("<li><b>{}</b>: {}</li>\n", core::html_escape(key), html_inline(value));
            return s + "</ul>\n";
          },
          [](const Bullets& l) {
            std::string s = "<ul>\n";
            for (const auto& item : l.items) s += fmt::format("<li>{}</li>\n", html_inline(item));
            return s + "</ul>\n";
          },
          [](const Preformatted& p) { return fmt::format("<pre>{}</pre>\n", core::html_escape(with_newline(p.text))); },
          [](const DocTable& t) { return html_table(t); },
          [](const Figure& f) { return html_figure(f); },
      },
      b);
}

// --- plain text

std::string text_inline(const Inline& text) {
  std::string s;
  for (const auto& span : text) s += span.text;
  return s;
}

std::string text_line(const DocTable& t, const std::vector<std::string>& cells, const std::vector<std::size_t>& w) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string pad(w[i] - display_width(cells[i]), ' ');
    if (i > 0) s += "  ";
    s += t.columns[i].right ? pad + cells[i] : cells[i] + pad;
  }
  s.erase(s.find_last_not_of(' ') + 1);
  return s + "\n";
}

std::string text_table(const DocTable& t) {
  validate(t);
  std::vector<std::string> header;
  std::vector<std::size_t> w;
  for (const auto& c : t.columns) {
    header.push_back(header_text(c));
    w.push_back(display_width(header.back()));
  }
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) w[i] = std::max(w[i], display_width(row[i]));
  }
  std::vector<std::string> rule;
  for (const std::size_t n : w) rule.emplace_back(n, '-');
  std::string s = t.caption.empty() ? std::string() : t.caption + "\n";
  s += text_line(t, header, w) + text_line(t, rule, w);
  for (const auto& row : t.rows) s += text_line(t, row, w);
  return s;
}

std::string text_block(const Block& b) {
  return std::visit(Overloaded{
                        [](const Heading& h) {
                          const char mark = h.level == 1 ? '=' : h.level == 2 ? '-' : '.';
                          return fmt::format("{}\n{}\n", h.text, std::string(display_width(h.text), mark));
                        },
                        [](const Paragraph& p) { return text_inline(p.text) + "\n"; },
                        [](const Facts& f) {
                          std::string s;
                          for (const auto& [key, value] : f.items)
                            s += fmt::format("{}: {}\n", key, text_inline(value));
                          return s;
                        },
                        [](const Bullets& l) {
                          std::string s;
                          for (const auto& item : l.items) s += fmt::format("- {}\n", text_inline(item));
                          return s;
                        },
                        [](const Preformatted& p) { return with_newline(p.text); },
                        [](const DocTable& t) { return text_table(t); },
                        [](const Figure&) { return std::string(); },
                    },
                    b);
}

// Blocks, each ending in a newline, separated by an empty line; a block that renders to nothing
// (a figure in Markdown or text) leaves no gap.
template <class Render>
std::string joined(const Document& d, Render&& render) {
  std::string s;
  for (const auto& b : d.blocks) {
    const std::string r = render(b);
    if (r.empty()) continue;
    if (!s.empty()) s += "\n";
    s += r;
  }
  return s;
}

}  // namespace

std::string to_markdown(const Document& d) {
  return joined(d, markdown_block);
}

std::string to_text(const Document& d) {
  return joined(d, text_block);
}

std::string to_html(const Document& d) {
  std::string s = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n<style>{}</style></head>"
      "<body>\n",
      core::html_escape(d.title), kStyle);
  for (const auto& b : d.blocks) s += html_block(b);
  return s + "</body></html>\n";
}

}  // namespace pkm::postproc
