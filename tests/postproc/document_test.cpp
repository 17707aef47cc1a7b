// postproc::Document: one small document and its Markdown, HTML and text renderings, written
// out by hand; every rendering shows every block's text.
#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "postproc/document.hpp"

namespace pkm::postproc {
namespace {

Document sample() {
  Document d;
  d.title = "joints <S & R>";
  d.heading(1, "Joint stiffness");
  d.facts({{"case", {code("cases/a.toml")}}, {"units", {plain("N/m")}}});
  d.paragraph({strong("2 of 2 agree"), plain(" (within 1 %).")});
  d.table({{{"joint", "", false}, {"k", "N/m", true}, {"|v·w|", "", true}},
           {{"S", "2.5e+08", "1"}, {"Rλ", "8e+07", "0.99"}},
           {"ok", "bad"}});
  d.figure("<svg width=\"4\" height=\"4\"></svg>", "a figure");
  d.heading(2, "Notes");
  d.bullets({{plain("first")}, {plain("second, "), code("x")}});
  d.preformatted("a = 1\nb = 2");
  return d;
}

TEST(Document, MarkdownSeparatesBlocksByAnEmptyLineAndEscapesPipesInTables) {
  EXPECT_EQ(to_markdown(sample()),
            "# Joint stiffness\n"
            "\n"
            "- case: `cases/a.toml`\n"
            "- units: N/m\n"
            "\n"
            "**2 of 2 agree** (within 1 %).\n"
            "\n"
            "| joint | k [N/m] | \\|v·w\\| |\n"
            "|---|---:|---:|\n"
            "| S | 2.5e+08 | 1 |\n"
            "| Rλ | 8e+07 | 0.99 |\n"
            "\n"
            "## Notes\n"
            "\n"
            "- first\n"
            "- second, `x`\n"
            "\n"
            "```\n"
            "a = 1\n"
            "b = 2\n"
            "```\n");
}

TEST(Document, TextUnderlinesHeadingsAndPadsColumnsToTheWidestCellInCodePoints) {
  EXPECT_EQ(to_text(sample()),
            "Joint stiffness\n"
            "===============\n"
            "\n"
            "case: cases/a.toml\n"
            "units: N/m\n"
            "\n"
            "2 of 2 agree (within 1 %).\n"
            "\n"
            "joint  k [N/m]  |v·w|\n"
            "-----  -------  -----\n"
            "S      2.5e+08      1\n"
            "Rλ       8e+07   0.99\n"
            "\n"
            "Notes\n"
            "-----\n"
            "\n"
            "- first\n"
            "- second, x\n"
            "\n"
            "a = 1\n"
            "b = 2\n");
}

TEST(Document, HtmlIsOnePageWithEveryTextEscapedRowClassesAndTheFigure) {
  const std::string h = to_html(sample());
  EXPECT_EQ(h.rfind("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>joints &lt;S &amp; R&gt;"
                    "</title>",
                    0),
            0U);
  for (const char* part : {"<h1>Joint stiffness</h1>\n", "<li><b>case</b>: <code>cases/a.toml</code></li>\n",
                           "<p><b>2 of 2 agree</b> (within 1 %).</p>\n",
                           "<tr><th class=\"l\">joint</th><th>k [N/m]</th><th>|v·w|</th></tr>\n",
                           "<tr class=\"ok\"><td class=\"l\">S</td><td>2.5e+08</td><td>1</td></tr>\n",
                           "<tr class=\"bad\"><td class=\"l\">Rλ</td>",
                           "<figure><svg width=\"4\" height=\"4\"></svg><figcaption>a figure</figcaption></figure>\n",
                           "<h2>Notes</h2>\n", "<li>second, <code>x</code></li>\n", "<pre>a = 1\nb = 2\n</pre>\n"}) {
    EXPECT_NE(h.find(part), std::string::npos) << part;
  }
  EXPECT_EQ(h.substr(h.size() - 15), "</body></html>\n");
}

TEST(Document, CellsAreEscapedForEachRenderingAndAnEmptyDocumentIsEmpty) {
  Document d;
  d.title = "t";
  d.table({{{"a", "", false}}, {{"x | y <b>"}}, {}});
  EXPECT_EQ(to_markdown(d), "| a |\n|---|\n| x \\| y <b> |\n");
  EXPECT_NE(to_html(d).find("<td class=\"l\">x | y &lt;b&gt;</td>"), std::string::npos);
  EXPECT_EQ(to_text(d), "a\n---------\nx | y <b>\n");
  EXPECT_EQ(to_markdown(Document{}), "");
  EXPECT_EQ(to_text(Document{}), "");
}

TEST(Document, ARendererRefusesATableOfTheWrongShapePutInDirectly) {
  Document d;
  d.blocks.emplace_back(DocTable{{{"a", "", true}}, {{"1", "2"}}, {}});
  EXPECT_THROW((void)to_text(d), std::invalid_argument);
  EXPECT_THROW((void)to_markdown(d), std::invalid_argument);
  EXPECT_THROW((void)to_html(d), std::invalid_argument);
}

TEST(Document, ARowOfTheWrongLengthOrABadHeadingLevelIsADefect) {
  Document d;
  EXPECT_THROW(d.table({{{"a", "", true}, {"b", "", true}}, {{"1"}}, {}}), std::invalid_argument);
  EXPECT_THROW(d.table({{{"a", "", true}}, {{"1"}, {"2"}}, {"ok"}}), std::invalid_argument);
  EXPECT_THROW(d.heading(4, "x"), std::invalid_argument);
  EXPECT_TRUE(d.blocks.empty());
}

// What a program reads back from the HTML: a table's attributes and caption, the row headers,
// each cell's exact value (17 significant digits, nothing for a text cell), a heading's anchor.
TEST(Document, HtmlCarriesTableAttributesExactValuesRowHeadersAndAnchors) {
  Document d;
  d.heading(3, "pose 4", "pose-grid-4");
  DocTable t{{{"", "", false}, {"k", "N/m", true}, {"note", "", false}}, {{"kx", "0.1", "a"}, {"ky", "–", "b"}}, {}};
  t.values = {{std::nullopt, 0.1, std::nullopt}, {std::nullopt, std::nullopt, std::nullopt}};
  t.caption = "K & C";
  t.row_headers = true;
  t.attributes = {{"data-set", "grid"}, {"data-comparison", "fe:\"a\""}};
  d.table(t);
  const std::string h = to_html(d);
  for (const char* part :
       {"<h3 id=\"pose-grid-4\">pose 4</h3>\n",
        "<table data-set=\"grid\" data-comparison=\"fe:&quot;a&quot;\"><caption>K &amp; C</caption><tr>",
        "<tr><th>kx</th><td data-value=\"0.10000000000000001\">0.1</td><td class=\"l\">a</td></tr>\n",
        "<tr><th>ky</th><td>–</td><td class=\"l\">b</td></tr>\n"}) {
    EXPECT_NE(h.find(part), std::string::npos) << part;
  }
  // Markdown and text show the caption above the table, and neither the anchor nor the values.
  EXPECT_EQ(to_markdown(d),
            "### pose 4\n\n**K & C**\n\n|  | k [N/m] | note |\n|---|---:|---|\n| kx | 0.1 | a |\n| ky | – | b |\n");
  EXPECT_EQ(to_text(d),
            "pose 4\n......\n\nK & C\n    k [N/m]  note\n--  -------  ----\nkx      0.1  a\nky        –  b\n");
}

// RFC 4648, section 10: the base64 test vectors, each as the PNG bytes of a figure.
TEST(Document, APngFigureIsEmbeddedInBase64) {
  const std::vector<std::pair<std::string, std::string>> vectors = {{"f", "Zg=="},         {"fo", "Zm8="},
                                                                    {"foo", "Zm9v"},       {"foob", "Zm9vYg=="},
                                                                    {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [bytes, encoded] : vectors) {
    Document d;
    d.png_figure(bytes, "a <plot>");
    EXPECT_NE(to_html(d).find("<figure><img alt=\"a &lt;plot&gt;\" src=\"data:image/png;base64," + encoded +
                              "\"><figcaption>a &lt;plot&gt;</figcaption></figure>\n"),
              std::string::npos)
        << bytes;
    EXPECT_EQ(to_markdown(d), "");
  }
  Document d;
  d.png_figure(std::string("\x89PNG\xff\x00", 6), "binary");
  EXPECT_NE(to_html(d).find("base64,iVBOR/8A\""), std::string::npos);
  // Markdown links a figure that names its file; text never shows one.
  d.png_figure("f", "the map", "figures/map.png");
  EXPECT_EQ(to_markdown(d), "![the map](figures/map.png)\n");
  EXPECT_EQ(to_text(d), "");
}

TEST(Document, ValuesOfTheWrongShapeOrABadAttributeNameAreADefect) {
  Document d;
  DocTable t{{{"a", "", true}}, {{"1"}, {"2"}}, {}};
  t.values = {{1.0}};
  EXPECT_THROW(d.table(t), std::invalid_argument);
  t.values = {{1.0}, {2.0, 3.0}};
  EXPECT_THROW(d.table(t), std::invalid_argument);
  t.values = {};
  for (const char* name : {"", "Data-x", "data x", "1d", "on\"click"}) {
    t.attributes = {{name, "v"}};
    EXPECT_THROW(d.table(t), std::invalid_argument) << name;
  }
  t.attributes = {{"id", "a"}, {"id", "b"}};
  EXPECT_THROW(d.table(t), std::invalid_argument) << "an attribute twice";
  for (const char* id : {"Pose-1", "pose 1", "-x"}) EXPECT_THROW(d.heading(2, "h", id), std::invalid_argument) << id;
  EXPECT_TRUE(d.blocks.empty());
}

TEST(Document, ALineBreakInAMarkdownCellStaysInItsRow) {
  Document d;
  d.table({{{"error", "", false}}, {{"first line\nsecond line"}}, {}});
  EXPECT_EQ(to_markdown(d), "| error |\n|---|\n| first line second line |\n");
}

}  // namespace
}  // namespace pkm::postproc
