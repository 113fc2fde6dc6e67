#include "recur/lang/compiled_expr.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace recur::lang {

std::string Value::to_string() const {
  switch (type) {
    case ast::Type::Bool:
      return i ? "true" : "false";
    case ast::Type::Int:
      return std::to_string(i);
    default: {
      char buf[64];
      auto r = std::to_chars(buf, buf + sizeof buf, d);
      return std::string(buf, r.ptr);
    }
  }
}

namespace {

bool is_jump(Ins op) {
  return op == Ins::JumpIfFalseKeep || op == Ins::JumpIfTrueKeep || op == Ins::JumpIfFalse ||
         op == Ins::Jump;
}

// The fused form of comparison `op` of a variable with a constant, or Ins::Pop if none.
Ins fused(Ins op) {
  switch (op) {
    case Ins::EqI:
      return Ins::VarEqI;
    case Ins::NeqI:
      return Ins::VarNeqI;
    case Ins::LtI:
      return Ins::VarLtI;
    case Ins::LeI:
      return Ins::VarLeI;
    case Ins::GtI:
      return Ins::VarGtI;
    case Ins::GeI:
      return Ins::VarGeI;
    default:
      return Ins::Pop;
  }
}

// Peephole pass: "Load v; PushI c; <cmp>I" becomes one instruction (a third of the dispatches
// of a guard like `p1=0 & b=b1`), unless a jump lands inside the triple. Relative jumps are
// re-targeted to the new positions.
std::vector<Instr> fuse(std::vector<Instr> code) {
  const size_t n = code.size();
  std::vector<bool> target(n + 1, false);
  for (size_t pc = 0; pc < n; ++pc)
    if (is_jump(code[pc].op)) {
      int64_t t = static_cast<int64_t>(pc) + code[pc].i;
      if (t < 0 || t > static_cast<int64_t>(n)) return code;  // not ours to understand
      target[static_cast<size_t>(t)] = true;
    }
  std::vector<Instr> out;
  std::vector<size_t> new_pc(n + 1, 0);
  std::vector<size_t> old_of_new;
  for (size_t pc = 0; pc < n;) {
    new_pc[pc] = out.size();
    if (pc + 2 < n && code[pc].op == Ins::Load && code[pc + 1].op == Ins::PushI &&
        fused(code[pc + 2].op) != Ins::Pop && !target[pc + 1] && !target[pc + 2] &&
        code[pc].i >= 0 && code[pc].i <= INT32_MAX && code[pc + 1].i >= INT32_MIN &&
        code[pc + 1].i <= INT32_MAX) {
      Instr f{fused(code[pc + 2].op)};
      f.i = static_cast<int64_t>(
          (static_cast<uint64_t>(static_cast<uint32_t>(code[pc + 1].i)) << 32) |
          static_cast<uint64_t>(code[pc].i));
      out.push_back(f);
      old_of_new.push_back(pc);
      new_pc[pc + 1] = new_pc[pc + 2] = out.size() - 1;
      pc += 3;
      continue;
    }
    out.push_back(code[pc]);
    old_of_new.push_back(pc);
    ++pc;
  }
  new_pc[n] = out.size();
  for (size_t k = 0; k < out.size(); ++k)
    if (is_jump(out[k].op)) {
      size_t old = old_of_new[k];
      size_t t = static_cast<size_t>(static_cast<int64_t>(old) + code[old].i);
      out[k].i = static_cast<int64_t>(new_pc[t]) - static_cast<int64_t>(k);
    }
  return out;
}

}  // namespace

// Fusing keeps PushD operands as they are, so `exact` (indexed by operand) stays valid.
CompiledExpr::CompiledExpr(std::vector<Instr> code, ast::Type type, SourceRange range,
                           std::vector<Rational> exact)
    : code_(fuse(std::move(code))), type_(type), range_(range), exact_(std::move(exact)) {
  classify();
}

// A conjunction `t1 & t2 & ... & tk` of fused tests compiles (however it is bracketed) to
// "t1 JumpIfFalseKeep Pop t2 JumpIfFalseKeep Pop ... tk" where every jump lands on a later
// JumpIfFalseKeep or at the end: a false test's value is carried to the end, so the value is
// that of all tests holding, and it is evaluated as that list. (eval_exact is unaffected.)
void CompiledExpr::classify() {
  const size_t n = code_.size();
  if (n == 1 && (code_[0].op == Ins::PushI || code_[0].op == Ins::PushD)) {
    shape_ = Shape::Constant;
    const_.type = type_;
    if (code_[0].op == Ins::PushD) {
      const_.d = code_[0].d;
      const_.type = ast::Type::Double;
    } else {
      const_.i = code_[0].i;
    }
    return;
  }
  if (n == 1 && code_[0].op == Ins::Load && code_[0].i >= 0 && code_[0].i <= INT32_MAX) {
    shape_ = Shape::Load;
    load_var_ = static_cast<uint32_t>(code_[0].i);
    return;
  }
  if (n == 3 && type_ == ast::Type::Int && code_[0].op == Ins::Load && code_[0].i >= 0 &&
      code_[0].i <= INT32_MAX && code_[1].op == Ins::PushI && code_[1].i >= INT32_MIN &&
      code_[1].i <= INT32_MAX &&
      (code_[2].op == Ins::AddI || code_[2].op == Ins::SubI || code_[2].op == Ins::MinI ||
       code_[2].op == Ins::MaxI)) {
    shape_ = Shape::Arith;
    load_var_ = static_cast<uint32_t>(code_[0].i);
    arith_op_ = code_[2].op;
    const_.i = code_[1].i;
    return;
  }
  if (n % 3 != 1 || type_ != ast::Type::Bool) return;
  std::vector<VarTest> tests;
  for (size_t pc = 0; pc < n; pc += 3) {
    const Instr& t = code_[pc];
    if (t.op < Ins::VarEqI || t.op > Ins::VarGeI) return;
    tests.push_back({static_cast<uint32_t>(static_cast<uint64_t>(t.i) & 0xFFFFFFFFu), t.op,
                     static_cast<int32_t>(t.i >> 32)});
    if (pc + 1 == n) break;
    const Instr& j = code_[pc + 1];
    if (j.op != Ins::JumpIfFalseKeep || code_[pc + 2].op != Ins::Pop) return;
    const int64_t target = static_cast<int64_t>(pc + 1) + j.i;
    if (target <= static_cast<int64_t>(pc + 1) || target > static_cast<int64_t>(n)) return;
    if (target < static_cast<int64_t>(n) && target % 3 != 1) return;
  }
  shape_ = Shape::Tests;
  tests_ = std::move(tests);
}

namespace {
// True if evaluating `code` may raise an EvalError (integer overflow, mod, pow, rounding).
bool code_may_raise(const std::vector<Instr>& code) {
  for (const Instr& in : code) switch (in.op) {
      case Ins::AddI:
      case Ins::SubI:
      case Ins::MulI:
      case Ins::NegI:
      case Ins::PowI:
      case Ins::Mod:
      case Ins::Floor:
      case Ins::Ceil:
      case Ins::Round:
        return true;
      default:
        break;
    }
  return false;
}

bool is_int_compare(Ins op) { return op >= Ins::EqI && op <= Ins::GeI; }
}  // namespace

void CompiledExpr::set_conjuncts(std::vector<CompiledExpr> parts) {
  if (type_ != ast::Type::Bool || parts.size() < 2) return;
  std::vector<VarTest> tests;
  std::vector<CompiledExpr> rest;
  bool raises = false;
  for (CompiledExpr& p : parts) {
    const auto& c = p.code_;
    if (p.type_ != ast::Type::Bool) return;
    if (p.shape_ == Shape::Tests && p.rest_.empty()) {
      tests.insert(tests.end(), p.tests_.begin(), p.tests_.end());
    } else if (c.size() == 3 && c[0].op == Ins::Load && c[1].op == Ins::Load &&
               is_int_compare(c[2].op) && c[0].i >= 0 && c[0].i <= INT32_MAX && c[1].i >= 0 &&
               c[1].i <= INT32_MAX) {
      tests.push_back({static_cast<uint32_t>(c[0].i), c[2].op, static_cast<int32_t>(c[1].i)});
    } else if (p.shape_ == Shape::Load) {  // a boolean variable
      tests.push_back({p.load_var_, Ins::VarNeqI, 0});
    } else if (c.size() == 2 && c[0].op == Ins::Load && c[1].op == Ins::Not && c[0].i >= 0 &&
               c[0].i <= INT32_MAX) {
      tests.push_back({static_cast<uint32_t>(c[0].i), Ins::VarEqI, 0});
    } else {
      raises = raises || code_may_raise(c);
      tests.push_back({0, Ins::Pop, static_cast<int32_t>(rest.size())});
      rest.push_back(std::move(p));
    }
  }
  if (!raises)
    std::stable_partition(tests.begin(), tests.end(),
                          [](const VarTest& t) { return t.op != Ins::Pop; });
  shape_ = Shape::Tests;
  tests_ = std::move(tests);
  rest_ = std::move(rest);
}

bool CompiledExpr::may_raise() const { return code_may_raise(code_); }

bool CompiledExpr::is_constant() const {
  for (const auto& in : code_)
    if (in.op == Ins::Load || (in.op >= Ins::VarEqI && in.op <= Ins::VarGeI)) return false;
  return true;
}

namespace {
union Slot {
  int64_t i;
  double d;
};

// PRISM integers are Java ints, and PRISM evaluates + - * with Math.addExact and friends:
// leaving the 32-bit range is an error, not a silent wrap. Operands are 32-bit, so the
// int64 result is exact before the check.
inline int64_t check32(int64_t v, const char* op) {
  if (v < INT32_MIN || v > INT32_MAX)
    throw EvalError{std::string("integer overflow in '") + op + "'"};
  return v;
}

// PRISM: Math.pow, then an exact conversion to int (overflow is an error).
int64_t int_pow(int64_t base, int64_t exp) {
  if (exp < 0) throw EvalError{"negative exponent " + std::to_string(exp) + " in integer pow"};
  if (base == 0) return exp == 0 ? 1 : 0;
  if (base == 1) return 1;
  if (base == -1) return exp % 2 ? -1 : 1;
  int64_t r = 1;  // |base| >= 2: at most 31 steps before leaving the int range
  for (int64_t k = 0; k < exp; ++k) {
    r *= base;
    if (r < INT32_MIN || r > INT32_MAX) throw EvalError{"overflow evaluating integer power"};
  }
  return r;
}
// floor/ceil/round give PRISM ints; a value outside the 32-bit range is an error, not UB.
int64_t to_int(double v, const char* fn) {
  if (!(v >= -2147483648.0 && v <= 2147483647.0))
    throw EvalError{std::string(fn) + " of a value outside the integer range"};
  return static_cast<int64_t>(v);
}
}  // namespace

Value CompiledExpr::eval(std::span<const int32_t> vars) const {
  // The stack never holds more values than there are instructions.
  Slot stack[64];
  thread_local std::vector<Slot> big;
  Slot* st = stack;
  if (code_.size() > 60) {
    if (big.size() < code_.size() + 4) big.resize(code_.size() + 4);
    st = big.data();
  }
  int sp = -1;
  const size_t n = code_.size();
  for (size_t pc = 0; pc < n; ++pc) {
    const Instr& in = code_[pc];
    switch (in.op) {
      case Ins::PushI:
        st[++sp].i = in.i;
        break;
      case Ins::PushD:
        st[++sp].d = in.d;
        break;
      case Ins::Load:
        st[++sp].i = vars[static_cast<size_t>(in.i)];
        break;
      case Ins::VarEqI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] == (in.i >> 32);
        break;
      case Ins::VarNeqI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] != (in.i >> 32);
        break;
      case Ins::VarLtI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] < (in.i >> 32);
        break;
      case Ins::VarLeI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] <= (in.i >> 32);
        break;
      case Ins::VarGtI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] > (in.i >> 32);
        break;
      case Ins::VarGeI:
        st[++sp].i = vars[static_cast<uint32_t>(in.i)] >= (in.i >> 32);
        break;
      case Ins::I2D:
        st[sp].d = static_cast<double>(st[sp].i);
        break;
      case Ins::AddI:
        --sp;
        st[sp].i = check32(st[sp].i + st[sp + 1].i, "+");
        break;
      case Ins::SubI:
        --sp;
        st[sp].i = check32(st[sp].i - st[sp + 1].i, "-");
        break;
      case Ins::MulI:
        --sp;
        st[sp].i = check32(st[sp].i * st[sp + 1].i, "*");
        break;
      case Ins::NegI:
        st[sp].i = check32(-st[sp].i, "-");
        break;
      case Ins::AddD:
        --sp;
        st[sp].d = st[sp].d + st[sp + 1].d;
        break;
      case Ins::SubD:
        --sp;
        st[sp].d = st[sp].d - st[sp + 1].d;
        break;
      case Ins::MulD:
        --sp;
        st[sp].d = st[sp].d * st[sp + 1].d;
        break;
      case Ins::DivD:
        --sp;
        st[sp].d = st[sp].d / st[sp + 1].d;
        break;
      case Ins::NegD:
        st[sp].d = -st[sp].d;
        break;
      case Ins::Not:
        st[sp].i = !st[sp].i;
        break;
      case Ins::Iff:
        --sp;
        st[sp].i = (st[sp].i != 0) == (st[sp + 1].i != 0);
        break;
      case Ins::EqI:
        --sp;
        st[sp].i = st[sp].i == st[sp + 1].i;
        break;
      case Ins::NeqI:
        --sp;
        st[sp].i = st[sp].i != st[sp + 1].i;
        break;
      case Ins::LtI:
        --sp;
        st[sp].i = st[sp].i < st[sp + 1].i;
        break;
      case Ins::LeI:
        --sp;
        st[sp].i = st[sp].i <= st[sp + 1].i;
        break;
      case Ins::GtI:
        --sp;
        st[sp].i = st[sp].i > st[sp + 1].i;
        break;
      case Ins::GeI:
        --sp;
        st[sp].i = st[sp].i >= st[sp + 1].i;
        break;
      case Ins::EqD:
        --sp;
        st[sp].i = st[sp].d == st[sp + 1].d;
        break;
      case Ins::NeqD:
        --sp;
        st[sp].i = st[sp].d != st[sp + 1].d;
        break;
      case Ins::LtD:
        --sp;
        st[sp].i = st[sp].d < st[sp + 1].d;
        break;
      case Ins::LeD:
        --sp;
        st[sp].i = st[sp].d <= st[sp + 1].d;
        break;
      case Ins::GtD:
        --sp;
        st[sp].i = st[sp].d > st[sp + 1].d;
        break;
      case Ins::GeD:
        --sp;
        st[sp].i = st[sp].d >= st[sp + 1].d;
        break;
      // Jumps are relative to the jump instruction.
      case Ins::JumpIfFalseKeep:
        if (!st[sp].i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::JumpIfTrueKeep:
        if (st[sp].i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::JumpIfFalse:
        if (!st[sp--].i) pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::Jump:
        pc += static_cast<size_t>(in.i) - 1;
        break;
      case Ins::Pop:
        --sp;
        break;
      case Ins::MinI:
        --sp;
        st[sp].i = std::min(st[sp].i, st[sp + 1].i);
        break;
      case Ins::MaxI:
        --sp;
        st[sp].i = std::max(st[sp].i, st[sp + 1].i);
        break;
      case Ins::MinD:
        --sp;
        st[sp].d = std::fmin(st[sp].d, st[sp + 1].d);
        break;
      case Ins::MaxD:
        --sp;
        st[sp].d = std::fmax(st[sp].d, st[sp + 1].d);
        break;
      case Ins::Floor:
        st[sp].i = to_int(std::floor(st[sp].d), "floor");
        break;
      case Ins::Ceil:
        st[sp].i = to_int(std::ceil(st[sp].d), "ceil");
        break;
      case Ins::Round:
        st[sp].i = to_int(std::floor(st[sp].d + 0.5), "round");
        break;
      case Ins::PowI:
        --sp;
        st[sp].i = int_pow(st[sp].i, st[sp + 1].i);
        break;
      case Ins::PowD:
        --sp;
        st[sp].d = std::pow(st[sp].d, st[sp + 1].d);
        break;
      case Ins::Mod: {
        --sp;
        int64_t a = st[sp].i, b = st[sp + 1].i;
        // PRISM: "Attempt to compute modulo with non-positive divisor".
        if (b <= 0)
          throw EvalError{"modulo with non-positive divisor in mod(" + std::to_string(a) + ", " +
                          std::to_string(b) + ")"};
        int64_t r = a % b;
        if (r < 0) r += b;
        st[sp].i = r;
        break;
      }
      case Ins::Log:
        --sp;
        st[sp].d = std::log(st[sp].d) / std::log(st[sp + 1].d);
        break;
    }
  }
  Value v;
  v.type = type_;
  if (type_ == ast::Type::Double)
    v.d = st[0].d;
  else
    v.i = st[0].i;
  return v;
}

}  // namespace recur::lang
