#include "recur/scenario/generate.h"

#include <gtest/gtest.h>

#include <sstream>

#include "support/recur_test.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

using test::example;
using test::slurp;

// The text without comments, blank lines and trailing spaces: what PRISM reads.
std::string code_of(const std::string& text) {
  std::istringstream in(text);
  std::string l, out;
  while (std::getline(in, l)) {
    auto c = l.find("//");
    if (c != std::string::npos) l = l.substr(0, c);
    while (!l.empty() && (l.back() == ' ' || l.back() == '\r')) l.pop_back();
    if (!l.empty()) out += l + "\n";
  }
  return out;
}

TEST(Generate, OneRobotMatchesCaseStudyUpToComments) {
  RECUR_NEEDS_SHARED("case-study/reduced_cr3_frtrans.prism");
  // reduced.yaml charges at rate 4 (the least with a recurrent schedule); the case study's
  // model charges at rate 3.
  std::string text = slurp(recur::test::source_path("examples/reduced.yaml"));
  text.replace(text.find("charge: 4"), 9, "charge: 3");
  Scenario s = test::from_text(text);
  std::string ours = code_of(generate_m(s).prism);
  std::string theirs =
      code_of(slurp(recur::test::shared_path("case-study/reduced_cr3_frtrans.prism")));
  ASSERT_FALSE(theirs.empty());
  EXPECT_EQ(ours, theirs);
}

TEST(Generate, SynthesisQuery) {
  EXPECT_NE(generate_m(example("reduced")).props.find("R{\"combined\"}min=? [ F t=T ]"),
            std::string::npos);
}

// a_lot beyond the int range is written as a double; the scenario fuzzer found that the
// integer test cast 1e300 to int64 first (undefined behaviour).
TEST(Generate, ALotBeyondIntIsDouble) {
  Scenario s = example("reduced");
  s.synthesis.a_lot = 1e300;
  EXPECT_NE(generate_m(s).prism.find("const double a_lot = "), std::string::npos);
  s.synthesis.a_lot = 4294967296.0;
  EXPECT_NE(generate_m(s).prism.find("const double a_lot = "), std::string::npos);
  s.synthesis.a_lot = 1e7;
  EXPECT_NE(generate_m(s).prism.find("const int a_lot = 10000000;"), std::string::npos);
}

TEST(Generate, ActionNamesRoundTrip) {
  Scenario s = example("school-two-robots");
  EXPECT_EQ(action_name({0, 6}), "at0_6");
  auto t = parse_action(s, "at0_6");
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, (std::vector<PlaceId>{0, 6}));
  EXPECT_FALSE(parse_action(s, "at0"));
  EXPECT_FALSE(parse_action(s, "at0_7"));
  EXPECT_FALSE(parse_action(s, "fin"));
}

TEST(Generate, TwoRobotsNeverSwapOrShare) {
  std::string m = generate_m(example("school-two-robots")).prism;
  // B1 to R1 while B2 to C1: from (C1, R1) that would be a swap through the door C1-R1.
  EXPECT_NE(m.find("[at1_0] (x1=0|x1=1|x1=2|x1=3|x1=4|x1=6) & (x2=0|x2=1) & !(x1=0 & x2=1) ->"),
            std::string::npos);
  EXPECT_EQ(m.find("[at1_1]"), std::string::npos);
}

}  // namespace
}  // namespace recur::scenario
