// CSV text cells (recur/base/csv.h): formula-like text is neutralised with a ', numbers are
// never passed through csv_text, and a reader gets the text back exactly (issue 11).
#include "recur/base/csv.h"

#include <gtest/gtest.h>

#include <random>

namespace recur {
namespace {

// One cell of RFC 4180 CSV, unquoted.
std::string unquote(const std::string& cell) {
  if (cell.empty() || cell[0] != '"') return cell;
  std::string out;
  for (size_t i = 1; i + 1 < cell.size(); ++i) {
    if (cell[i] == '"') ++i;  // "" inside
    out += cell[i];
  }
  return out;
}

TEST(CsvText, NeutralisesFormulaLeadsOfTextOnly) {
  EXPECT_EQ(csv_text("=1+1"), "'=1+1");
  EXPECT_EQ(csv_text("+R1"), "'+R1");
  EXPECT_EQ(csv_text("-B1"), "'-B1");
  EXPECT_EQ(csv_text("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csv_text("\tx"), "'\tx");
  EXPECT_EQ(csv_text("'quoted"), "''quoted");  // so that recur's ' is always recognisable
  EXPECT_EQ(csv_text("R1"), "R1");
  EXPECT_EQ(csv_text("a=b"), "a=b");  // only the first character counts
  EXPECT_EQ(csv_text(""), "");
  // Quoting after neutralising.
  EXPECT_EQ(csv_text("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_text("=HYPERLINK(\"x\",\"y\")"), "\"'=HYPERLINK(\"\"x\"\",\"\"y\"\")\"");
  EXPECT_EQ(csv_text("two\nlines"), "\"two\nlines\"");
  // A name that is a negative number is text, so it is neutralised too; numbers the writers
  // print as numbers (std::to_string(-1)) never pass through csv_text.
  EXPECT_EQ(csv_text("-1"), "'-1");
}

TEST(CsvText, ReadsBackExactly) {
  EXPECT_EQ(csv_text_value("'=1+1"), "=1+1");
  EXPECT_EQ(csv_text_value("''quoted"), "'quoted");
  EXPECT_EQ(csv_text_value("'plain"), "'plain");  // not written by csv_text: left alone
  EXPECT_EQ(csv_text_value("-1"), "-1");
  std::mt19937 rng(11);
  const std::string alphabet = "=+-@'\t\r\n,\" aZ09;|";
  for (int i = 0; i < 5000; ++i) {
    std::string text(rng() % 6, ' ');
    for (char& c : text) c = alphabet[rng() % alphabet.size()];
    const std::string cell = unquote(csv_text(text));
    ASSERT_EQ(csv_text_value(cell), text) << "[" << text << "]";
    if (!cell.empty()) {
      const char c = cell[0];
      ASSERT_FALSE(c == '=' || c == '+' || c == '-' || c == '@' || c == '\t' || c == '\r')
          << "[" << text << "] -> [" << cell << "]";
    }
  }
}

}  // namespace
}  // namespace recur
