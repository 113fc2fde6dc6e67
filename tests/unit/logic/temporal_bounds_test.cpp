// Step-bounded W, R and CTL operators and PRISM's validity rules for bounds and rewards, on a
// three-state chain whose values are computed by hand below.
#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "recur/logic/session.h"

namespace recur::logic {
namespace {

// x=0 -> 0 or 1 (1/2 each); x=1 -> 0 or 2 (1/2 each); x=2 absorbing.
const char* kChain =
    "dtmc\n"
    "module M\n"
    "  x : [0..2] init 0;\n"
    "  [a] x=0 -> 0.5:(x'=0) + 0.5:(x'=1);\n"
    "  [a] x=1 -> 0.5:(x'=0) + 0.5:(x'=2);\n"
    "  [] x=2 -> true;\n"
    "endmodule\n"
    "rewards \"neg\"\n  x=1 : -1;\nendrewards\n"
    "rewards \"pos\"\n  [a] true : 1;\nendrewards\n";

// The same chain with a second choice in x=0 that jumps to 2.
const char* kMdp =
    "mdp\n"
    "module M\n"
    "  x : [0..2] init 0;\n"
    "  [a] x=0 -> 0.5:(x'=0) + 0.5:(x'=1);\n"
    "  [b] x=0 -> (x'=2);\n"
    "  [a] x=1 -> 0.5:(x'=0) + 0.5:(x'=2);\n"
    "  [] x=2 -> true;\n"
    "endmodule\n";

std::vector<PropertyResult> check(const std::string& model, const std::string& props) {
  EngineOptions o;
  auto lm = load_model(SourceFile{"m.prism", model}, "", o);
  return check_properties(lm, SourceFile{"p.props", props}, o);
}

double num(const PropertyResult& r) { return std::get<double>(r.value); }

std::string error_of(const std::string& model, const std::string& props,
                     ErrorKind want = ErrorKind::Input) {
  try {
    check(model, props);
  } catch (const Error& e) {
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(want)) << e.what();
    return e.what();
  }
  return "no error";
}

TEST(TemporalBounds, BoundedWeakUntil) {
  // x=0 W<=2 x=2 = !(x=0 U<=2 x=1): from 0, x=1 is entered within 2 steps with 1/2 + 1/4.
  auto rs = check(kChain,
                  "P=? [ x=0 W<=2 x=2 ]\n"
                  "P=? [ x=0 W<3 x=2 ]\n"     // the same bound, strict
                  "P=? [ x=0 W<=0 x=2 ]\n");  // only step 0 matters: x=0 holds
  EXPECT_DOUBLE_EQ(num(rs[0]), 0.25);
  EXPECT_DOUBLE_EQ(num(rs[1]), 0.25);
  EXPECT_DOUBLE_EQ(num(rs[2]), 1.0);
}

TEST(TemporalBounds, BoundedRelease) {
  // From x=1: x=0 R<=k x<2 = !(x!=0 U<=k x=2); the until holds iff the first step goes to 2.
  auto rs = check(kChain,
                  "filter(state, P=? [ x=0 R<=2 x<2 ], x=1)\n"
                  "filter(state, P=? [ x=0 R>=1 x<2 ], x=1)\n"
                  "filter(state, P=? [ x=0 R[1,2] x<2 ], x=1)\n"
                  "filter(state, P=? [ x=0 R=1 x<2 ], x=1)\n"
                  "P=? [ x=0 R<=5 x<2 ]\n");  // x=0 releases at once
  EXPECT_DOUBLE_EQ(num(rs[0]), 0.5);
  EXPECT_DOUBLE_EQ(num(rs[1]), 0.5);
  EXPECT_DOUBLE_EQ(num(rs[2]), 0.5);
  EXPECT_DOUBLE_EQ(num(rs[3]), 0.5);
  EXPECT_DOUBLE_EQ(num(rs[4]), 1.0);
}

TEST(TemporalBounds, BoundedWeakUntilOnAnMdp) {
  // Pmax avoids x=1 by staying in 0 and then jumping to 2 (b); Pmin takes a: 1/4 as above.
  auto rs = check(kMdp, "Pmax=? [ x=0 W<=2 x=2 ]\nPmin=? [ x=0 W<=2 x=2 ]\n");
  EXPECT_DOUBLE_EQ(num(rs[0]), 1.0);
  EXPECT_DOUBLE_EQ(num(rs[1]), 0.25);
}

double count(const PropertyResult& r) { return std::get<double>(r.value); }

TEST(TemporalBounds, BoundedCtlOnAChain) {
  auto rs = check(kChain,
                  "filter(count, E [ F<=1 x=2 ])\n"       // {1, 2}
                  "filter(count, E [ F<=2 x=2 ])\n"       // {0, 1, 2}
                  "filter(count, A [ F<=5 x=2 ])\n"       // {2}: 0 and 1 can loop back to 0
                  "filter(count, E [ G<=3 x<2 ])\n"       // {0, 1}: stay in 0
                  "filter(count, A [ G<=1 x<2 ])\n"       // {0}: 1 may step to 2
                  "filter(count, E [ F[2,2] x=1 ])\n"     // {0, 1}: 0,0,1 and 1,0,1
                  "filter(count, E [ x=0 W<=1 x=2 ])\n"   // {0, 2}
                  "filter(count, A [ x<2 U>=1 x=2 ])\n"   // {}: step 0 needs x<2, and 0, 1 can loop
                  "filter(count, A [ x<=2 U>=1 x=2 ])\n"  // {2}: 2 is absorbing
                  "filter(count, E [ x=0 R[1,1] x<2 ])\n");  // {0, 1}: x<2 at 0 and 1 (or x=0 at 0)
  std::vector<double> want = {2, 3, 1, 2, 1, 2, 2, 0, 1, 2};
  ASSERT_EQ(rs.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(count(rs[i]), want[i]) << rs[i].text;
}

TEST(TemporalBounds, BoundedCtlOnAnMdp) {
  // E may take b from 0 (2 in one step); A must cover a as well.
  auto rs = check(kMdp, "E [ F<=1 x=2 ]\nA [ F<=1 x=2 ]\nA [ G<=1 x!=1 ]\nE [ G<=1 x!=1 ]\n");
  EXPECT_TRUE(std::get<bool>(rs[0].value));
  EXPECT_FALSE(std::get<bool>(rs[1].value));
  EXPECT_FALSE(std::get<bool>(rs[2].value));
  EXPECT_TRUE(std::get<bool>(rs[3].value));
}

TEST(TemporalBounds, PrismValidityRules) {
  EXPECT_NE(
      error_of(kChain, "P=? [ F[2,1] x=2 ]").find("p.props:1:7: error: empty time bound [2,1]"),
      std::string::npos);
  EXPECT_NE(error_of(kChain, "P=? [ G[1,0] x<2 ]").find("empty time bound [1,0]"),
            std::string::npos);
  EXPECT_NE(error_of(kChain, "E [ F[4,3] x=2 ]").find("empty time bound [4,3]"), std::string::npos);
  EXPECT_NE(
      error_of(kChain, "P=? [ X<=2 x=1 ]").find("bounds cannot be attached to the X operator"),
      std::string::npos);
  EXPECT_NE(
      error_of(kChain, "P=? [ x=0 W>=1 x=2 ]").find("weak until operator (W) with a lower bound"),
      std::string::npos);
  EXPECT_NE(
      error_of(kChain, "const int k = -1;\nR{\"pos\"}=? [ C<=k ]").find("invalid time bound -1"),
      std::string::npos);
  EXPECT_NE(error_of(kChain, "const int k = -1;\nP=? [ F<=k x=2 ]")
                .find("time bound must not be negative"),
            std::string::npos);
}

TEST(TemporalBounds, NegativeRewardsAreRefusedByEveryROperator) {
  for (const char* p : {"R{\"neg\"}=? [ F x=2 ]", "R{\"neg\"}=? [ C<=3 ]", "R{\"neg\"}=? [ I=1 ]",
                        "R{\"neg\"}=? [ C ]", "R{\"neg\"}=? [ S ]"}) {
    std::string e = error_of(kChain, p);
    EXPECT_NE(e.find("negative state reward -1 in state (x=1) of reward structure \"neg\""),
              std::string::npos)
        << p << ": " << e;
  }
  // A structure without negative rewards is fine: C<=2 from 0 collects one reward per step.
  EXPECT_DOUBLE_EQ(num(check(kChain, "R{\"pos\"}=? [ C<=2 ]")[0]), 2.0);
}

}  // namespace
}  // namespace recur::logic
