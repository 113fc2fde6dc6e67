// Properties end to end through load_model / check_properties, with exact expected values.
#include "recur/logic/session.h"

#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "support/recur_test.h"

namespace recur::logic {
namespace {

using recur::test::value_of;

// A fair die from coin flips (Knuth-Yao): P(F s=7 & d=k) = 1/6; E[flips] = 11/3.
const char* kDie =
    "dtmc\n"
    "module die\n"
    "  s : [0..7] init 0;\n  d : [0..6] init 0;\n"
    "  [] s=0 -> 0.5 : (s'=1) + 0.5 : (s'=2);\n"
    "  [] s=1 -> 0.5 : (s'=3) + 0.5 : (s'=4);\n"
    "  [] s=2 -> 0.5 : (s'=5) + 0.5 : (s'=6);\n"
    "  [] s=3 -> 0.5 : (s'=1) + 0.5 : (s'=7) & (d'=1);\n"
    "  [] s=4 -> 0.5 : (s'=7) & (d'=2) + 0.5 : (s'=7) & (d'=3);\n"
    "  [] s=5 -> 0.5 : (s'=7) & (d'=4) + 0.5 : (s'=7) & (d'=5);\n"
    "  [] s=6 -> 0.5 : (s'=2) + 0.5 : (s'=7) & (d'=6);\n"
    "  [] s=7 -> (s'=7);\n"
    "endmodule\n"
    "label \"done\" = s=7;\n"
    "rewards \"coin_flips\"\n  [] s<7 : 1;\nendrewards\n";

std::vector<PropertyResult> check(const std::string& model, const std::string& props,
                                  const std::string& consts = "") {
  EngineOptions o;
  auto lm = load_model(SourceFile{"m.prism", model}, consts, o);
  return check_properties(lm, SourceFile{"p.props", props}, o);
}

double num(const PropertyResult& r) { return std::get<double>(r.value); }

std::string error_of(const std::string& model, const std::string& props) {
  try {
    check(model, props);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Session, DieProbabilitiesAndRewards) {
  auto rs = check(kDie, "P=? [ F s=7 & d=1 ]\nP=? [ F \"done\" ]\nR{\"coin_flips\"}=? [ F \"done\" ]\n"
                        "P=? [ F<=3 \"done\" ]\nP=? [ X s=1 ]\n");
  ASSERT_EQ(rs.size(), 5u);
  EXPECT_NEAR(num(rs[0]), value_of("1/6"), 1e-6);
  EXPECT_NEAR(num(rs[1]), 1.0, 1e-9);
  EXPECT_NEAR(num(rs[2]), value_of("11/3"), 1e-5);
  EXPECT_NEAR(num(rs[3]), value_of("3/4"), 1e-12);
  EXPECT_DOUBLE_EQ(num(rs[4]), 0.5);
}

// Regression: check_properties ignored the --const values given to load_model, so an
// undefined constant of the properties file could not be set through the API.
TEST(Session, ConstantsInPropertiesAndOverrides) {
  auto rs = check(kDie, "const int k = 2;\nconst int j;\nP=? [ F d=k ]\nP=? [ F d=j ]\n", "j=6");
  EXPECT_NEAR(num(rs[0]), value_of("1/6"), 1e-6);
  EXPECT_NEAR(num(rs[1]), value_of("1/6"), 1e-6);
}

TEST(Session, PropertyReferencesAndNames) {
  auto rs = check(kDie, "\"one\": P=? [ F d=1 ]\n1 - \"one\"\n");
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[0].name, "one");
  EXPECT_EQ(rs[0].text, "P=? [ F d=1 ]");
  EXPECT_NEAR(num(rs[1]), value_of("5/6"), 1e-6);
}

TEST(Session, LabelsFromThePropertiesFile) {
  auto rs = check(kDie, "label \"high\" = d>=5;\nP=? [ F \"high\" ]\n");
  EXPECT_NEAR(num(rs[0]), value_of("1/3"), 1e-6);
}

TEST(Session, Filters) {
  auto rs = check(kDie, "filter(max, P=? [ F d=6 ], s=2)\nfilter(forall, P>=0.5 [ F d=6 ], s=6)\n"
                        "filter(count, s=7)\nfilter(sum, d, s=7)\nfilter(min, P=? [ F d=6 ])\n");
  EXPECT_NEAR(num(rs[0]), value_of("1/3"), 1e-6);  // from s=2: 1/4 + P/4
  EXPECT_EQ(std::get<bool>(rs[1].value), true);
  EXPECT_DOUBLE_EQ(num(rs[2]), 6);  // (s=7, d=1..6)
  EXPECT_DOUBLE_EQ(num(rs[3]), 21);
  EXPECT_DOUBLE_EQ(num(rs[4]), 0);
}

TEST(Session, QualitativeProbabilities) {
  auto rs = check(kDie, "P>=1 [ F \"done\" ]\nP>0 [ F d=3 ]\nP>0 [ X d=3 ]\nP<1 [ F d=3 ]\n");
  EXPECT_TRUE(std::get<bool>(rs[0].value));
  EXPECT_TRUE(std::get<bool>(rs[1].value));
  EXPECT_FALSE(std::get<bool>(rs[2].value));
  EXPECT_TRUE(std::get<bool>(rs[3].value));
}

TEST(Session, MdpMinMax) {
  const char* mdp = "mdp\nmodule M\n  x : [0..2];\n  [a] x=0 -> 0.5:(x'=1) + 0.5:(x'=2);\n"
                    "  [b] x=0 -> (x'=2);\n  [] x>0 -> true;\nendmodule\n";
  auto rs = check(mdp, "Pmax=? [ F x=1 ]\nPmin=? [ F x=1 ]\nP>=0.5 [ F x=2 ]\nP>0 [ F x=1 ]\n");
  EXPECT_DOUBLE_EQ(num(rs[0]), 0.5);
  EXPECT_DOUBLE_EQ(num(rs[1]), 0);
  EXPECT_TRUE(std::get<bool>(rs[2].value));   // for all strategies
  EXPECT_FALSE(std::get<bool>(rs[3].value));  // not for all strategies
}

TEST(Session, MultipleInitialStatesDefaults) {
  // PRISM: a numerical result over several initial states is their range; a Boolean one
  // holds iff it holds in every initial state.
  const char* m = "dtmc\nmodule M\n  x : [0..2];\n  [] x=0 -> 0.5:(x'=1) + 0.5:(x'=2);\n  [] x>0 -> true;\nendmodule\n"
                  "init x>0 endinit\n";
  auto rs = check(m, "P=? [ F x=2 ]\nx=2\nx>0\n");
  const auto& b = std::get<Bounds>(rs[0].value);
  EXPECT_EQ(b.lower, 0);
  EXPECT_EQ(b.upper, 1);
  EXPECT_FALSE(std::get<bool>(rs[1].value));
  EXPECT_TRUE(std::get<bool>(rs[2].value));
}

TEST(Session, IntegerExpressionResult) {
  auto rs = check(kDie, "filter(count, true)\n2+3\n");
  EXPECT_DOUBLE_EQ(num(rs[1]), 5);
  EXPECT_TRUE(rs[1].is_int);
}

TEST(Session, ErrorsAreLocatedInThePropertiesFile) {
  EXPECT_EQ(error_of(kDie, "P=? [ F \"don\" ]\n"),
            "p.props:1:9: error: unknown label \"don\" (did you mean \"done\"?)\n"
            "P=? [ F \"don\" ]\n"
            "        ^~~~~\n");
  EXPECT_EQ(error_of(kDie, "P=? [ F q=1 ]\n"),
            "p.props:1:9: error: unknown identifier 'q' (did you mean \"d\"?)\nP=? [ F q=1 ]\n        ^\n");
  EXPECT_EQ(error_of(kDie, "const int u;\nP=? [ F d=u ]\n"),
            "p.props:2:11: error: constant 'u' is undefined (give its value with --const u=...)\n"
            "P=? [ F d=u ]\n"
            "          ^\n");
  EXPECT_EQ(error_of(kDie, "label \"done\" = true;\n"),
            "p.props:1:1: error: duplicate label \"done\"\nlabel \"done\" = true;\n^~~~~~~~~~~~~~~~~~~~\n");
  EXPECT_EQ(error_of(kDie, "const int s = 1;\n"),
            "p.props:1:1: error: constant 's' is already defined in the model\nconst int s = 1;\n^~~~~~~~~~~~~~~~\n");
}

TEST(Session, ModelErrorsThrowInputWithEveryDiagnostic) {
  try {
    load_model(SourceFile{"bad.prism", "dtmc\nmodule M\n  x : [0..1];\n  [] y=1 -> (x'=z);\nendmodule\n"}, "",
               EngineOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(std::string(e.what()),
              "bad.prism:4:6: error: unknown identifier 'y' (did you mean \"x\"?)\n"
              "  [] y=1 -> (x'=z);\n"
              "     ^\n"
              "bad.prism:4:17: error: unknown identifier 'z' (did you mean \"x\"?)\n"
              "  [] y=1 -> (x'=z);\n"
              "                ^\n");
  }
}

TEST(Session, BadConstantsText) {
  EXPECT_THROW(parse_constants("a=1,b"), Error);
  EXPECT_EQ(parse_constants("a=1,b=x").at("b"), "x");
}

}  // namespace
}  // namespace recur::logic

namespace recur::logic {
namespace {

// PRISM rejects a probability bound outside [0,1] ("Invalid probability bound").
TEST(Session, ProbabilityBoundOutsideZeroOneIsAnError) {
  EXPECT_NE(error_of(kDie, "P>=1.5 [ F \"done\" ]\n"), "no error");
  EXPECT_NE(error_of(kDie, "P<-0.1 [ F \"done\" ]\n"), "no error");
}

}  // namespace
}  // namespace recur::logic

namespace recur::logic {
namespace {

// A step event of probability p = 1e-13 costing p per step until it happens: by hand the
// expected cost is p * (1/p) = 1 exactly (in rationals: p = 1/10^13). Interval iteration in
// doubles would need ~1/p sweeps, so its certified bounds stay around 1 and straddle 0.99.
const char* kRare =
    "dtmc\n"
    "const double p = 1e-13;\n"
    "module wait\n  done : bool init false;\n"
    "  [] !done -> p : (done'=true) + 1-p : true;\n"
    "  [] done -> true;\nendmodule\n"
    "rewards \"cost\"\n  !done : p;\nendrewards\n";

TEST(Session, UndecidableThresholdIsCheckedAgainExactly) {
  auto rs = check(kRare, "R>=0.99 [ F done ]\nR<1 [ F done ]\nR<=1 [ F done ]\nP>=0.5 [ F done ]\n");
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_EQ(std::get<bool>(rs[0].value), true);
  EXPECT_EQ(std::get<bool>(rs[1].value), false);  // exactly 1, not below it
  EXPECT_EQ(std::get<bool>(rs[2].value), true);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(rs[i].exact_retry) << i;
    ASSERT_FALSE(rs[i].warnings.empty()) << i;
    EXPECT_NE(rs[i].warnings.front().find("checked again in exact rational arithmetic"),
              std::string::npos)
        << rs[i].warnings.front();
  }
  // Decided in doubles (P = 1 by graph analysis): no retry.
  EXPECT_EQ(std::get<bool>(rs[3].value), true);
  EXPECT_FALSE(rs[3].exact_retry);
  EXPECT_TRUE(rs[3].warnings.empty());
}

TEST(Session, UndecidableThresholdWithoutExactModeStaysUnsupported) {
  // Co-safe LTL inside R has no exact mode: exit 3, naming both reasons.
  EngineOptions o;
  auto lm = load_model(SourceFile{"m.prism", kRare}, "", o);
  PropertyList list =
      parse_property_list(lm, SourceFile{"p.props", "R>=0.99 [ F (X done) ]\n"}, "");
  try {
    check_one(lm, list, 0, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Unsupported);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("deciding >= 0.99: the certified bounds"), std::string::npos) << msg;
    EXPECT_NE(msg.find("exact arithmetic cannot check this property either"), std::string::npos)
        << msg;
  }
  // The checker itself (no retry) throws the UndecidedThreshold that check_one catches.
  PropertyList plain = parse_property_list(lm, SourceFile{"p.props", "R>=0.99 [ F done ]\n"}, "");
  EXPECT_THROW(check_property(lm.model, *lm.program, plain.context, plain.properties[0].expr, o),
               UndecidedThreshold);
}

}  // namespace
}  // namespace recur::logic
