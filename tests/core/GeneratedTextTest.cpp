// Names from the user's input in generated files: markdownText (report.md, active-queries.md) and csvField
// (summary.csv and every other CSV) keep a hostile name inert and read back whole.
#include "hscot/core/CsvField.hpp"
#include "hscot/core/MarkdownText.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(MarkdownText, KeepsPlainNames) {
  EXPECT_EQ(markdownText("gridworld-estop"), "gridworld-estop");
  EXPECT_EQ(markdownText("demonstration+estop @mistake:0.1"), "demonstration+estop @mistake:0.1");
  EXPECT_EQ(markdownText("β ≈ 2"), "β ≈ 2");  // UTF-8 as is
  EXPECT_EQ(markdownText(""), "");
}

TEST(MarkdownText, EscapesHtmlAndTableSeparators) {
  EXPECT_EQ(markdownText("<svg onload=alert(1)>"), "&lt;svg onload=alert(1)&gt;");
  EXPECT_EQ(markdownText("<b>x</b>|y"), "&lt;b&gt;x&lt;/b&gt;\\|y");
  EXPECT_EQ(markdownText("a&amp;b"), "a&amp;amp;b");  // an entity in a name stays literal text
}

TEST(MarkdownText, EscapesInlineMarkup) {
  EXPECT_EQ(markdownText("*a*_b_`c`"), "\\*a\\*\\_b\\_\\`c\\`");
  EXPECT_EQ(markdownText("[x](http://e)"), "\\[x\\](http://e)");
  EXPECT_EQ(markdownText("~~s~~ $m$ \\"), "\\~\\~s\\~\\~ \\$m\\$ \\\\");
}

TEST(MarkdownText, KeepsControlBytesOnTheLine) {
  EXPECT_EQ(markdownText("a\nb|c"), "a\\\\nb\\|c");  // shown as \n (its '\' escaped), the row is not ended
  EXPECT_EQ(markdownText(std::string_view("a\r\0b", 4)), "a\\\\r\\\\x00b");
  EXPECT_EQ(markdownText("a\nb").find('\n'), std::string::npos);
}

TEST(MarkdownText, LinkTargetsArePercentEncoded) {
  EXPECT_EQ(markdownLinkTarget("fig5_heldout_regret_gridworld.png"), "fig5_heldout_regret_gridworld.png");
  EXPECT_EQ(markdownLinkTarget("a b).png"), "a%20b%29.png");
  EXPECT_EQ(markdownLinkTarget("<x>"), "%3Cx%3E");
}

TEST(CsvField, QuotesOnlyFieldsThatNeedIt) {
  EXPECT_EQ(csvField("gridworld"), "gridworld");
  EXPECT_EQ(csvField("<b>x</b>|y"), "<b>x</b>|y");  // no CSV special: as is
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("a\nb"), "\"a\nb\"");
  EXPECT_EQ(csvField("a\rb"), "\"a\rb\"");
  EXPECT_EQ(csvField(""), "");
}

TEST(CsvField, QuotedFieldDoublesQuotes) {
  EXPECT_EQ(quotedCsvField("grid"), "\"grid\"");
  EXPECT_EQ(quotedCsvField("a\"b"), "\"a\"\"b\"");
}

}  // namespace
}  // namespace hscot
