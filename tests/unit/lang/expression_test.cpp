// Expressions: PRISM's operator precedence, integer/double typing, and evaluation (including
// the errors PRISM reports instead of a value).
#include <gtest/gtest.h>

#include "lang_test_util.h"
#include "recur/lang/program.h"

namespace recur::lang {
namespace {

using test::eval_text;
using test::type_of;

std::string value(const std::string& e) {
  std::string err;
  auto v = eval_text(e, &err);
  return v ? v->to_string() : err;
}

TEST(Precedence, MultiplicationBeforeAddition) {
  EXPECT_EQ(value("1+2*3"), "7");
  EXPECT_EQ(value("(1+2)*3"), "9");
  EXPECT_EQ(value("10-2-3"), "5");  // left-associative
  EXPECT_EQ(value("8/2/2"), "2");
}

TEST(Precedence, UnaryMinusBindsTighterThanPower) {
  // PRISM's grammar: ExpressionPower := ExpressionUnaryMinus [^ ExpressionPower].
  EXPECT_EQ(value("-2^2"), "4");
  EXPECT_EQ(value("0-2^2"), "-4");
  EXPECT_EQ(value("2^-1"), "e:1:1: error: negative exponent -1 in integer pow\n2^-1\n^~~~\n");
  EXPECT_EQ(value("2.0^-1"), "0.5");
  EXPECT_EQ(value("--3"), "3");
}

TEST(Precedence, PowerIsRightAssociativeAndAboveMultiplication) {
  EXPECT_EQ(value("2^3^2"), "512");
  EXPECT_EQ(value("2*3^2"), "18");
  EXPECT_EQ(value("2^3*2"), "16");
}

TEST(Precedence, RelationalAboveEqualityAboveNot) {
  EXPECT_EQ(value("1 < 2 = true"), "true");
  EXPECT_EQ(value("!1 = 2"), "true");  // ! (1 = 2)
  EXPECT_EQ(value("1 + 1 = 2"), "true");
}

TEST(Precedence, AndOrIffImplies) {
  EXPECT_EQ(value("true | false & false"), "true");  // & binds tighter than |
  EXPECT_EQ(value("false & false | true"), "true");
  EXPECT_EQ(value("false | true <=> false"), "false");  // | binds tighter than <=>
  EXPECT_EQ(value("true <=> false => false"), "true");  // (true <=> false) => false
  // => is right-associative in PRISM: false => (true => false).
  EXPECT_EQ(value("false => true => false"), "true");
}

TEST(Precedence, ConditionalIsLowest) {
  EXPECT_EQ(value("true ? 1 : 0 + 5"), "1");
  EXPECT_EQ(value("false ? 1 : 2 + 5"), "7");
  EXPECT_EQ(value("false ? 1 : true ? 2 : 3"), "2");  // right-nested
  EXPECT_EQ(value("1 > 2 | 3 > 2 ? 10 : 20"), "10");
}

TEST(Typing, DivisionIsAlwaysDouble) {
  EXPECT_EQ(type_of("i / 2"), "double");
  EXPECT_EQ(type_of("4 / 2"), "double");
  EXPECT_EQ(value("7/2"), "3.5");
}

TEST(Typing, RoundingFunctionsGiveInt) {
  EXPECT_EQ(type_of("floor(i / 2)"), "int");
  EXPECT_EQ(type_of("ceil(1.5)"), "int");
  EXPECT_EQ(type_of("round(i)"), "int");
  EXPECT_EQ(value("floor(7/2)"), "3");
  EXPECT_EQ(value("ceil(7/2)"), "4");
  EXPECT_EQ(value("floor(-0.5)"), "-1");
  EXPECT_EQ(value("round(2.5)"), "3");
  EXPECT_EQ(value("round(-2.5)"), "-2");  // Java's Math.round: floor(x + 0.5)
}

TEST(Typing, MinMaxPowAreIntOnlyWhenEveryArgumentIs) {
  EXPECT_EQ(type_of("min(i, 2)"), "int");
  EXPECT_EQ(type_of("max(i, 2, 3)"), "int");
  EXPECT_EQ(type_of("max(i, 2.0)"), "double");
  EXPECT_EQ(type_of("pow(i, 2)"), "int");
  EXPECT_EQ(type_of("pow(i, 0.5)"), "double");
  EXPECT_EQ(type_of("i ^ 2"), "int");
  EXPECT_EQ(value("max(1, 2.5, 2)"), "2.5");
  EXPECT_EQ(value("min(3, 1, 2)"), "1");
}

TEST(Typing, ModAndLog) {
  EXPECT_EQ(type_of("mod(i, 3)"), "int");
  EXPECT_EQ(type_of("log(8, 2)"), "double");
  EXPECT_EQ(value("mod(-7, 3)"), "2");  // a modulo, not C's remainder
  EXPECT_EQ(value("log(8, 2)"), "3");
  EXPECT_EQ(type_of("mod(i, 2.0)"),
            "e:1:1: error: function 'mod' needs int arguments\nmod(i, 2.0)\n^~~~~~~~~~~\n");
}

TEST(Typing, ConditionalBranchesPromote) {
  EXPECT_EQ(type_of("b ? 1 : 2"), "int");
  EXPECT_EQ(type_of("b ? 1 : 2.5"), "double");
  EXPECT_EQ(type_of("b ? true : false"), "bool");
  EXPECT_EQ(value("true ? 1 : 2.5"), "1");
  EXPECT_EQ(type_of("b ? 1 : true"),
            "e:1:1: error: the branches of '? :' have incompatible types int and bool\n"
            "b ? 1 : true\n^~~~~~~~~~~~\n");
}

TEST(Typing, Errors) {
  EXPECT_EQ(
      type_of("b + 1"),
      "e:1:1: error: operator '+' needs numeric operands, found bool and int\nb + 1\n^~~~~\n");
  EXPECT_EQ(type_of("i & b"),
            "e:1:1: error: operator '&' needs bool operands, found int\ni & b\n^\n");
  EXPECT_EQ(type_of("!i"), "e:1:1: error: operator '!' needs a bool operand, found int\n!i\n^~\n");
  EXPECT_EQ(type_of("b = 1"), "e:1:1: error: cannot compare bool with int\nb = 1\n^~~~~\n");
  EXPECT_EQ(type_of("i ? 1 : 2"),
            "e:1:1: error: the condition of '? :' must be bool, found int\ni ? 1 : 2\n^\n");
  EXPECT_EQ(
      type_of("floor(b)"),
      "e:1:7: error: function 'floor' needs numeric arguments, found bool\nfloor(b)\n      ^\n");
  EXPECT_EQ(type_of("pow(2)"),
            "e:1:1: error: function 'pow' takes 2 arguments, found 1\npow(2)\n^~~~~~\n");
  EXPECT_EQ(type_of("bb + 1"),
            "e:1:1: error: unknown identifier 'bb' (did you mean \"b\"?)\nbb + 1\n^~\n");
}

TEST(Typing, BoolEquality) {
  EXPECT_EQ(type_of("b = true"), "bool");
  EXPECT_EQ(value("(1 = 1) = true"), "true");
  EXPECT_EQ(value("1 = 1.0"), "true");
}

// PRISM evaluates int + - * with Math.addExact and friends, and integer pow through an exact
// conversion: leaving the 32-bit range is an error, never a wrapped value.
TEST(Evaluation, IntegerOverflowIsAnError) {
  EXPECT_EQ(value("2147483647 + 1"),
            "e:1:1: error: integer overflow in '+'\n2147483647 + 1\n^~~~~~~~~~~~~~\n");
  EXPECT_EQ(value("0 - 2147483647 - 2"),
            "e:1:1: error: integer overflow in '-'\n0 - 2147483647 - 2\n^~~~~~~~~~~~~~~~~~\n");
  EXPECT_EQ(value("65536 * 65536"),
            "e:1:1: error: integer overflow in '*'\n65536 * 65536\n^~~~~~~~~~~~~\n");
  EXPECT_EQ(value("2147483647 + 0"), "2147483647");
  EXPECT_EQ(value("2147483647.0 + 1"), "2147483648");
}

TEST(Evaluation, IntegerPowerOverflowAndSpecialBases) {
  EXPECT_EQ(value("pow(3, 40)"),
            "e:1:1: error: overflow evaluating integer power\npow(3, 40)\n^~~~~~~~~~\n");
  EXPECT_EQ(value("pow(2, 30)"), "1073741824");
  EXPECT_EQ(value("pow(-1, 3)"), "-1");
  EXPECT_EQ(value("pow(-1, 2000000000)"), "1");
  EXPECT_EQ(value("pow(0, 0)"), "1");
  EXPECT_EQ(value("pow(0, 5)"), "0");
  EXPECT_EQ(value("pow(-2, 31)"), "-2147483648");
  // A huge exponent must not loop for seconds.
  EXPECT_EQ(
      value("pow(3, 2147483647)"),
      "e:1:1: error: overflow evaluating integer power\npow(3, 2147483647)\n^~~~~~~~~~~~~~~~~~\n");
}

TEST(Evaluation, ModuloNeedsAPositiveDivisor) {
  EXPECT_EQ(value("mod(7, 0)"),
            "e:1:1: error: modulo with non-positive divisor in mod(7, 0)\nmod(7, 0)\n^~~~~~~~~\n");
  EXPECT_EQ(
      value("mod(7, -3)"),
      "e:1:1: error: modulo with non-positive divisor in mod(7, -3)\nmod(7, -3)\n^~~~~~~~~~\n");
}

TEST(Evaluation, RoundingOutsideTheIntRangeIsAnError) {
  EXPECT_EQ(value("floor(1e10)"),
            "e:1:1: error: floor of a value outside the integer range\nfloor(1e10)\n^~~~~~~~~~~\n");
  EXPECT_EQ(value("floor(0/0)"),
            "e:1:1: error: floor of a value outside the integer range\nfloor(0/0)\n^~~~~~~~~~\n");
}

TEST(Evaluation, NestedConditionalsCompileInLinearTime) {
  // Each `? :`, min, max, pow and = types its operands before generating them; without a
  // type cache 40 levels would take 2^40 steps.
  std::string e = "1";
  for (int k = 0; k < 40; ++k) e = "(true ? max(" + e + ", 0) : 0)";
  EXPECT_EQ(value(e), "1");
}

}  // namespace
}  // namespace recur::lang

// Guards and updates of the common shapes (a literal, one variable, a conjunction of
// variable-constant tests however bracketed, v+c, v-c, min(v,c), max(v,c)) are evaluated without
// the interpreter; they must agree with it on every valuation.
TEST(Evaluation, FastShapesAgreeWithTheInterpreter) {
  auto prog = recur::lang::test::checked(R"(mdp
module m
  x : [0..3];
  y : [0..3];
  [] x=1 & y=2 -> (x'=y);
  [] (x=1 & y>0) & x<3 -> (x'=max(y, 2));
  [] x!=1 & (y>=1 & (y!=3 & x<=2)) -> (y'=x);
  [] x=1 | y=2 -> (y'=3);
  [] x>=2 -> (y'=min(x, 1));
  [] true -> (x'=y-1) & (y'=x+2);
  [] x=1 & y=x -> (y'=1);
endmodule
)");
  ASSERT_TRUE(prog);
  int checked_guards = 0;
  for (const auto& c : prog->commands) {
    for (int32_t x = 0; x <= 3; ++x)
      for (int32_t y = 0; y <= 3; ++y) {
        const std::vector<int32_t> v{x, y};
        EXPECT_EQ(c.guard.eval_bool(v), c.guard.eval(v).i != 0) << "x=" << x << " y=" << y;
        for (const auto& u : c.updates)
          for (const auto& a : u.assignments) EXPECT_EQ(a.value.eval_int(v), a.value.eval(v).i);
      }
    ++checked_guards;
  }
  EXPECT_EQ(checked_guards, 7);
  // Spot checks of the values themselves.
  const std::vector<int32_t> x1y2{1, 2}, x2y1{2, 1};
  EXPECT_TRUE(prog->commands[0].guard.eval_bool(x1y2));
  EXPECT_FALSE(prog->commands[0].guard.eval_bool(x2y1));
  EXPECT_TRUE(prog->commands[2].guard.eval_bool(x2y1));
  EXPECT_EQ(prog->commands[0].updates[0].assignments[0].value.eval_int(x1y2), 2);
}

// Conjunctions with comparisons of two variables, boolean variables and general parts are
// tested part by part (CompiledExpr::set_conjuncts); they agree with the interpreter, and an
// evaluation error is raised exactly where the interpreter raises it.
TEST(Evaluation, ConjunctionPartsAgreeWithTheInterpreter) {
  auto prog = recur::lang::test::checked(R"(mdp
module m
  x : [0..3];
  y : [0..3];
  b : bool;
  [] x=y & y<3 & b -> (x'=0);
  [] x!=y & !b & x<=y -> (x'=0);
  [] x>y & (x=3 | y=0) & x>=y -> (x'=0);
  [] y<x & x+y>2 & b -> (x'=0);
  [] mod(x, y)=0 & x=1 -> (x'=0);
  [] x=1 & mod(x, y)=0 -> (x'=0);
endmodule
)");
  ASSERT_TRUE(prog);
  for (size_t k = 0; k < prog->commands.size(); ++k) {
    const auto& g = prog->commands[k].guard;
    for (int32_t x = 0; x <= 3; ++x)
      for (int32_t y = 0; y <= 3; ++y)
        for (int32_t b = 0; b <= 1; ++b) {
          const std::vector<int32_t> v{x, y, b};
          bool fast = false, slow = false, fast_err = false, slow_err = false;
          try {
            fast = g.eval_bool(v);
          } catch (const recur::lang::EvalError&) {
            fast_err = true;
          }
          try {
            slow = g.eval(v).i != 0;
          } catch (const recur::lang::EvalError&) {
            slow_err = true;
          }
          EXPECT_EQ(fast_err, slow_err) << "command " << k << " x=" << x << " y=" << y;
          EXPECT_EQ(fast, slow) << "command " << k << " x=" << x << " y=" << y << " b=" << b;
        }
  }
  // mod by zero: raised when the mod part comes first, not when x=1 fails before it.
  const std::vector<int32_t> x0y0{0, 0, 0};
  EXPECT_THROW((void)prog->commands[4].guard.eval_bool(x0y0), recur::lang::EvalError);
  EXPECT_FALSE(prog->commands[5].guard.eval_bool(x0y0));
  const std::vector<int32_t> x2y2b{2, 2, 1};
  EXPECT_TRUE(prog->commands[0].guard.eval_bool(x2y2b));
}
