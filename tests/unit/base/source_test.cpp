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

// Issue 11: 40,000 bad rows gave 40,000 messages in 11 s. The first kMax errors are kept, the
// others counted; appending keeps the cap; the rendering ends with "too many errors".
TEST(Source, DiagnosticsStopAfterTwenty) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "bad line\n";
  SourceFile f{"s.csv", text};
  Diagnostics d;
  for (uint32_t i = 0; i < 1000; ++i) {
    d.error({i * 9, i * 9 + 1}, "bad row");
    EXPECT_EQ(d.full(), i + 1 >= Diagnostics::kMax);
  }
  d.warning({0, 1}, "a warning is still kept");
  EXPECT_TRUE(d.has_errors());
  EXPECT_EQ(d.all().size(), Diagnostics::kMax + 1);
  EXPECT_EQ(d.dropped(), 1000 - Diagnostics::kMax);
  const std::string out = d.render_all(f);
  EXPECT_EQ(out.substr(0, 22), "s.csv:1:1: error: bad ");
  EXPECT_NE(out.find("s.csv:20:1: error: bad row"), std::string::npos);
  EXPECT_EQ(out.find("s.csv:21:1:"), std::string::npos);
  EXPECT_NE(out.find("s.csv: error: too many errors; only the first 20 are shown\n"),
            std::string::npos);
  Diagnostics e;
  e.error({0, 1}, "first");
  e.append(d);
  EXPECT_EQ(e.all().size(), Diagnostics::kMax + 1);  // 20 errors and the warning
  EXPECT_TRUE(e.full());
  EXPECT_GT(e.dropped(), d.dropped());
}

}  // namespace recur
