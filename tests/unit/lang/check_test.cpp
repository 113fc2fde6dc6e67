// The checking passes: names, formulas, renaming, constants (defined, overridden, undefined),
// variables and model-type rules, with full diagnostic text.
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace recur::lang {
namespace {

using test::checked;
using test::model_errors;

TEST(Check, UnknownIdentifierWithDidYouMean) {
  EXPECT_EQ(model_errors("dtmc\nmodule M\n  count : [0..3];\n  [] coutn < 3 -> (count'=count+1);\nendmodule\n"),
            "m.prism:4:6: error: unknown identifier 'coutn' (did you mean \"count\"?)\n"
            "  [] coutn < 3 -> (count'=count+1);\n"
            "     ^~~~~\n");
}

TEST(Check, UpdateOfUnknownVariable) {
  EXPECT_EQ(model_errors("dtmc\nmodule M\n  x : [0..3];\n  [] true -> (y'=1);\nendmodule\n"),
            "m.prism:4:14: error: update of unknown variable 'y' (did you mean \"x\"?)\n"
            "  [] true -> (y'=1);\n"
            "             ^~~~~~\n");
}

TEST(Check, SeveralCheckErrorsInOneRun) {
  EXPECT_EQ(model_errors("dtmc\n"
                         "module M\n"
                         "  x : [0..3];\n"
                         "  [] x > true -> (x'=1);\n"
                         "  [] x < 1 -> (x'=true);\n"
                         "  [] x = 1 -> 0.5 : (x'=2) + 0.5 : (x'=zz);\n"
                         "endmodule\n"),
            "m.prism:4:6: error: operator '>' needs numeric operands, found int and bool\n"
            "  [] x > true -> (x'=1);\n"
            "     ^~~~~~~~\n"
            "m.prism:5:19: error: the value assigned to 'x' must be int, found bool\n"
            "  [] x < 1 -> (x'=true);\n"
            "                  ^~~~\n"
            "m.prism:6:40: error: unknown identifier 'zz'\n"
            "  [] x = 1 -> 0.5 : (x'=2) + 0.5 : (x'=zz);\n"
            "                                       ^~\n");
}

TEST(Check, GuardMustBeBool) {
  EXPECT_EQ(model_errors("module M\n  x : [0..3];\n  [] x + 1 -> (x'=1);\nendmodule\n"),
            "m.prism:3:6: error: a guard must be bool, found int\n"
            "  [] x + 1 -> (x'=1);\n"
            "     ^~~~~\n");
}

TEST(Check, DuplicateNames) {
  EXPECT_EQ(model_errors("const int x = 1;\nmodule M\n  x : [0..3];\nendmodule\n"
                         "module M\n  y : bool;\nendmodule\n"),
            "m.prism:3:3: error: duplicate variable 'x' (already declared)\n"
            "  x : [0..3];\n"
            "  ^~~~~~~~~~~\n"
            "m.prism:5:1: error: duplicate module 'M'\n"
            "module M\n"
            "^~~~~~~~\n");
  EXPECT_EQ(model_errors("module M x : bool; endmodule\nlabel \"a\" = x;\nlabel \"a\" = !x;\n"
                         "rewards \"r\" true : 1; endrewards\nrewards \"r\" true : 2; endrewards\n"),
            "m.prism:3:1: error: duplicate label \"a\"\nlabel \"a\" = !x;\n^~~~~~~~~~~~~~~\n"
            "m.prism:5:1: error: duplicate reward structure \"r\"\n"
            "rewards \"r\" true : 2; endrewards\n"
            "^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n");
}

TEST(Check, ModuleWritesAnotherModulesVariable) {
  EXPECT_EQ(model_errors("module Left a : bool; endmodule\nmodule Right b : bool; [] true -> (a'=true); endmodule\n"),
            "m.prism:2:35: error: module 'Right' updates variable 'a' of module 'Left'\n"
            "module Right b : bool; [] true -> (a'=true); endmodule\n"
            "                                  ^~~~~~~~~\n");
}

TEST(Check, VariableRangesAndInitialValues) {
  EXPECT_EQ(model_errors("module M x : [3..1]; endmodule\n"),
            "m.prism:1:10: error: variable 'x' has an empty range [3..1]\n"
            "module M x : [3..1]; endmodule\n"
            "         ^~~~~~~~~~~\n");
  EXPECT_EQ(model_errors("module M x : [0..3] init 5; endmodule\n"),
            "m.prism:1:26: error: initial value 5 of variable 'x' is outside its range [0..3]\n"
            "module M x : [0..3] init 5; endmodule\n"
            "                         ^\n");
  EXPECT_EQ(model_errors("module M x : [0..3] init 1; endmodule\ninit x = 1 endinit\n"),
            "m.prism:1:26: error: variable 'x' has an initial value, but the model has an init "
            "... endinit block\n"
            "module M x : [0..3] init 1; endmodule\n"
            "                         ^\n");
}

TEST(Check, FormulasExpandAndCyclesAreErrors) {
  auto p = checked("formula twice = 2 * x;\nformula big = twice > 3;\n"
                   "module M x : [0..3]; [] !big -> (x'=x+1); endmodule\n");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->commands.size(), 1u);
  std::vector<int32_t> s{1};
  EXPECT_TRUE(p->commands[0].guard.eval_bool(s));
  s[0] = 2;
  EXPECT_FALSE(p->commands[0].guard.eval_bool(s));
  EXPECT_EQ(model_errors("formula a = b + 1;\nformula b = a;\nmodule M x : bool; endmodule\n"),
            "m.prism:2:13: error: formula 'a' is defined in terms of itself\n"
            "formula b = a;\n"
            "            ^\n"
            "m.prism:1:13: error: formula 'b' is defined in terms of itself\n"
            "formula a = b + 1;\n"
            "            ^\n");
}

TEST(Check, ModuleRenamingCopiesVariablesCommandsAndActions) {
  auto p = checked("dtmc\nmodule Left\n  a : [0..2] init 1;\n  [go] a < 2 -> (a'=a+1);\nendmodule\n"
                   "module Right = Left [a=b, go=stop] endmodule\n");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->vars.size(), 2u);
  EXPECT_EQ(p->vars[1].name, "b");
  EXPECT_EQ(p->vars[1].init, 1);
  EXPECT_EQ(p->vars[1].module, 1);
  ASSERT_EQ(p->action_names.size(), 3u);
  EXPECT_EQ(p->action_names[2], "stop");
  ASSERT_EQ(p->commands.size(), 2u);
  EXPECT_EQ(p->commands[1].module, 1u);
  EXPECT_EQ(p->commands[1].action, 2u);
}

TEST(Check, RenamingRenamesInsideFormulas) {
  // Formulas are expanded before renaming (PRISM's order), so B's guard reads b, not a.
  auto p = checked("formula low = a < 1;\nmodule Left\n  a : [0..2];\n  [] low -> (a'=1);\nendmodule\n"
                   "module Right = Left [a=b] endmodule\n");
  ASSERT_TRUE(p);
  std::vector<int32_t> s{2, 0};  // a=2, b=0
  EXPECT_FALSE(p->commands[0].guard.eval_bool(s));
  EXPECT_TRUE(p->commands[1].guard.eval_bool(s));
}

TEST(Check, RenamingErrors) {
  EXPECT_EQ(model_errors("module Left a : bool; endmodule\nmodule Right = Other [a=b] endmodule\n"),
            "m.prism:2:1: error: module 'Right' renames unknown module 'Other'\n"
            "module Right = Other [a=b] endmodule\n"
            "^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n");
  EXPECT_EQ(model_errors("module Left a : bool; c : bool; endmodule\nmodule Right = Left [a=b] endmodule\n"),
            "m.prism:2:1: error: module 'Right' must rename variable 'c' of module 'Left'\n"
            "module Right = Left [a=b] endmodule\n"
            "^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n");
  EXPECT_EQ(model_errors("module Left a : bool; endmodule\nmodule Right = Left [a=b, a=c] endmodule\n"),
            "m.prism:2:27: error: 'a' is renamed twice\n"
            "module Right = Left [a=b, a=c] endmodule\n"
            "                          ^~~\n");
}

TEST(Check, ConstantsEvaluateInDependencyOrder) {
  auto p = checked("const int NB = NA + 1;\nconst int NA = 2;\nconst double h = NB / 2;\n"
                   "const bool t = NB > NA;\nmodule M x : [0..NB]; endmodule\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->constants.at("NB").i, 3);
  EXPECT_EQ(p->constants.at("h").type, ast::Type::Double);
  EXPECT_DOUBLE_EQ(p->constants.at("h").d, 1.5);
  EXPECT_TRUE(p->constants.at("t").as_bool());
  EXPECT_EQ(p->vars[0].high, 3);
}

TEST(Check, IntConstantIsPromotedWhenDeclaredDouble) {
  auto p = checked("const double d = 3;\nmodule M x : bool; endmodule\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->constants.at("d").type, ast::Type::Double);
  EXPECT_DOUBLE_EQ(p->constants.at("d").d, 3.0);
}

TEST(Check, ConstantTypeErrorsAndSelfReference) {
  EXPECT_EQ(model_errors("const int N = 0.5;\nmodule M x : bool; endmodule\n"),
            "m.prism:1:15: error: the value of constant 'N' must be int, found double\n"
            "const int N = 0.5;\n"
            "              ^~~\n");
  EXPECT_EQ(model_errors("const int N = N + 1;\nmodule M x : bool; endmodule\n"),
            "m.prism:1:15: error: constant 'N' depends on itself\n"
            "const int N = N + 1;\n"
            "              ^\n");
}

TEST(Check, ConstantsFromOverrides) {
  auto p = checked("const int N;\nconst double p;\nconst bool b;\nmodule M x : [0..N]; endmodule\n",
                   {{"N", "4"}, {"p", "0.25"}, {"b", "true"}});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->vars[0].high, 4);
  EXPECT_DOUBLE_EQ(p->constants.at("p").d, 0.25);
  EXPECT_TRUE(p->constants.at("b").as_bool());
  // An int given for a double constant is a double.
  auto q = checked("const double p;\nmodule M x : bool; endmodule\n", {{"p", "1"}});
  ASSERT_TRUE(q);
  EXPECT_EQ(q->constants.at("p").type, ast::Type::Double);
}

TEST(Check, BadOverrideValues) {
  EXPECT_EQ(model_errors("const int N;\nmodule M x : bool; endmodule\n", {{"N", "1.5"}}),
            "m.prism:1:1: error: --const N=1.5: not a valid int value\nconst int N;\n^~~~~~~~~~~~\n");
  EXPECT_EQ(model_errors("const bool b;\nmodule M x : bool; endmodule\n", {{"b", "1"}}),
            "m.prism:1:1: error: --const b=1: not a valid bool value\nconst bool b;\n^~~~~~~~~~~~~\n");
  // PRISM ints are 32-bit: a larger --const value is not a valid int.
  EXPECT_EQ(model_errors("const int N;\nmodule M x : bool; endmodule\n", {{"N", "99999999999"}}),
            "m.prism:1:1: error: --const N=99999999999: not a valid int value\nconst int N;\n^~~~~~~~~~~~\n");
}

TEST(Check, UndefinedConstantUsedIsAnErrorUnusedIsFine) {
  EXPECT_EQ(model_errors("const int N;\nmodule M\n  x : [0..3];\n  [] x < N -> (x'=x+1);\nendmodule\n"),
            "m.prism:4:10: error: constant 'N' is undefined (give its value with --const N=...)\n"
            "  [] x < N -> (x'=x+1);\n"
            "         ^\n");
  auto p = checked("const int unused;\nmodule M x : bool; endmodule\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->undefined_constants, std::vector<std::string>{"unused"});
}

TEST(Check, ModelTypeRules) {
  EXPECT_EQ(model_errors("dtmc\nobservables x endobservables\nmodule M x : bool; endmodule\n"),
            "m.prism:2:13: error: observables are only allowed in a pomdp\n"
            "observables x endobservables\n"
            "            ^\n");
  EXPECT_EQ(model_errors("pomdp\nmodule M x : bool; endmodule\n"),
            "m.prism:1:1: error: a pomdp needs an 'observables ... endobservables' list\npomdp\n^~~~~\n");
  EXPECT_EQ(model_errors("pomdp\nobservables y endobservables\nmodule M x : bool; endmodule\n"),
            "m.prism:2:13: error: observable 'y' is not a variable (did you mean \"x\"?)\n"
            "observables y endobservables\n"
            "            ^\n");
  EXPECT_EQ(model_errors("dtmc\n"), "m.prism:1:1: error: the model has no modules\ndtmc\n^\n");
  EXPECT_EQ(model_errors("global g : bool;\nmodule M [a] true -> (g'=true); endmodule\n"),
            "m.prism:2:22: error: global variable 'g' is updated by a synchronised command [a]\n"
            "module M [a] true -> (g'=true); endmodule\n"
            "                     ^~~~~~~~~\n");
}

TEST(Check, DefaultModelTypeIsMdp) {
  auto p = checked("module M x : bool; endmodule\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->type, ast::ModelType::Mdp);
}

TEST(Check, AlphabetAndCommandIndexByAction) {
  auto p = checked("module Left a : bool; [s] true -> true; [] true -> true; endmodule\n"
                   "module Right b : bool; [s] true -> true; [t] true -> true; endmodule\n");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->action_names, (std::vector<std::string>{"", "s", "t"}));
  EXPECT_TRUE(p->alphabet[0][1]);
  EXPECT_FALSE(p->alphabet[0][2]);
  EXPECT_TRUE(p->alphabet[1][1]);
  EXPECT_TRUE(p->alphabet[1][2]);
  EXPECT_EQ(p->commands_by_action[1].size(), 2u);
  EXPECT_EQ(p->commands_by_action[0].size(), 1u);
}

}  // namespace
}  // namespace recur::lang
