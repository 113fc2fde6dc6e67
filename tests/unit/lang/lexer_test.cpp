#include "recur/lang/lexer.h"

#include <gtest/gtest.h>

namespace recur::lang {
namespace {

std::vector<Tok> kinds(std::string_view text, Diagnostics* diags = nullptr) {
  Diagnostics local;
  std::vector<Tok> out;
  for (const auto& t : tokenize(text, diags ? *diags : local)) out.push_back(t.kind);
  return out;
}

TEST(Lexer, OperatorsTakeTheLongestMatch) {
  EXPECT_EQ(kinds("<=> => -> <= >= != .. < > = ! -"),
            (std::vector<Tok>{Tok::Iff, Tok::Implies, Tok::Arrow, Tok::Le, Tok::Ge, Tok::Neq,
                              Tok::DotDot, Tok::Lt, Tok::Gt, Tok::Eq, Tok::Not, Tok::Minus,
                              Tok::End}));
}

TEST(Lexer, NumbersIntDoubleAndRangeDots) {
  Diagnostics d;
  auto toks = tokenize("0 42 0.5 .5 1e3 2E-2 1.5e+2 [0..10]", d);
  std::vector<std::pair<Tok, std::string>> got;
  for (const auto& t : toks) got.emplace_back(t.kind, t.text);
  EXPECT_EQ(got[0], (std::pair<Tok, std::string>{Tok::Int, "0"}));
  EXPECT_EQ(got[1], (std::pair<Tok, std::string>{Tok::Int, "42"}));
  EXPECT_EQ(got[2], (std::pair<Tok, std::string>{Tok::Double, "0.5"}));
  EXPECT_EQ(got[3], (std::pair<Tok, std::string>{Tok::Double, ".5"}));
  EXPECT_EQ(got[4], (std::pair<Tok, std::string>{Tok::Double, "1e3"}));
  EXPECT_EQ(got[5], (std::pair<Tok, std::string>{Tok::Double, "2E-2"}));
  EXPECT_EQ(got[6], (std::pair<Tok, std::string>{Tok::Double, "1.5e+2"}));
  // "0..10" is 0, '..', 10, not the double "0." followed by ".10".
  EXPECT_EQ(got[8], (std::pair<Tok, std::string>{Tok::Int, "0"}));
  EXPECT_EQ(got[9].first, Tok::DotDot);
  EXPECT_EQ(got[10], (std::pair<Tok, std::string>{Tok::Int, "10"}));
  EXPECT_FALSE(d.has_errors());
}

TEST(Lexer, StringsKeepTheirContentsAndRange) {
  Diagnostics d;
  auto toks = tokenize("label \"goal\" = x;", d);
  ASSERT_EQ(toks[1].kind, Tok::String);
  EXPECT_EQ(toks[1].text, "goal");
  EXPECT_EQ(toks[1].range.begin, 6u);
  EXPECT_EQ(toks[1].range.end, 12u);
}

TEST(Lexer, CommentsAreSkipped) {
  EXPECT_EQ(kinds("x // y z\n/* a\n b */ w"),
            (std::vector<Tok>{Tok::Ident, Tok::Ident, Tok::End}));
}

TEST(Lexer, UnterminatedStringAndCommentAreLocatedErrors) {
  SourceFile f{"p", "x = \"abc\ny"};
  Diagnostics d;
  tokenize(f.text, d);
  EXPECT_EQ(d.render_all(f), "p:1:5: error: unterminated string\nx = \"abc\n    ^~~~\n");
  SourceFile g{"p", "x /* never closed"};
  Diagnostics d2;
  tokenize(g.text, d2);
  EXPECT_EQ(d2.render_all(g), "p:1:3: error: unterminated comment\nx /* never closed\n  ^~\n");
}

TEST(Lexer, GarbageBytesBecomeOneErrorPerRun) {
  SourceFile f{"p", std::string("x \x01\x02\x03 y @ z")};
  Diagnostics d;
  auto toks = tokenize(f.text, d);
  ASSERT_EQ(d.all().size(), 2u);
  EXPECT_EQ(d.render_all(f),
            "p:1:3: error: unexpected non-printable byte in input\nx ??? y @ z\n  ^~~\n"
            "p:1:9: error: unexpected character '@'\nx ??? y @ z\n        ^\n");
  EXPECT_EQ(toks.back().kind, Tok::End);
}

TEST(Lexer, HighBytesAreNotPrintable) {
  Diagnostics d;
  tokenize("x \xff\xfe y", d);
  ASSERT_EQ(d.all().size(), 1u);
  EXPECT_EQ(d.all()[0].message, "unexpected non-printable byte in input");
}

TEST(Lexer, EmptyInputIsJustEnd) {
  EXPECT_EQ(kinds(""), (std::vector<Tok>{Tok::End}));
  EXPECT_EQ(kinds("  \n\t // only a comment"), (std::vector<Tok>{Tok::End}));
}

}  // namespace
}  // namespace recur::lang
