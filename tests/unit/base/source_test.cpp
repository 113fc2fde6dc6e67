#include "recur/base/source.h"

#include <gtest/gtest.h>

namespace recur {

TEST(Source, LineColumn) {
  EXPECT_EQ(line_col("ab\ncd", 4).line, 2u);
  EXPECT_EQ(line_col("ab\ncd", 4).column, 2u);
}

TEST(Source, RenderCaret) {
  SourceFile f{"m.prism", "dtmc\nmodule M x : [0..1] init y; endmodule\n"};
  Diagnostic d{Severity::Error, {30, 31}, "unknown identifier \"y\""};
  EXPECT_EQ(render(f, d),
            "m.prism:2:26: error: unknown identifier \"y\"\n"
            "module M x : [0..1] init y; endmodule\n"
            "                         ^\n");
}

TEST(Source, RenderNonPrintable) {
  SourceFile f{"g", std::string("a\x01" "b")};
  Diagnostic d{Severity::Error, {1, 2}, "bad byte"};
  EXPECT_EQ(render(f, d), "g:1:2: error: bad byte\na?b\n ^\n");
}

}  // namespace recur
