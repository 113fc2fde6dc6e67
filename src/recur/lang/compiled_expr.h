#pragma once
// Expressions compiled to flat, typed postfix code, evaluated against a state (an array of
// variable values) in the builder's hot loop; no AST is walked per state.
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "recur/base/rational.h"
#include "recur/lang/ast.h"

namespace recur::lang {

/// A typed value: bools and ints in `i`, doubles in `d`.
struct Value {
  ast::Type type = ast::Type::Int;
  int64_t i = 0;
  double d = 0;
  static Value of_bool(bool b) { return {ast::Type::Bool, b ? 1 : 0, 0}; }
  static Value of_int(int64_t v) { return {ast::Type::Int, v, 0}; }
  static Value of_double(double v) { return {ast::Type::Double, 0, v}; }
  double as_double() const { return type == ast::Type::Double ? d : static_cast<double>(i); }
  bool as_bool() const { return i != 0; }
  /// PRISM's spelling: "true", "3", "0.5".
  std::string to_string() const;
};

/// A value of exact evaluation: bools and ints in `i`, doubles as the rational `q`.
struct ExactValue {
  ast::Type type = ast::Type::Int;
  int64_t i = 0;
  Rational q;
  /// The Value of double mode (a double becomes the nearest double).
  Value to_value() const;
  Rational as_rational() const { return type == ast::Type::Double ? q : Rational(i); }
};

enum class Ins : uint8_t {
  PushI,
  PushD,
  Load,  // operand: value / variable index
  I2D,   // convert top of stack from int to double
  AddI,
  SubI,
  MulI,
  NegI,
  AddD,
  SubD,
  MulD,
  DivD,
  NegD,
  Not,
  Iff,
  EqI,
  NeqI,
  LtI,
  LeI,
  GtI,
  GeI,
  EqD,
  NeqD,
  LtD,
  LeD,
  GtD,
  GeD,
  JumpIfFalseKeep,
  JumpIfTrueKeep,
  JumpIfFalse,
  Jump,
  Pop,  // control flow; operand: relative offset
  MinI,
  MaxI,
  MinD,
  MaxD,  // binary
  Floor,
  Ceil,
  Round,  // double -> int
  PowI,
  PowD,
  Mod,
  Log,
  // Fused "Load v; PushI c; <cmp>I" (the guards' `x = 3` tests): operand i holds the variable
  // index in its low 32 bits and the constant in its high 32 bits.
  VarEqI,
  VarNeqI,
  VarLtI,
  VarLeI,
  VarGtI,
  VarGeI,
};

struct Instr {
  Ins op;
  int64_t i = 0;  // integer operand (literal, variable index, jump target)
  double d = 0;   // double operand
};

/// Raised (as a message) when evaluation fails: integer division by zero, pow overflow, ...
struct EvalError {
  std::string message;
};

class CompiledExpr {
 public:
  CompiledExpr() = default;
  /// `exact`: the exact values of PushD operands; a PushD with i = k > 0 pushes exact[k - 1]
  /// in eval_exact (i = 0: the double operand itself, which is exact).
  CompiledExpr(std::vector<Instr> code, ast::Type type, SourceRange range,
               std::vector<Rational> exact = {});

  ast::Type type() const { return type_; }
  SourceRange range() const { return range_; }
  bool empty() const { return code_.empty(); }
  bool is_constant() const;  // no variable loads
  /// False if evaluation (eval, eval_bool; not eval_exact) can never raise an EvalError.
  bool may_raise() const;

  /// Evaluates against variable values; throws EvalError.
  Value eval(std::span<const int32_t> vars) const;
  bool eval_bool(std::span<const int32_t> vars) const {
    if (shape_ == Shape::Tests) return holds(vars);
    if (shape_ == Shape::Constant) return const_.i != 0;
    return eval(vars).i != 0;
  }
  int64_t eval_int(std::span<const int32_t> vars) const {
    if (shape_ == Shape::Constant) return const_.i;
    if (shape_ == Shape::Load) return vars[load_var_];
    if (shape_ == Shape::Arith) {
      const int64_t x = vars[load_var_], c = const_.i;
      int64_t r = 0;
      switch (arith_op_) {
        case Ins::AddI:
          r = x + c;
          break;
        case Ins::SubI:
          r = x - c;
          break;
        case Ins::MinI:
          return std::min(x, c);
        default:
          return std::max(x, c);
      }
      if (r >= INT32_MIN && r <= INT32_MAX) return r;  // else the interpreter raises the error
    }
    return eval(vars).i;
  }
  double eval_double(std::span<const int32_t> vars) const {
    if (shape_ == Shape::Constant) return const_.as_double();
    return eval(vars).as_double();
  }
  /// Exact evaluation (compiled_expr_exact.cpp): doubles are rationals, with PRISM's exact
  /// semantics; pow with a non-integer exponent and log throw EvalError (not exact).
  ExactValue eval_exact(std::span<const int32_t> vars) const;

  /// Gives a boolean conjunction `c1 & ... & ck` its parts, each compiled alone (compile()
  /// passes them): eval_bool then tests the parts one by one, comparisons of a variable with a
  /// constant or another variable without the interpreter, and stops at the first false one
  /// (most guards of a state fail on their first cheap test). When no other part can raise an
  /// EvalError, the cheap tests go first; otherwise the parts keep their order, so an error
  /// is raised exactly where the whole expression would raise it.
  void set_conjuncts(std::vector<CompiledExpr> parts);

 private:
  // The shapes most guards and updates have, evaluated without the interpreter loop: a
  // literal, one variable, or a conjunction of comparisons of variables with constants.
  // Arith: `v + c`, `v - c`, `min(v, c)`, `max(v, c)` (updates such as b' = max(b, 1)).
  enum class Shape : uint8_t { General, Constant, Load, Tests, Arith };
  // op VarEqI .. VarGeI: variable `var` against the constant `value`; EqI .. GeI: against
  // the variable with index `value`; Pop: the general part rest_[value].
  struct VarTest {
    uint32_t var;
    Ins op;
    int32_t value;
  };
  void classify();
  bool holds(std::span<const int32_t> vars) const {
    for (const VarTest& t : tests_) {
      const int32_t x = vars[t.var];
      bool ok = false;
      switch (t.op) {
        case Ins::Pop:
          ok = rest_[static_cast<uint32_t>(t.value)].eval_bool(vars);
          break;
        case Ins::EqI:
          ok = x == vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::NeqI:
          ok = x != vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::LtI:
          ok = x < vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::LeI:
          ok = x <= vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::GtI:
          ok = x > vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::GeI:
          ok = x >= vars[static_cast<uint32_t>(t.value)];
          break;
        case Ins::VarEqI:
          ok = x == t.value;
          break;
        case Ins::VarNeqI:
          ok = x != t.value;
          break;
        case Ins::VarLtI:
          ok = x < t.value;
          break;
        case Ins::VarLeI:
          ok = x <= t.value;
          break;
        case Ins::VarGtI:
          ok = x > t.value;
          break;
        default:
          ok = x >= t.value;
          break;
      }
      if (!ok) return false;
    }
    return true;
  }

  std::vector<Instr> code_;
  Shape shape_ = Shape::General;
  Value const_;                     // Shape::Constant
  uint32_t load_var_ = 0;           // Shape::Load, Shape::Arith
  Ins arith_op_ = Ins::AddI;        // Shape::Arith; its constant is const_.i
  std::vector<VarTest> tests_;      // Shape::Tests
  std::vector<CompiledExpr> rest_;  // Shape::Tests: the parts that are no simple comparison
  ast::Type type_ = ast::Type::Unknown;
  SourceRange range_;
  std::vector<Rational> exact_;
};

}  // namespace recur::lang
