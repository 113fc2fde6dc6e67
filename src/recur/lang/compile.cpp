#include "recur/lang/compile.h"

#include <set>
#include <unordered_map>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"

namespace recur::lang {

namespace {

using ast::ExprKind;
using ast::Op;
using ast::Type;

struct Fail {};

// Code is generated bottom-up: each operand into its own vector, then spliced with the
// conversions its type needs. Jumps are relative, so splicing never moves a target, and every
// subexpression is generated exactly once (nested ?: and min/max stay linear).
using Code = std::vector<Instr>;

class Compiler {
 public:
  Compiler(const Scope& s, Diagnostics& d) : scope_(s), diags_(d) {}

  Type gen(const ast::ExprPtr& e, Code& out);

  [[noreturn]] void fail(SourceRange r, const std::string& msg) {
    diags_.error(r, msg);
    throw Fail{};
  }
  static void coerce(Code& c, Type from, Type to) {
    if (from == Type::Int && to == Type::Double) c.push_back({Ins::I2D});
  }

 private:
  Type numeric_binary(const ast::Expr& e, Code& out);
  Type gen_call(const ast::Expr& e, Code& out);
  static void append(Code& out, const Code& in) { out.insert(out.end(), in.begin(), in.end()); }
  static void emit(Code& out, Ins op, int64_t i = 0) { out.push_back({op, i, 0}); }
  std::vector<std::string> candidates() const {
    std::vector<std::string> c = scope_.extra_names;
    if (scope_.constants) for (auto& [k, v] : *scope_.constants) c.push_back(k);
    if (scope_.formulas) for (auto& [k, v] : *scope_.formulas) c.push_back(k);
    if (scope_.variables) for (auto& [k, v] : *scope_.variables) c.push_back(k);
    return c;
  }

  // A PushD of `d` whose exact value is `q` (exact mode only; index + 1 in the operand).
  void push_double(Code& out, double d, const Rational* q) {
    int64_t k = 0;
    if (scope_.exact && q) {
      exact_.push_back(*q);
      k = static_cast<int64_t>(exact_.size());
    }
    out.push_back({Ins::PushD, k, d});
  }

 public:
  std::vector<Rational> exact_;  // exact values of PushD operands (exact mode)

 private:
  const Scope& scope_;
  Diagnostics& diags_;
  std::vector<std::string> expanding_;  // formula names being expanded, for cycle detection
};

bool is_numeric(Type t) { return t == Type::Int || t == Type::Double; }

Type Compiler::numeric_binary(const ast::Expr& e, Code& out) {
  Code ca, cb;
  Type a = gen(e.args[0], ca);
  Type b = gen(e.args[1], cb);
  if (!is_numeric(a) || !is_numeric(b))
    fail(e.range, std::string("operator '") + ast::op_text(e.op) +
                      "' needs numeric operands, found " + ast::type_name(a) + " and " +
                      ast::type_name(b));
  bool dbl = a == Type::Double || b == Type::Double || e.op == Op::Div;
  Type t = dbl ? Type::Double : Type::Int;
  append(out, ca);
  coerce(out, a, t);
  append(out, cb);
  coerce(out, b, t);
  switch (e.op) {
    case Op::Add: emit(out, dbl ? Ins::AddD : Ins::AddI); break;
    case Op::Sub: emit(out, dbl ? Ins::SubD : Ins::SubI); break;
    case Op::Mul: emit(out, dbl ? Ins::MulD : Ins::MulI); break;
    case Op::Div: emit(out, Ins::DivD); break;
    case Op::Lt: emit(out, dbl ? Ins::LtD : Ins::LtI); return Type::Bool;
    case Op::Le: emit(out, dbl ? Ins::LeD : Ins::LeI); return Type::Bool;
    case Op::Gt: emit(out, dbl ? Ins::GtD : Ins::GtI); return Type::Bool;
    case Op::Ge: emit(out, dbl ? Ins::GeD : Ins::GeI); return Type::Bool;
    case Op::Eq: emit(out, dbl ? Ins::EqD : Ins::EqI); return Type::Bool;
    case Op::Neq: emit(out, dbl ? Ins::NeqD : Ins::NeqI); return Type::Bool;
    default: break;
  }
  return t;
}

Type Compiler::gen_call(const ast::Expr& e, Code& out) {
  const std::string& f = e.name;
  auto need_args = [&](size_t lo, size_t hi) {
    if (e.args.size() < lo || e.args.size() > hi)
      fail(e.range, "function '" + f + "' takes " +
                        (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or more") +
                        " argument" + (lo == 1 && hi == 1 ? "" : "s") + ", found " +
                        std::to_string(e.args.size()));
  };
  std::vector<Code> codes(e.args.size());
  std::vector<Type> types(e.args.size());
  for (size_t k = 0; k < e.args.size(); ++k) types[k] = gen(e.args[k], codes[k]);
  auto need_numeric = [&]() {
    for (size_t k = 0; k < types.size(); ++k)
      if (!is_numeric(types[k]))
        fail(e.args[k]->range, "function '" + f + "' needs numeric arguments, found " +
                                   ast::type_name(types[k]));
  };
  bool any_double = false;
  for (Type t : types) any_double |= t == Type::Double;
  if (f == "min" || f == "max") {
    need_args(1, 1000);
    need_numeric();
    Type t = any_double ? Type::Double : Type::Int;
    for (size_t k = 0; k < codes.size(); ++k) {
      append(out, codes[k]);
      coerce(out, types[k], t);
      if (k > 0) emit(out, f == "min" ? (any_double ? Ins::MinD : Ins::MinI) : (any_double ? Ins::MaxD : Ins::MaxI));
    }
    return t;
  }
  if (f == "floor" || f == "ceil" || f == "round") {
    need_args(1, 1);
    need_numeric();
    append(out, codes[0]);
    coerce(out, types[0], Type::Double);
    emit(out, f == "floor" ? Ins::Floor : f == "ceil" ? Ins::Ceil : Ins::Round);
    return Type::Int;
  }
  if (f == "pow" || f == "log") {
    need_args(2, 2);
    need_numeric();
    bool dbl = f == "log" || any_double;
    Type t = dbl ? Type::Double : Type::Int;
    for (size_t k = 0; k < 2; ++k) {
      append(out, codes[k]);
      coerce(out, types[k], t);
    }
    emit(out, f == "log" ? Ins::Log : dbl ? Ins::PowD : Ins::PowI);
    return t;
  }
  if (f == "mod") {
    need_args(2, 2);
    if (types[0] != Type::Int || types[1] != Type::Int) fail(e.range, "function 'mod' needs int arguments");
    append(out, codes[0]);
    append(out, codes[1]);
    emit(out, Ins::Mod);
    return Type::Int;
  }
  if (f == "multi") throw Error::unsupported("multi-objective queries (multi(...))");
  fail(e.range, "unknown function '" + f + "'" +
                    did_you_mean(f, {"min", "max", "floor", "ceil", "round", "pow", "mod", "log"}));
}

Type Compiler::gen(const ast::ExprPtr& ep, Code& out) {
  const ast::Expr& e = *ep;
  switch (e.kind) {
    case ExprKind::Bool:
      emit(out, Ins::PushI, e.bool_value ? 1 : 0);
      return Type::Bool;
    case ExprKind::Int:
      emit(out, Ins::PushI, e.int_value);
      return Type::Int;
    case ExprKind::Double: {
      if (!scope_.exact && ast::literal_exceeds_double(e.name))
        throw Error::unsupported("the decimal literal " + e.name +
                                 " has more digits than a double holds (exact arithmetic: "
                                 "recur check --exact, PRISM's -exact)");
      std::optional<Rational> q;
      if (scope_.exact)
        q = e.name.empty() ? Rational::from_double(e.double_value) : Rational::parse(e.name);
      push_double(out, e.double_value, q ? &*q : nullptr);
      return Type::Double;
    }
    case ExprKind::Ident: {
      if (scope_.variables) {
        auto it = scope_.variables->find(e.name);
        if (it != scope_.variables->end()) {
          emit(out, Ins::Load, it->second.index);
          return it->second.type;
        }
      }
      if (scope_.constants) {
        auto it = scope_.constants->find(e.name);
        if (it != scope_.constants->end()) {
          const Value& v = it->second;
          if (v.type == Type::Double) {
            const Rational* q = nullptr;
            if (scope_.exact_constants) {
              auto ex = scope_.exact_constants->find(e.name);
              if (ex != scope_.exact_constants->end()) q = &ex->second;
            }
            push_double(out, v.d, q);
          } else
            emit(out, Ins::PushI, v.i);
          return v.type;
        }
      }
      if (scope_.formulas) {
        auto it = scope_.formulas->find(e.name);
        if (it != scope_.formulas->end()) {
          for (const auto& n : expanding_)
            if (n == e.name) fail(e.range, "formula '" + e.name + "' is defined in terms of itself");
          expanding_.push_back(e.name);
          Type t = gen(it->second, out);
          expanding_.pop_back();
          return t;
        }
      }
      if (scope_.forbidden) {
        auto it = scope_.forbidden->find(e.name);
        if (it != scope_.forbidden->end()) fail(e.range, it->second);
      }
      fail(e.range, "unknown identifier '" + e.name + "'" + did_you_mean(e.name, candidates()));
    }
    case ExprKind::Label:
      fail(e.range, "label \"" + e.name + "\" cannot be used here");
    case ExprKind::Unary: {
      Type a = gen(e.args[0], out);
      if (e.op == Op::Not) {
        if (a != Type::Bool) fail(e.range, std::string("operator '!' needs a bool operand, found ") + ast::type_name(a));
        emit(out, Ins::Not);
        return Type::Bool;
      }
      if (!is_numeric(a)) fail(e.range, std::string("unary '-' needs a numeric operand, found ") + ast::type_name(a));
      emit(out, a == Type::Int ? Ins::NegI : Ins::NegD);
      return a;
    }
    case ExprKind::Binary: {
      switch (e.op) {
        case Op::And:
        case Op::Or:
        case Op::Implies: {
          // Short-circuit: a; [not]; jump-if-decided over (pop; b).
          Type a = gen(e.args[0], out);
          if (a != Type::Bool) fail(e.args[0]->range, std::string("operator '") + ast::op_text(e.op) + "' needs bool operands, found " + ast::type_name(a));
          if (e.op == Op::Implies) emit(out, Ins::Not);
          Code cb;
          Type b = gen(e.args[1], cb);
          if (b != Type::Bool) fail(e.args[1]->range, std::string("operator '") + ast::op_text(e.op) + "' needs bool operands, found " + ast::type_name(b));
          emit(out, e.op == Op::And ? Ins::JumpIfFalseKeep : Ins::JumpIfTrueKeep, static_cast<int64_t>(cb.size()) + 2);
          emit(out, Ins::Pop);
          append(out, cb);
          return Type::Bool;
        }
        case Op::Iff: {
          Type a = gen(e.args[0], out);
          Type b = gen(e.args[1], out);
          if (a != Type::Bool || b != Type::Bool) fail(e.range, "operator '<=>' needs bool operands");
          emit(out, Ins::Iff);
          return Type::Bool;
        }
        case Op::Eq:
        case Op::Neq: {
          Code ca, cb;
          Type a = gen(e.args[0], ca);
          Type b = gen(e.args[1], cb);
          if (a == Type::Bool && b == Type::Bool) {
            append(out, ca);
            append(out, cb);
            emit(out, e.op == Op::Eq ? Ins::EqI : Ins::NeqI);
            return Type::Bool;
          }
          if (a == Type::Bool || b == Type::Bool)
            fail(e.range, std::string("cannot compare ") + ast::type_name(a) + " with " + ast::type_name(b));
          return numeric_binary(e, out);
        }
        default:
          return numeric_binary(e, out);
      }
    }
    case ExprKind::Ite: {
      Type c = gen(e.args[0], out);
      if (c != Type::Bool) fail(e.args[0]->range, std::string("the condition of '? :' must be bool, found ") + ast::type_name(c));
      Code ct, cf;
      Type a = gen(e.args[1], ct);
      Type b = gen(e.args[2], cf);
      Type r;
      if (a == Type::Bool && b == Type::Bool) r = Type::Bool;
      else if (is_numeric(a) && is_numeric(b)) r = (a == Type::Double || b == Type::Double) ? Type::Double : Type::Int;
      else fail(e.range, std::string("the branches of '? :' have incompatible types ") + ast::type_name(a) + " and " + ast::type_name(b));
      coerce(ct, a, r);
      coerce(cf, b, r);
      // cond; JumpIfFalse -> else; then; Jump -> end; else
      emit(out, Ins::JumpIfFalse, static_cast<int64_t>(ct.size()) + 2);
      append(out, ct);
      emit(out, Ins::Jump, static_cast<int64_t>(cf.size()) + 1);
      append(out, cf);
      return r;
    }
    case ExprKind::Call:
      return gen_call(e, out);
    default:
      fail(e.range, "a property operator (P, R, S, E, A, filter or a temporal operator) "
                    "cannot be used here");
  }
}

void flatten_and(const ast::ExprPtr& e, std::vector<const ast::ExprPtr*>& out) {
  if (e->kind == ExprKind::Binary && e->op == Op::And) {
    flatten_and(e->args[0], out);
    flatten_and(e->args[1], out);
  } else {
    out.push_back(&e);
  }
}

// The conjuncts of a top-level conjunction, each compiled alone (CompiledExpr::set_conjuncts);
// empty when `e` is none.
std::vector<CompiledExpr> conjunct_parts(const ast::ExprPtr& e, const Scope& scope,
                                         Diagnostics& diags) {
  std::vector<const ast::ExprPtr*> conj;
  flatten_and(e, conj);
  std::vector<CompiledExpr> parts;
  if (conj.size() < 2) return parts;
  for (const ast::ExprPtr* x : conj) {
    Compiler c(scope, diags);
    try {
      Code code;
      if (c.gen(*x, code) != Type::Bool) return {};
      parts.emplace_back(std::move(code), Type::Bool, (*x)->range);
    } catch (Fail&) {
      return {};  // the whole compiled, so its parts do; no second diagnostic either way
    }
  }
  return parts;
}

}  // namespace

std::optional<CompiledExpr> compile(const ast::ExprPtr& e, const Scope& scope, Diagnostics& diags,
                                    ast::Type expected, const char* what) {
  Compiler c(scope, diags);
  try {
    Code code;
    Type t = c.gen(e, code);
    if (expected == Type::Double && is_numeric(t)) {
      Compiler::coerce(code, t, Type::Double);
      t = Type::Double;
    } else if (expected != Type::Unknown && expected != t) {
      c.fail(e->range, std::string(what) + " must be " + ast::type_name(expected) + ", found " +
                           ast::type_name(t));
    }
    CompiledExpr out(std::move(code), t, e->range, std::move(c.exact_));
    if (t == Type::Bool && !scope.exact) out.set_conjuncts(conjunct_parts(e, scope, diags));
    return out;
  } catch (Fail&) {
    return std::nullopt;
  }
}

std::optional<Value> evaluate_constant(const ast::ExprPtr& e, const Scope& scope,
                                       Diagnostics& diags, ast::Type expected, const char* what) {
  if (scope.exact) {
    auto x = evaluate_constant_exact(e, scope, diags, expected, what);
    if (!x) return std::nullopt;
    return x->to_value();
  }
  Scope s = scope;
  s.variables = nullptr;
  auto c = compile(e, s, diags, expected, what);
  if (!c) return std::nullopt;
  try {
    return c->eval({});
  } catch (const EvalError& err) {
    diags.error(e->range, err.message);
    return std::nullopt;
  }
}

std::optional<ExactValue> evaluate_constant_exact(const ast::ExprPtr& e, const Scope& scope,
                                                  Diagnostics& diags, ast::Type expected,
                                                  const char* what) {
  Scope s = scope;
  s.variables = nullptr;
  s.exact = true;
  auto c = compile(e, s, diags, expected, what);
  if (!c) return std::nullopt;
  try {
    return c->eval_exact({});
  } catch (const EvalError& err) {
    diags.error(e->range, err.message);
    return std::nullopt;
  }
}

bool has_property_operators(const ast::ExprPtr& e) {
  if (!e) return false;
  switch (e->kind) {
    case ExprKind::Prob: case ExprKind::Reward: case ExprKind::Steady: case ExprKind::Exists:
    case ExprKind::Forall: case ExprKind::Filter: case ExprKind::Next: case ExprKind::Until:
    case ExprKind::Finally: case ExprKind::Globally: case ExprKind::WeakUntil:
    case ExprKind::Release: case ExprKind::Cumul: case ExprKind::Inst: case ExprKind::SteadyRew:
    case ExprKind::Label:
      return true;
    default:
      break;
  }
  for (const auto& a : e->args)
    if (has_property_operators(a)) return true;
  return false;
}

}  // namespace recur::lang
