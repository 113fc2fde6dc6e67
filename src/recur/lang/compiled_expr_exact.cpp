// Exact evaluation of compiled code (recur check --exact): the instructions of eval, with
// every double a rational. Integer semantics are unchanged (32-bit, overflow is an error), so
// int and bool results agree with double mode except where a double comparison is decided
// differently by exact values (1/3 = 0.333333333333333333 is false here, true in doubles).
#include <vector>

#include "recur/base/error.h"
#include "recur/lang/compiled_expr.h"

namespace recur::lang {

Value ExactValue::to_value() const {
  if (type == ast::Type::Double) return Value::of_double(q.to_double());
  Value v;
  v.type = type;
  v.i = i;
  return v;
}

namespace {
struct Slot {
  int64_t i = 0;
  Rational q;
};

int64_t check32(int64_t v, const char* op) {
  if (v < INT32_MIN || v > INT32_MAX)
    throw EvalError{std::string("integer overflow in '") + op + "'"};
  return v;
}

int64_t to_int(const Rational& v, const char* fn) {
  auto i = v.to_int64();
  if (!i || *i < INT32_MIN || *i > INT32_MAX)
    throw EvalError{std::string(fn) + " of a value outside the integer range"};
  return *i;
}

// PRISM's integer pow (as in compiled_expr.cpp).
int64_t int_pow(int64_t base, int64_t exp) {
  if (exp < 0) throw EvalError{"negative exponent " + std::to_string(exp) + " in integer pow"};
  if (base == 0) return exp == 0 ? 1 : 0;
  if (base == 1) return 1;
  if (base == -1) return exp % 2 ? -1 : 1;
  int64_t r = 1;
  for (int64_t k = 0; k < exp; ++k) {
    r *= base;
    if (r < INT32_MIN || r > INT32_MAX) throw EvalError{"overflow evaluating integer power"};
  }
  return r;
}

// A rational power is exact only for an integer exponent.
Rational rational_pow(const Rational& base, const Rational& exp) {
  auto e = exp.to_int64();
  if (!e || *e > 100000 || *e < -100000)
    throw Error::unsupported("pow with the non-integer exponent " + exp.to_string() +
                             " in exact mode (the result is not a rational)");
  if (*e < 0 && base.is_zero()) throw EvalError{"pow(0, " + exp.to_string() + ") is undefined"};
  Rational r(1), b = base;
  int64_t n = *e < 0 ? -*e : *e;
  while (n) {
    if (n & 1) r *= b;
    n >>= 1;
    if (n) b *= b;
  }
  return *e < 0 ? Rational(1) / r : r;
}
}  // namespace

ExactValue CompiledExpr::eval_exact(std::span<const int32_t> vars) const {
  std::vector<Slot> st(code_.size() + 1);
  int sp = -1;
  const size_t n = code_.size();
  auto top = [&]() -> Slot& { return st[static_cast<size_t>(sp)]; };
  auto below = [&]() -> Slot& { return st[static_cast<size_t>(sp) + 1]; };  // after --sp
  for (size_t pc = 0; pc < n; ++pc) {
    const Instr& in = code_[pc];
    switch (in.op) {
      case Ins::PushI:
        st[static_cast<size_t>(++sp)].i = in.i;
        break;
      case Ins::PushD:
        st[static_cast<size_t>(++sp)].q =
            in.i > 0 ? exact_[static_cast<size_t>(in.i - 1)] : Rational::from_double(in.d);
        break;
      case Ins::Load:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<size_t>(in.i)];
        break;
      // The fused "Load v; PushI c; <cmp>I" of the compiler's peephole pass (operand: c in
      // the high 32 bits, v in the low ones).
      case Ins::VarEqI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] == (in.i >> 32);
        break;
      case Ins::VarNeqI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] != (in.i >> 32);
        break;
      case Ins::VarLtI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] < (in.i >> 32);
        break;
      case Ins::VarLeI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] <= (in.i >> 32);
        break;
      case Ins::VarGtI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] > (in.i >> 32);
        break;
      case Ins::VarGeI:
        st[static_cast<size_t>(++sp)].i = vars[static_cast<uint32_t>(in.i)] >= (in.i >> 32);
        break;
      case Ins::I2D:
        top().q = Rational(top().i);
        break;
      case Ins::AddI:
        --sp;
        top().i = check32(top().i + below().i, "+");
        break;
      case Ins::SubI:
        --sp;
        top().i = check32(top().i - below().i, "-");
        break;
      case Ins::MulI:
        --sp;
        top().i = check32(top().i * below().i, "*");
        break;
      case Ins::NegI:
        top().i = check32(-top().i, "-");
        break;
      case Ins::AddD:
        --sp;
        top().q += below().q;
        break;
      case Ins::SubD:
        --sp;
        top().q -= below().q;
        break;
      case Ins::MulD:
        --sp;
        top().q *= below().q;
        break;
      case Ins::DivD:
        --sp;
        if (below().q.is_zero()) throw EvalError{"division by zero (in exact arithmetic)"};
        top().q /= below().q;
        break;
      case Ins::NegD:
        top().q = -top().q;
        break;
      case Ins::Not:
        top().i = !top().i;
        break;
      case Ins::Iff:
        --sp;
        top().i = (top().i != 0) == (below().i != 0);
        break;
      case Ins::EqI:
        --sp;
        top().i = top().i == below().i;
        break;
      case Ins::NeqI:
        --sp;
        top().i = top().i != below().i;
        break;
      case Ins::LtI:
        --sp;
        top().i = top().i < below().i;
        break;
      case Ins::LeI:
        --sp;
        top().i = top().i <= below().i;
        break;
      case Ins::GtI:
        --sp;
        top().i = top().i > below().i;
        break;
      case Ins::GeI:
        --sp;
        top().i = top().i >= below().i;
        break;
      case Ins::EqD:
        --sp;
        top().i = top().q == below().q;
        break;
      case Ins::NeqD:
        --sp;
        top().i = top().q != below().q;
        break;
      case Ins::LtD:
        --sp;
        top().i = top().q < below().q;
        break;
      case Ins::LeD:
        --sp;
        top().i = top().q <= below().q;
        break;
      case Ins::GtD:
        --sp;
        top().i = top().q > below().q;
        break;
      case Ins::GeD:
        --sp;
        top().i = top().q >= below().q;
        break;
      case Ins::JumpIfFalseKeep:
        if (!top().i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::JumpIfTrueKeep:
        if (top().i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::JumpIfFalse:
        if (!st[static_cast<size_t>(sp--)].i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::Jump:
        pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::Pop:
        --sp;
        break;
      case Ins::MinI:
        --sp;
        top().i = std::min(top().i, below().i);
        break;
      case Ins::MaxI:
        --sp;
        top().i = std::max(top().i, below().i);
        break;
      case Ins::MinD:
        --sp;
        if (below().q < top().q) top().q = below().q;
        break;
      case Ins::MaxD:
        --sp;
        if (below().q > top().q) top().q = below().q;
        break;
      case Ins::Floor:
        top().i = to_int(top().q.floor(), "floor");
        break;
      case Ins::Ceil:
        top().i = to_int(top().q.ceil(), "ceil");
        break;
      case Ins::Round:
        top().i = to_int((top().q + Rational(1, 2)).floor(), "round");
        break;
      case Ins::PowI:
        --sp;
        top().i = int_pow(top().i, below().i);
        break;
      case Ins::PowD:
        --sp;
        top().q = rational_pow(top().q, below().q);
        break;
      case Ins::Mod: {
        --sp;
        int64_t a = top().i, b = below().i;
        if (b <= 0)
          throw EvalError{"modulo with non-positive divisor in mod(" + std::to_string(a) + ", " +
                          std::to_string(b) + ")"};
        int64_t r = a % b;
        if (r < 0) r += b;
        top().i = r;
        break;
      }
      case Ins::Log:
        throw Error::unsupported("log in exact mode (the result is not a rational)");
    }
  }
  ExactValue v;
  v.type = type_;
  if (type_ == ast::Type::Double)
    v.q = st[0].q;
  else
    v.i = st[0].i;
  return v;
}

}  // namespace recur::lang
