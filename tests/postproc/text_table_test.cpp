// postproc::TextTable: one table, its Markdown and its aligned-text renderings written out by
// hand.
#include <gtest/gtest.h>

#include <stdexcept>

#include "postproc/text_table.hpp"

namespace pkm::postproc {
namespace {

TextTable sample() {
  TextTable t;
  t.columns = {{"joint", "joint", 6, false}, {"k [N/m]", "k_N_per_m", 10}, {"source", "source", 0}};
  t.rows = {{"S", "2.5e+08", "richardson"}, {"R", "8e+07", "finest"}};
  return t;
}

TEST(TextTable, MarkdownHasAHeaderARuleAndALinePerRow) {
  EXPECT_EQ(render_markdown(sample()),
            "| joint | k [N/m] | source |\n"
            "|---|---|---|\n"
            "| S | 2.5e+08 | richardson |\n"
            "| R | 8e+07 | finest |\n");
}

TEST(TextTable, TextPadsEachColumnToItsWidthAndAlignment) {
  EXPECT_EQ(render_text(sample()),
            "joint   k_N_per_m source\n"
            "S         2.5e+08 richardson\n"
            "R           8e+07 finest\n");
}

TEST(TextTable, TextIndentsOmitsMarkdownOnlyColumnsAndMayDropTheHeader) {
  TextTable t;
  t.columns = {{"", "", 0, true, false}, {"1", "", 4}, {"2", "", 4}};
  t.rows = {{"1", "a", "bb"}};
  t.text_indent = "  ";
  t.text_header = false;
  EXPECT_EQ(render_text(t), "     a   bb\n");
  EXPECT_EQ(render_markdown(t), "| | 1 | 2 |\n|---|---|---|\n| 1 | a | bb |\n");
}

TEST(TextTable, ARowOfTheWrongWidthIsRefused) {
  TextTable t = sample();
  t.rows.push_back({"S", "1"});
  EXPECT_THROW((void)render_markdown(t), std::invalid_argument);
  EXPECT_THROW((void)render_text(t), std::invalid_argument);
}

}  // namespace
}  // namespace pkm::postproc
