// postproc::Document: one small document and its Markdown, HTML and text renderings, written
// out by hand; every rendering shows every block's text.
#include <gtest/gtest.h>

#include <stdexcept>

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

}  // namespace
}  // namespace pkm::postproc
