// Parser tests: inline PRISM text, the full diagnostic text with the caret line asserted
// (ninja's manifest_parser_test habit).
#include "recur/lang/parser.h"

#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace recur::lang {
namespace {

using test::parse_errors;

ast::Program parse_ok(const std::string& text) {
  SourceFile f{"m.prism", text};
  auto r = parse_program(f);
  EXPECT_TRUE(r.value) << r.diags.render_all(f);
  return r.value ? *r.value : ast::Program{};
}

TEST(Parser, SmallModelHasEveryPart) {
  auto p = parse_ok(
      "dtmc\n"
      "const int N = 2;\n"
      "const double q;\n"
      "formula f = x + 1;\n"
      "label \"goal\" = x = N;\n"
      "global g : bool init false;\n"
      "module M\n"
      "  x : [0..N] init 0;\n"
      "  [go] x < N -> q : (x'=x+1) & (g'=g) + 1-q : true;\n"
      "  [] x = N -> true;\n"
      "endmodule\n"
      "module M2 = M [x=y, go=stop] endmodule\n"
      "rewards \"r\"\n"
      "  x > 0 : x;\n"
      "  [go] true : 2.5;\n"
      "endrewards\n"
      "init x = 0 endinit\n");
  EXPECT_EQ(p.type, ast::ModelType::Dtmc);
  ASSERT_EQ(p.constants.size(), 2u);
  EXPECT_EQ(p.constants[0].type, ast::Type::Int);
  EXPECT_TRUE(p.constants[0].value);
  EXPECT_EQ(p.constants[1].type, ast::Type::Double);
  EXPECT_FALSE(p.constants[1].value);
  ASSERT_EQ(p.formulas.size(), 1u);
  ASSERT_EQ(p.labels.size(), 1u);
  EXPECT_EQ(p.labels[0].name, "goal");
  ASSERT_EQ(p.globals.size(), 1u);
  EXPECT_EQ(p.globals[0].type, ast::Type::Bool);
  ASSERT_EQ(p.modules.size(), 2u);
  const auto& m = p.modules[0];
  ASSERT_EQ(m.commands.size(), 2u);
  EXPECT_EQ(m.commands[0].action, "go");
  ASSERT_EQ(m.commands[0].updates.size(), 2u);
  EXPECT_EQ(m.commands[0].updates[0].assignments.size(), 2u);
  EXPECT_TRUE(m.commands[0].updates[1].assignments.empty());
  EXPECT_EQ(p.modules[1].rename_of, "M");
  ASSERT_EQ(p.modules[1].renames.size(), 2u);
  EXPECT_EQ(p.modules[1].renames[1], (std::pair<std::string, std::string>{"go", "stop"}));
  ASSERT_EQ(p.rewards.size(), 1u);
  EXPECT_EQ(p.rewards[0].name, "r");
  ASSERT_EQ(p.rewards[0].items.size(), 2u);
  EXPECT_FALSE(p.rewards[0].items[0].transition);
  EXPECT_TRUE(p.rewards[0].items[1].transition);
  EXPECT_EQ(p.rewards[0].items[1].action, "go");
  EXPECT_TRUE(p.init);
}

TEST(Parser, ModelTypeSynonymsAndDefault) {
  EXPECT_EQ(parse_ok("probabilistic module M x:bool; endmodule").type, ast::ModelType::Dtmc);
  EXPECT_EQ(parse_ok("nondeterministic module M x:bool; endmodule").type, ast::ModelType::Mdp);
  EXPECT_EQ(parse_ok("module M x:bool; endmodule").type, ast::ModelType::Unspecified);
}

TEST(Parser, ObservablesBlockAndNamedObservable) {
  auto p = parse_ok("pomdp\nobservables a, b endobservables\nobservable \"o\" = a + b;\n"
                    "module M a : [0..1]; b : [0..1]; endmodule\n");
  EXPECT_EQ(p.type, ast::ModelType::Pomdp);
  ASSERT_EQ(p.observables.size(), 3u);
  EXPECT_EQ(p.observables[1].name, "b");
  EXPECT_FALSE(p.observables[1].value);
  EXPECT_EQ(p.observables[2].name, "o");
  EXPECT_TRUE(p.observables[2].value);
}

TEST(Parser, MissingSemicolonIsLocatedAtTheNextToken) {
  EXPECT_EQ(parse_errors("dtmc\nmodule M\n  x : [0..1] init 0\n  [] x=0 -> (x'=1);\nendmodule\n"),
            "m.prism:4:3: error: expected ';' after a variable declaration, found '['\n"
            "  [] x=0 -> (x'=1);\n"
            "  ^\n");
}

TEST(Parser, UnterminatedModule) {
  EXPECT_EQ(parse_errors("dtmc\nmodule M\n  x : bool;\n  [] x -> (x'=false);\n"),
            "m.prism:5:1: error: module 'M' is not closed: expected 'endmodule'\n"
            "\n"
            "^\n");
  EXPECT_EQ(parse_errors("module M\n  x : bool;\nmodule N\n  y : bool;\nendmodule\n"),
            "m.prism:3:1: error: module 'M' is not closed: expected 'endmodule' before 'module'\n"
            "module N\n"
            "^~~~~~\n");
}

TEST(Parser, SeveralErrorsInOneRun) {
  // The parser resynchronises at ';' inside a module and at declarations outside.
  EXPECT_EQ(parse_errors("dtmc\n"
                         "module M\n"
                         "  x : [0..2] init 0;\n"
                         "  [] x=0 & -> (x'=1);\n"
                         "  [] x=1 -> (x=2);\n"
                         "  [] x=2 -> (x'=0);\n"
                         "endmodule\n"
                         "const int = 3;\n"
                         "label goal = x=2;\n"),
            "m.prism:4:12: error: expected an expression, found '->'\n"
            "  [] x=0 & -> (x'=1);\n"
            "           ^~\n"
            "m.prism:5:18: error: expected ':' after an update probability, found ';'\n"
            "  [] x=1 -> (x=2);\n"
            "                 ^\n"
            "m.prism:8:11: error: expected a constant name, found '='\n"
            "const int = 3;\n"
            "          ^\n"
            "m.prism:9:7: error: expected string after 'label', found 'goal'\n"
            "label goal = x=2;\n"
            "      ^~~~\n");
}

TEST(Parser, ReservedWordAsVariable) {
  EXPECT_EQ(parse_errors("module M\n  init : bool;\nendmodule\n"),
            "m.prism:2:3: error: 'init' is a reserved word and cannot be used as a variable name\n"
            "  init : bool;\n"
            "  ^~~~\n");
}

TEST(Parser, UpdateProbabilityWithoutColon) {
  EXPECT_EQ(parse_errors("module M\n  x : bool;\n  [] true -> 0.5 (x'=true);\nendmodule\n"),
            "m.prism:3:18: error: expected ':' after an update probability, found '('\n"
            "  [] true -> 0.5 (x'=true);\n"
            "                 ^\n");
}

TEST(Parser, IntegerLiteralTooLarge) {
  EXPECT_EQ(parse_errors("const int N = 2147483648;\nmodule M x : bool; endmodule\n"),
            "m.prism:1:15: error: integer literal 2147483648 is too large (PRISM integers are "
            "32-bit)\n"
            "const int N = 2147483648;\n"
            "              ^~~~~~~~~~\n");
  EXPECT_EQ(parse_errors("const int N = 2147483647;\nmodule M x : bool; endmodule\n"), "");
}

TEST(Parser, GarbageAtTopLevel) {
  EXPECT_EQ(parse_errors("dtmc\n@@@\nmodule M x : bool; endmodule\n"),
            "m.prism:2:1: error: unexpected character '@'\n@@@\n^\n"
            "m.prism:2:2: error: unexpected character '@'\n@@@\n ^\n"
            "m.prism:2:3: error: unexpected character '@'\n@@@\n  ^\n"
            "m.prism:2:1: error: expected a declaration, found invalid input\n@@@\n^\n");
}

TEST(Parser, ModelTypeTwice) {
  EXPECT_EQ(parse_errors("dtmc\nmdp\nmodule M x : bool; endmodule\n"),
            "m.prism:2:1: error: the model type is given twice\nmdp\n^~~\n");
}

TEST(Parser, SecondInitBlock) {
  EXPECT_EQ(parse_errors("module M x : bool; endmodule\ninit x endinit\ninit !x endinit\n"),
            "m.prism:3:1: error: a second 'init ... endinit' block\ninit !x endinit\n^~~~\n");
}

TEST(Parser, UnclosedRewards) {
  EXPECT_EQ(parse_errors("module M x : bool; endmodule\nrewards\n  true : 1;\nmodule N y : bool; endmodule\n"),
            "m.prism:4:1: error: reward structure is not closed: expected 'endrewards'\n"
            "module N y : bool; endmodule\n"
            "^~~~~~\n");
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
  std::string deep = "module M x : bool; [] " + std::string(100000, '(') + "true" +
                     std::string(100000, ')') + " -> true; endmodule\n";
  std::string e = parse_errors(deep);
  EXPECT_NE(e.find("error: expression nested too deeply"), std::string::npos) << e.substr(0, 200);
  // A long flat chain builds a deep tree without deep recursion in the parser.
  std::string sum = "1";
  for (int k = 0; k < 20000; ++k) sum += "+1";
  e = parse_errors("const int N = " + sum + ";\nmodule M x : bool; endmodule\n");
  EXPECT_NE(e.find("m.prism:1:15: error: expression nested more than 1000 levels deep"),
            std::string::npos)
      << e.substr(0, 200);
  // Realistic nesting is fine.
  EXPECT_EQ(parse_errors("module M x : bool; [] " + std::string(500, '(') + "true" +
                         std::string(500, ')') + " -> true; endmodule\n"),
            "");
}

// ------------------------------------------------------------------ properties

ast::PropertiesFile props_ok(const std::string& text) {
  SourceFile f{"p.props", text};
  auto r = parse_properties(f);
  EXPECT_TRUE(r.value) << r.diags.render_all(f);
  return r.value ? *r.value : ast::PropertiesFile{};
}

std::string props_errors(const std::string& text) {
  SourceFile f{"p.props", text};
  return parse_properties(f).diags.render_all(f);
}

TEST(PropertiesParser, NamesConstantsLabelsAndNewlineSeparation) {
  auto pf = props_ok("const int K = 3;\nlabel \"l\" = x > 1;\n"
                     "\"reach\": P=? [ F x=K ]\n"
                     "Pmax=? [ x<2 U<=K x=2 ];\n"
                     "R{\"cost\"}min=? [ C<=5 ]\n"
                     "// RESULT: 1\n"
                     "filter(max, P=? [ X x=1 ], x=0)\n");
  ASSERT_EQ(pf.constants.size(), 1u);
  ASSERT_EQ(pf.labels.size(), 1u);
  ASSERT_EQ(pf.properties.size(), 4u);
  EXPECT_EQ(pf.properties[0].name, "reach");
  // The text is the formula alone; the name is kept apart (PRISM prints "reach": P=? [...]).
  EXPECT_EQ(pf.properties[0].text, "P=? [ F x=K ]");
  EXPECT_EQ(pf.properties[1].expr->kind, ast::ExprKind::Prob);
  EXPECT_EQ(pf.properties[1].expr->minmax, ast::MinMax::Max);
  EXPECT_EQ(pf.properties[1].expr->args[0]->kind, ast::ExprKind::Until);
  const auto& r = *pf.properties[2].expr;
  EXPECT_EQ(r.kind, ast::ExprKind::Reward);
  EXPECT_EQ(r.name, "cost");
  EXPECT_EQ(r.minmax, ast::MinMax::Min);
  EXPECT_EQ(r.args[0]->kind, ast::ExprKind::Cumul);
  EXPECT_EQ(pf.properties[3].expr->kind, ast::ExprKind::Filter);
  EXPECT_EQ(pf.properties[3].expr->name, "max");
}

TEST(PropertiesParser, TimeBounds) {
  auto pf = props_ok("P=? [ F<=3 a ]\nP=? [ F<3 a ]\nP=? [ G>=2 a ]\nP=? [ F[1,4] a ]\n"
                     "P=? [ F=2 a ]\nR=? [ I=4 ]\nP=? [ a U>N+1 b ]\n");
  ASSERT_EQ(pf.properties.size(), 7u);
  auto bound = [&](size_t i) { return pf.properties[i].expr->args[0]->time; };
  EXPECT_TRUE(bound(0).upper && !bound(0).upper_strict && !bound(0).lower);
  EXPECT_TRUE(bound(1).upper && bound(1).upper_strict);
  EXPECT_TRUE(bound(2).lower && !bound(2).upper);
  EXPECT_TRUE(bound(3).lower && bound(3).upper);
  EXPECT_TRUE(bound(4).lower && bound(4).lower == bound(4).upper);
  EXPECT_EQ(pf.properties[5].expr->args[0]->kind, ast::ExprKind::Inst);
  EXPECT_TRUE(bound(6).lower_strict);
  EXPECT_EQ(bound(6).lower->kind, ast::ExprKind::Binary);  // N+1, not N alone
}

TEST(PropertiesParser, RAfterANewLineStartsARewardProperty) {
  auto pf = props_ok("P=? [ a U b ]\nR=? [ F b ]\n");
  ASSERT_EQ(pf.properties.size(), 2u);
  EXPECT_EQ(pf.properties[1].expr->kind, ast::ExprKind::Reward);
  auto rel = props_ok("P=? [ a R b ]\n");
  EXPECT_EQ(rel.properties[0].expr->args[0]->kind, ast::ExprKind::Release);
}

TEST(PropertiesParser, OldStyleFilterInsideTheBrackets) {
  auto pf = props_ok("P=? [ F a {x=0}{max} ]\n");
  ASSERT_EQ(pf.properties.size(), 1u);
  EXPECT_EQ(pf.properties[0].expr->kind, ast::ExprKind::Filter);
  EXPECT_EQ(pf.properties[0].expr->name, "max");
}

TEST(PropertiesParser, ErrorsAreLocatedAndRecoverPerProperty) {
  EXPECT_EQ(props_errors("P=? [ F x=1\nP>= [ F x=2 ];\nP=? [ G x=3 ];\n"),
            "p.props:2:1: error: expected ']' to close 'P[ ... ]', found 'P'\n"
            "P>= [ F x=2 ];\n"
            "^\n");
  EXPECT_EQ(props_errors("P>=0.5 [ F x=1 ];\nP [ F x=2 ];\nS=? [ x=1 ];\n"),
            "p.props:2:3: error: expected '=?' or a bound (<, <=, >, >=) after 'P', found '['\n"
            "P [ F x=2 ];\n"
            "  ^\n");
  EXPECT_EQ(props_errors("P=? [ F x=1 ] P=? [ F x=2 ]\n"),
            "p.props:1:15: error: expected ';' or a new line after a property, found 'P'\n"
            "P=? [ F x=1 ] P=? [ F x=2 ]\n"
            "              ^\n");
}

TEST(PropertiesParser, MissingOperatorQuery) {
  EXPECT_EQ(props_errors("P [ F x=1 ]\n"),
            "p.props:1:3: error: expected '=?' or a bound (<, <=, >, >=) after 'P', found '['\n"
            "P [ F x=1 ]\n"
            "  ^\n");
  EXPECT_EQ(props_errors("P! [ F x=1 ]\n"),
            "p.props:1:1: error: unexpected keyword 'P' in an expression\nP! [ F x=1 ]\n^\n");
  EXPECT_EQ(props_errors("R{\"a\"} [ F x=1 ]\n"),
            "p.props:1:8: error: expected '=?' or a bound (<, <=, >, >=) after 'R', found '['\n"
            "R{\"a\"} [ F x=1 ]\n"
            "       ^\n");
}

TEST(ExpressionParser, TrailingInputIsAnError) {
  SourceFile f{"e", "x + 1 )"};
  auto r = parse_expression(f);
  EXPECT_FALSE(r.value);
  EXPECT_EQ(r.diags.render_all(f), "e:1:7: error: unexpected ')' after the expression\nx + 1 )\n      ^\n");
}

}  // namespace
}  // namespace recur::lang
