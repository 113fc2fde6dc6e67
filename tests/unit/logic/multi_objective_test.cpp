// multi(...) end to end on small MDPs whose frontiers are solved by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "recur/base/error.h"
#include "recur/logic/session.h"

namespace recur::logic {
namespace {

// From x=0, choice a reaches A (x=3) with 0.6 and B (x=2) with 0.4; choice b reaches B surely.
// Mixing a with weight t gives (P[F A], P[F B]) = (0.6 t, 1 - 0.6 t): the frontier is the
// segment from (0, 1) to (0.6, 0.4), on the line P[F A] + P[F B] = 1. Reward "ra" is 1 on a.
const char* kSplit =
    "mdp\n"
    "module M\n"
    "  x : [0..3] init 0;\n"
    "  [] x=0 -> (x'=1);\n"
    "  [a] x=1 -> 0.4 : (x'=2) + 0.6 : (x'=3);\n"
    "  [b] x=1 -> (x'=2);\n"
    "  [] x>=2 -> true;\n"
    "endmodule\n"
    "label \"A\" = x=3;\n"
    "label \"B\" = x=2;\n"
    "rewards \"ra\"\n  [a] true : 1;\nendrewards\n"
    "rewards \"steps\"\n  x<2 : 1;\nendrewards\n";

std::vector<PropertyResult> check(const std::string& model, const std::string& props) {
  EngineOptions o;
  auto lm = load_model(SourceFile{"m.prism", model}, "", o);
  return check_properties(lm, SourceFile{"p.props", props}, o);
}

PropertyResult one(const std::string& props) {
  auto rs = check(kSplit, props);
  EXPECT_EQ(rs.size(), 1u);
  return rs.front();
}

bool truth(const std::string& props) { return std::get<bool>(one(props).value); }
double num(const std::string& props) { return std::get<double>(one(props).value); }

std::string error_of(const std::string& props) {
  try {
    check(kSplit, props);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(MultiObjective, AchievabilityOnEitherSideOfTheFrontier) {
  EXPECT_TRUE(truth("multi(P>=0.3 [ F \"A\" ], P>=0.6 [ F \"B\" ])"));    // 0.9 < 1
  EXPECT_FALSE(truth("multi(P>=0.3 [ F \"A\" ], P>=0.75 [ F \"B\" ])"));  // 1.05 > 1
  EXPECT_FALSE(truth("multi(P>=0.7 [ F \"A\" ], P>=0 [ F \"B\" ])"));     // A is at most 0.6
  // On the frontier (0.3 + 0.7 = 1): decided by the exact check of the LP basis.
  EXPECT_TRUE(truth("multi(P>=0.3 [ F \"A\" ], P>=0.7 [ F \"B\" ])"));
  EXPECT_FALSE(truth("multi(P>=0.3 [ F \"A\" ], P>=0.7000001 [ F \"B\" ])"));
  EXPECT_FALSE(truth("multi(P>=0.1 [ F \"A\" ], P>=0.95 [ F \"B\" ])"));  // t >= 1/6: B <= 0.9
  // Upper bounds: P[F B] is at least 0.4 under every strategy.
  EXPECT_TRUE(truth("multi(P<=0.5 [ F \"B\" ], P>=0.4 [ F \"A\" ])"));
  EXPECT_FALSE(truth("multi(P<=0.3 [ F \"B\" ])"));
  EXPECT_TRUE(truth("multi(P<=0.1 [ F \"A\" ], P>=0.95 [ F \"B\" ])"));
}

TEST(MultiObjective, NumericalQueries) {
  EXPECT_NEAR(num("multi(Pmax=? [ F \"A\" ], P>=0.75 [ F \"B\" ])"), 0.25, 1e-9);
  EXPECT_NEAR(num("multi(Pmin=? [ F \"B\" ], P>=0.3 [ F \"A\" ])"), 0.4, 1e-9);
  // Reward 1 per use of a: Rmax subject to P[F B] >= 0.7 is t = 0.5.
  EXPECT_NEAR(num("multi(R{\"ra\"}max=? [ C ], P>=0.7 [ F \"B\" ])"), 0.5, 1e-9);
  EXPECT_NEAR(num("multi(R{\"steps\"}min=? [ C ], P>=0.3 [ F \"A\" ])"), 2.0, 1e-9);
  // Step-bounded: one step is taken before x=1, so C<=1 sees no a.
  EXPECT_NEAR(num("multi(R{\"ra\"}max=? [ C<=1 ], P>=0 [ F \"B\" ])"), 0.0, 1e-12);
  EXPECT_NEAR(num("multi(R{\"ra\"}max=? [ C<=2 ], P>=0.7 [ F \"B\" ])"), 0.5, 1e-9);
  // Bounds that cannot be met give NaN, as in PRISM.
  EXPECT_TRUE(
      std::isnan(num("multi(Pmax=? [ F \"A\" ], P>=0.75 [ F \"B\" ], P>=0.5 [ F \"A\" ])")));
  // A small LP's final basis is checked exactly: the value is then certified.
  PropertyResult r = one("multi(Pmax=? [ F \"A\" ], P>=0.75 [ F \"B\" ])");
  EXPECT_FALSE(r.unverified);
  ASSERT_TRUE(r.enclosure);
  EXPECT_DOUBLE_EQ(r.enclosure->lower, 0.25);
  EXPECT_DOUBLE_EQ(std::get<double>(r.value), 0.25);
}

// A chain of 400 states with a choice at its start: the LP is too large for the exact check,
// so the floating-point answer is reported without a guaranteed error bound.
TEST(MultiObjective, LargeLpIsUnverified) {
  const char* chain =
      "mdp\nmodule M\n  x : [0..400] init 0;\n"
      "  [] x=0 -> 0.5 : (x'=1) + 0.5 : (x'=400);\n  [] x=0 -> (x'=1);\n"
      "  [] x>0 & x<399 -> (x'=x+1);\n  [] x>=399 -> true;\nendmodule\n";
  auto rs = check(chain, "multi(Pmax=? [ F x=399 ], P>=0.25 [ F x=400 ])\n");
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_NEAR(std::get<double>(rs[0].value), 0.75, 1e-9);  // t >= 1/2 on the split: 1 - t/2
  EXPECT_TRUE(rs[0].unverified);
  EXPECT_FALSE(rs[0].enclosure);
}

TEST(MultiObjective, LongRunObjectives) {
  // G !A holds exactly when B is reached; G F B likewise (B is absorbing).
  EXPECT_NEAR(num("multi(Pmax=? [ G !\"A\" ], P>=0.3 [ F \"A\" ])"), 0.7, 1e-9);
  EXPECT_NEAR(num("multi(Pmax=? [ G F \"B\" ], P>=0.3 [ F \"A\" ])"), 0.7, 1e-9);
  EXPECT_NEAR(num("multi(Pmax=? [ F<=1 \"B\" ], P>=0 [ F \"A\" ])"), 0.0, 1e-12);
  EXPECT_NEAR(num("multi(Pmax=? [ F<=2 \"B\" ], P>=0.6 [ F \"A\" ])"), 0.4, 1e-9);
}

TEST(MultiObjective, ParetoCurve) {
  PropertyResult r = one("multi(Pmax=? [ F \"A\" ], Pmax=? [ F \"B\" ])");
  ASSERT_EQ(r.pareto.size(), 2u);
  EXPECT_NEAR(r.pareto[0][0], 0.0, 1e-9);
  EXPECT_NEAR(r.pareto[0][1], 1.0, 1e-9);
  EXPECT_NEAR(r.pareto[1][0], 0.6, 1e-9);
  EXPECT_NEAR(r.pareto[1][1], 0.4, 1e-9);
  // Maximising A while minimising B: one point, (0.6, 0.4).
  PropertyResult m = one("multi(Pmax=? [ F \"A\" ], Pmin=? [ F \"B\" ])");
  ASSERT_EQ(m.pareto.size(), 1u);
  EXPECT_NEAR(m.pareto[0][0], 0.6, 1e-9);
  EXPECT_NEAR(m.pareto[0][1], 0.4, 1e-9);
}

TEST(MultiObjective, ErrorsAndUnsupported) {
  EXPECT_NE(error_of("multi(P>0.3 [ F \"A\" ], P>=0.6 [ F \"B\" ])").find("strict"),
            std::string::npos);
  EXPECT_NE(error_of("multi(Pmax=? [ F \"A\" ], Pmax=? [ F \"B\" ], Pmax=? [ G !\"A\" ])")
                .find("unsupported: multi(...) with more than two =? objectives"),
            std::string::npos);
  EXPECT_NE(error_of("multi(Pmax=? [ F \"A\" ], Pmax=? [ F \"B\" ], P>=0.1 [ F \"B\" ])")
                .find("unsupported: a Pareto curve"),
            std::string::npos);
  EXPECT_NE(error_of("multi(R{\"ra\"}max=? [ F \"B\" ], P>=0.1 [ F \"B\" ])")
                .find("unsupported: R[...] other than C"),
            std::string::npos);
  EXPECT_NE(error_of("multi(Pmin=? [ G F \"B\" ], P>=0.1 [ F \"A\" ])")
                .find("unsupported: an upper bound or minimum on P[G F"),
            std::string::npos);
  EXPECT_NE(error_of("1 + multi(Pmax=? [ F \"A\" ])")
                .find("unsupported: multi(...) inside another expression"),
            std::string::npos);
}

}  // namespace
}  // namespace recur::logic
