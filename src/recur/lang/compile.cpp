#include "recur/lang/compile.h"

#include <set>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"

namespace recur::lang {

namespace {

using ast::ExprKind;
using ast::Op;
using ast::Type;

struct Fail {};

class Compiler {
 public:
  Compiler(const Scope& s, Diagnostics& d) : scope_(s), diags_(d) {}

  Type gen(const ast::ExprPtr& e);
  std::vector<Instr> code;

  [[noreturn]] void fail(SourceRange r, const std::string& msg) {
    diags_.error(r, msg);
    throw Fail{};
  }
  void coerce(Type from, Type to) {
    if (from == Type::Int && to == Type::Double) code.push_back({Ins::I2D});
  }

 private:
  Type numeric_binary(const ast::Expr& e);
  Type gen_call(const ast::Expr& e);
  size_t emit(Ins op, int64_t i = 0) {
    code.push_back({op, i, 0});
    return code.size() - 1;
  }
  void patch(size_t at) { code[at].i = static_cast<int64_t>(code.size()); }
  std::vector<std::string> candidates() const {
    std::vector<std::string> c = scope_.extra_names;
    if (scope_.constants) for (auto& [k, v] : *scope_.constants) c.push_back(k);
    if (scope_.formulas) for (auto& [k, v] : *scope_.formulas) c.push_back(k);
    if (scope_.variables) for (auto& [k, v] : *scope_.variables) c.push_back(k);
    return c;
  }

  const Scope& scope_;
  Diagnostics& diags_;
  std::vector<std::string> expanding_;  // formula names being expanded, for cycle detection
};

bool is_numeric(Type t) { return t == Type::Int || t == Type::Double; }

Type Compiler::numeric_binary(const ast::Expr& e) {
  // Generate both operands, then decide the type; an int left operand is converted in place
  // by re-generating, so keep it simple: generate left, remember where right starts.
  size_t left_start = code.size();
  Type a = gen(e.args[0]);
  size_t right_start = code.size();
  Type b = gen(e.args[1]);
  if (!is_numeric(a) || !is_numeric(b))
    fail(e.range, std::string("operator '") + ast::op_text(e.op) +
                      "' needs numeric operands, found " + ast::type_name(a) + " and " +
                      ast::type_name(b));
  bool dbl = a == Type::Double || b == Type::Double || e.op == Op::Div;
  if (dbl) {
    if (b == Type::Int) code.push_back({Ins::I2D});
    if (a == Type::Int) {
      // Insert the conversion after the left operand and shift jump targets beyond it.
      code.insert(code.begin() + static_cast<long>(right_start), Instr{Ins::I2D});
      for (size_t k = left_start; k < code.size(); ++k) {
        auto op = code[k].op;
        if ((op == Ins::JumpIfFalseKeep || op == Ins::JumpIfTrueKeep || op == Ins::JumpIfFalse ||
             op == Ins::Jump) &&
            code[k].i > static_cast<int64_t>(right_start))
          code[k].i += 1;
      }
    }
  }
  switch (e.op) {
    case Op::Add: emit(dbl ? Ins::AddD : Ins::AddI); break;
    case Op::Sub: emit(dbl ? Ins::SubD : Ins::SubI); break;
    case Op::Mul: emit(dbl ? Ins::MulD : Ins::MulI); break;
    case Op::Div: emit(Ins::DivD); break;
    case Op::Lt: emit(dbl ? Ins::LtD : Ins::LtI); return Type::Bool;
    case Op::Le: emit(dbl ? Ins::LeD : Ins::LeI); return Type::Bool;
    case Op::Gt: emit(dbl ? Ins::GtD : Ins::GtI); return Type::Bool;
    case Op::Ge: emit(dbl ? Ins::GeD : Ins::GeI); return Type::Bool;
    case Op::Eq: emit(dbl ? Ins::EqD : Ins::EqI); return Type::Bool;
    case Op::Neq: emit(dbl ? Ins::NeqD : Ins::NeqI); return Type::Bool;
    default: break;
  }
  return dbl ? Type::Double : Type::Int;
}

Type Compiler::gen_call(const ast::Expr& e) {
  const std::string& f = e.name;
  auto need_args = [&](size_t lo, size_t hi) {
    if (e.args.size() < lo || e.args.size() > hi)
      fail(e.range, "function '" + f + "' takes " +
                        (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or more") +
                        " argument" + (lo == 1 && hi == 1 ? "" : "s") + ", found " +
                        std::to_string(e.args.size()));
  };
  if (f == "min" || f == "max") {
    need_args(1, 1000);
    // Determine the result type first (int unless some argument is double).
    std::vector<Type> types;
    {
      std::vector<Instr> saved = code;
      for (const auto& a : e.args) types.push_back(gen(a));
      code = std::move(saved);
    }
    bool dbl = false;
    for (size_t k = 0; k < types.size(); ++k) {
      if (!is_numeric(types[k]))
        fail(e.args[k]->range, "function '" + f + "' needs numeric arguments, found " +
                                   ast::type_name(types[k]));
      dbl |= types[k] == Type::Double;
    }
    for (size_t k = 0; k < e.args.size(); ++k) {
      coerce(gen(e.args[k]), dbl ? Type::Double : Type::Int);
      if (k > 0) emit(f == "min" ? (dbl ? Ins::MinD : Ins::MinI) : (dbl ? Ins::MaxD : Ins::MaxI));
    }
    return dbl ? Type::Double : Type::Int;
  }
  if (f == "floor" || f == "ceil" || f == "round") {
    need_args(1, 1);
    Type a = gen(e.args[0]);
    if (!is_numeric(a)) fail(e.args[0]->range, "function '" + f + "' needs a numeric argument");
    coerce(a, Type::Double);
    emit(f == "floor" ? Ins::Floor : f == "ceil" ? Ins::Ceil : Ins::Round);
    return Type::Int;
  }
  if (f == "pow") {
    need_args(2, 2);
    std::vector<Instr> saved = code;
    Type a = gen(e.args[0]);
    Type b = gen(e.args[1]);
    code = std::move(saved);
    if (!is_numeric(a) || !is_numeric(b)) fail(e.range, "function 'pow' needs numeric arguments");
    bool dbl = a == Type::Double || b == Type::Double;
    coerce(gen(e.args[0]), dbl ? Type::Double : Type::Int);
    coerce(gen(e.args[1]), dbl ? Type::Double : Type::Int);
    emit(dbl ? Ins::PowD : Ins::PowI);
    return dbl ? Type::Double : Type::Int;
  }
  if (f == "mod") {
    need_args(2, 2);
    Type a = gen(e.args[0]);
    Type b = gen(e.args[1]);
    if (a != Type::Int || b != Type::Int) fail(e.range, "function 'mod' needs int arguments");
    emit(Ins::Mod);
    return Type::Int;
  }
  if (f == "log") {
    need_args(2, 2);
    Type a = gen(e.args[0]);
    if (!is_numeric(a)) fail(e.args[0]->range, "function 'log' needs numeric arguments");
    coerce(a, Type::Double);
    Type b = gen(e.args[1]);
    if (!is_numeric(b)) fail(e.args[1]->range, "function 'log' needs numeric arguments");
    coerce(b, Type::Double);
    emit(Ins::Log);
    return Type::Double;
  }
  if (f == "multi") throw Error::unsupported("multi-objective queries (multi(...))");
  fail(e.range, "unknown function '" + f + "'" +
                    did_you_mean(f, {"min", "max", "floor", "ceil", "round", "pow", "mod", "log"}));
}

Type Compiler::gen(const ast::ExprPtr& ep) {
  const ast::Expr& e = *ep;
  switch (e.kind) {
    case ExprKind::Bool:
      emit(Ins::PushI, e.bool_value ? 1 : 0);
      return Type::Bool;
    case ExprKind::Int:
      emit(Ins::PushI, e.int_value);
      return Type::Int;
    case ExprKind::Double:
      code.push_back({Ins::PushD, 0, e.double_value});
      return Type::Double;
    case ExprKind::Ident: {
      if (scope_.variables) {
        auto it = scope_.variables->find(e.name);
        if (it != scope_.variables->end()) {
          emit(Ins::Load, it->second.index);
          return it->second.type;
        }
      }
      if (scope_.constants) {
        auto it = scope_.constants->find(e.name);
        if (it != scope_.constants->end()) {
          const Value& v = it->second;
          if (v.type == Type::Double)
            code.push_back({Ins::PushD, 0, v.d});
          else
            emit(Ins::PushI, v.i);
          return v.type;
        }
      }
      if (scope_.formulas) {
        auto it = scope_.formulas->find(e.name);
        if (it != scope_.formulas->end()) {
          for (const auto& n : expanding_)
            if (n == e.name) fail(e.range, "formula '" + e.name + "' is defined in terms of itself");
          expanding_.push_back(e.name);
          Type t = gen(it->second);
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
      Type a = gen(e.args[0]);
      if (e.op == Op::Not) {
        if (a != Type::Bool) fail(e.range, std::string("operator '!' needs a bool operand, found ") + ast::type_name(a));
        emit(Ins::Not);
        return Type::Bool;
      }
      if (!is_numeric(a)) fail(e.range, std::string("unary '-' needs a numeric operand, found ") + ast::type_name(a));
      emit(a == Type::Int ? Ins::NegI : Ins::NegD);
      return a;
    }
    case ExprKind::Binary: {
      switch (e.op) {
        case Op::And:
        case Op::Or:
        case Op::Implies: {
          Type a = gen(e.args[0]);
          if (a != Type::Bool) fail(e.args[0]->range, std::string("operator '") + ast::op_text(e.op) + "' needs bool operands, found " + ast::type_name(a));
          if (e.op == Op::Implies) emit(Ins::Not);
          size_t j = emit(e.op == Op::And ? Ins::JumpIfFalseKeep : Ins::JumpIfTrueKeep);
          emit(Ins::Pop);
          Type b = gen(e.args[1]);
          if (b != Type::Bool) fail(e.args[1]->range, std::string("operator '") + ast::op_text(e.op) + "' needs bool operands, found " + ast::type_name(b));
          patch(j);
          return Type::Bool;
        }
        case Op::Iff: {
          Type a = gen(e.args[0]);
          Type b = gen(e.args[1]);
          if (a != Type::Bool || b != Type::Bool) fail(e.range, "operator '<=>' needs bool operands");
          emit(Ins::Iff);
          return Type::Bool;
        }
        case Op::Eq:
        case Op::Neq: {
          std::vector<Instr> saved = code;
          Type a = gen(e.args[0]);
          Type b = gen(e.args[1]);
          if (a == Type::Bool && b == Type::Bool) {
            emit(e.op == Op::Eq ? Ins::EqI : Ins::NeqI);
            return Type::Bool;
          }
          if (a == Type::Bool || b == Type::Bool)
            fail(e.range, std::string("cannot compare ") + ast::type_name(a) + " with " + ast::type_name(b));
          code = std::move(saved);
          return numeric_binary(e);
        }
        default:
          return numeric_binary(e);
      }
    }
    case ExprKind::Ite: {
      Type c = gen(e.args[0]);
      if (c != Type::Bool) fail(e.args[0]->range, std::string("the condition of '? :' must be bool, found ") + ast::type_name(c));
      std::vector<Instr> saved = code;
      Type a = gen(e.args[1]);
      Type b = gen(e.args[2]);
      code = std::move(saved);
      Type r;
      if (a == Type::Bool && b == Type::Bool) r = Type::Bool;
      else if (is_numeric(a) && is_numeric(b)) r = (a == Type::Double || b == Type::Double) ? Type::Double : Type::Int;
      else fail(e.range, std::string("the branches of '? :' have incompatible types ") + ast::type_name(a) + " and " + ast::type_name(b));
      size_t jf = emit(Ins::JumpIfFalse);
      coerce(gen(e.args[1]), r);
      size_t jend = emit(Ins::Jump);
      patch(jf);
      coerce(gen(e.args[2]), r);
      patch(jend);
      return r;
    }
    case ExprKind::Call:
      return gen_call(e);
    default:
      fail(e.range, "a property operator (P, R, S, E, A, filter or a temporal operator) "
                    "cannot be used here");
  }
}

}  // namespace

std::optional<CompiledExpr> compile(const ast::ExprPtr& e, const Scope& scope, Diagnostics& diags,
                                    ast::Type expected, const char* what) {
  Compiler c(scope, diags);
  try {
    Type t = c.gen(e);
    if (expected == Type::Double && is_numeric(t)) {
      c.coerce(t, Type::Double);
      t = Type::Double;
    } else if (expected != Type::Unknown && expected != t) {
      c.fail(e->range, std::string(what) + " must be " + ast::type_name(expected) + ", found " +
                           ast::type_name(t));
    }
    return CompiledExpr(std::move(c.code), t, e->range);
  } catch (Fail&) {
    return std::nullopt;
  }
}

std::optional<Value> evaluate_constant(const ast::ExprPtr& e, const Scope& scope,
                                       Diagnostics& diags, ast::Type expected, const char* what) {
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
