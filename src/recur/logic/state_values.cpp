// Values per state and the operations on them that need no solver: PRISM's filters and the
// pointwise arithmetic and logic over property results (`1 - P=?[..]`, `P>0.5[..] & x=1`).
#include "recur/logic/state_values.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/base/huge_vector.h"

namespace recur::logic {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::Op;
using lang::ast::Type;

namespace {
// Calls the caller's error reporter, which throws; the throw here only tells the compiler.
[[noreturn]] void fail(const ErrorFn& report, SourceRange r, const std::string& msg) {
  report(r, msg);
  throw Error::internal(msg);
}
}  // namespace

Values bool_values(const Bitset& b) {
  Values v;
  v.type = Type::Bool;
  assign_huge(v.v, b.size(), 0.0);
  for (uint32_t i = b.first(); i < b.size(); i = b.next(i + 1)) v.v[i] = 1.0;
  return v;
}

Bitset to_set(const Values& v) {
  Bitset b(static_cast<uint32_t>(v.v.size()));
  for (uint32_t i = 0; i < v.v.size(); ++i)
    if (v.v[i] != 0) b.set(i);
  return b;
}

Values numbers(std::vector<double> x) {
  Values v;
  v.type = Type::Double;
  v.v = std::move(x);
  return v;
}

bool compare(double x, Op op, double bound) {
  switch (op) {
    case Op::Lt: return x < bound;
    case Op::Le: return x <= bound;
    case Op::Gt: return x > bound;
    case Op::Ge: return x >= bound;
    default: return false;
  }
}

Values apply_filter(const Expr& e, const Values& prop, const Bitset& states, uint32_t n_, const ErrorFn& error) {
  const std::string& op = e.name;
  if (states.none() && op != "count" && op != "sum" && op != "+" && op != "forall" &&
      op != "&" && op != "exists" && op != "|")
    fail(error, e.range, "filter(" + op + ", ...) over an empty set of states");
  std::vector<uint32_t> idx = states.indices();
  Values out;
  out.v.assign(n_, 0.0);
  auto fill = [&](double x, Type t) {
    std::fill(out.v.begin(), out.v.end(), x);
    out.type = t;
  };
  if (prop.is_bounds) {
    if (op == "state" || op == "first" || op == "min" || op == "max" || op == "avg" || op == "sum") {
      out = prop;
      return out;
    }
  }
  auto need_bool = [&]() {
    if (prop.type != Type::Bool) fail(error, e.range, "filter(" + op + ", ...) needs a bool property");
  };
  auto need_num = [&]() {
    if (prop.type == Type::Bool) fail(error, e.range, "filter(" + op + ", ...) needs a numeric property");
  };
  if (op == "min" || op == "max") {
    need_num();
    double x = op == "min" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (uint32_t s : idx) x = op == "min" ? std::min(x, prop.v[s]) : std::max(x, prop.v[s]);
    fill(x, prop.type);
  } else if (op == "argmin" || op == "argmax") {
    need_num();
    double x = op == "argmin" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (uint32_t s : idx) x = op == "argmin" ? std::min(x, prop.v[s]) : std::max(x, prop.v[s]);
    out.type = Type::Bool;
    for (uint32_t s : idx) out.v[s] = prop.v[s] == x ? 1 : 0;
  } else if (op == "count") {
    need_bool();
    double c = 0;
    for (uint32_t s : idx) c += prop.v[s] != 0;
    fill(c, Type::Int);
  } else if (op == "sum" || op == "+") {
    need_num();
    double c = 0;
    for (uint32_t s : idx) c += prop.v[s];
    fill(c, prop.type);
  } else if (op == "avg") {
    need_num();
    double c = 0;
    for (uint32_t s : idx) c += prop.v[s];
    fill(c / static_cast<double>(idx.size()), Type::Double);
  } else if (op == "first") {
    fill(prop.v[idx.front()], prop.type);
  } else if (op == "state") {
    if (idx.size() != 1)
      fail(error, e.range, "filter(state, ...) needs exactly one state, but " + std::to_string(idx.size()) + " satisfy the filter");
    fill(prop.v[idx.front()], prop.type);
  } else if (op == "range") {
    need_num();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (uint32_t s : idx) {
      lo = std::min(lo, prop.v[s]);
      hi = std::max(hi, prop.v[s]);
    }
    out.is_bounds = true;
    out.bounds = {lo, hi};
    fill(lo, Type::Double);
  } else if (op == "forall" || op == "&") {
    need_bool();
    bool all = true;
    for (uint32_t s : idx) all &= prop.v[s] != 0;
    fill(all ? 1 : 0, Type::Bool);
  } else if (op == "exists" || op == "|") {
    need_bool();
    bool any = false;
    for (uint32_t s : idx) any |= prop.v[s] != 0;
    fill(any ? 1 : 0, Type::Bool);
  } else if (op == "print" || op == "printall") {
    throw Error::unsupported("filter(" + op + ", ...)");
  } else {
    fail(error, e.range, "unknown filter operator '" + op + "'" +
                       did_you_mean(op, {"min", "max", "argmin", "argmax", "count", "sum", "avg", "first",
                                         "range", "forall", "exists", "state", "print", "printall"}));
  }
  return out;
}

Values combine_pointwise(const Expr& e, const std::vector<Values>& a, uint32_t n_, const ErrorFn& error) {
  // Pointwise arithmetic/logic over per-state values (when an operand needed the solver).
  for (const auto& x : a)
    if (x.is_bounds) throw Error::unsupported("arithmetic over POMDP bounds");
  Values out;
  out.v.resize(n_);
  auto isnum = [](Type t) { return t == Type::Int || t == Type::Double; };
  switch (e.kind) {
    case ExprKind::Unary:
      if (e.op == Op::Not) {
        if (a[0].type != Type::Bool) fail(error, e.range, "operator '!' needs a bool operand");
        out.type = Type::Bool;
        for (uint32_t s = 0; s < n_; ++s) out.v[s] = a[0].v[s] == 0;
      } else {
        if (!isnum(a[0].type)) fail(error, e.range, "unary '-' needs a numeric operand");
        out.type = a[0].type;
        for (uint32_t s = 0; s < n_; ++s) out.v[s] = -a[0].v[s];
      }
      return out;
    case ExprKind::Binary: {
      Type ta = a[0].type, tb = a[1].type;
      bool logic = e.op == Op::And || e.op == Op::Or || e.op == Op::Implies || e.op == Op::Iff;
      if (logic && (ta != Type::Bool || tb != Type::Bool))
        fail(error, e.range, std::string("operator '") + lang::ast::op_text(e.op) + "' needs bool operands");
      bool rel = e.op == Op::Lt || e.op == Op::Le || e.op == Op::Gt || e.op == Op::Ge;
      bool eq = e.op == Op::Eq || e.op == Op::Neq;
      if ((rel || (!logic && !eq)) && (!isnum(ta) || !isnum(tb)))
        fail(error, e.range, std::string("operator '") + lang::ast::op_text(e.op) + "' needs numeric operands");
      if (eq && ((ta == Type::Bool) != (tb == Type::Bool)))
        fail(error, e.range, "cannot compare a bool with a number");
      out.type = logic || rel || eq ? Type::Bool
                 : (e.op == Op::Div || ta == Type::Double || tb == Type::Double) ? Type::Double
                                                                                : Type::Int;
      for (uint32_t s = 0; s < n_; ++s) {
        double x = a[0].v[s], y = a[1].v[s];
        double r = 0;
        switch (e.op) {
          case Op::And: r = (x != 0) && (y != 0); break;
          case Op::Or: r = (x != 0) || (y != 0); break;
          case Op::Implies: r = (x == 0) || (y != 0); break;
          case Op::Iff: r = (x != 0) == (y != 0); break;
          case Op::Eq: r = x == y; break;
          case Op::Neq: r = x != y; break;
          case Op::Lt: r = x < y; break;
          case Op::Le: r = x <= y; break;
          case Op::Gt: r = x > y; break;
          case Op::Ge: r = x >= y; break;
          case Op::Add: r = x + y; break;
          case Op::Sub: r = x - y; break;
          case Op::Mul: r = x * y; break;
          case Op::Div: r = x / y; break;
          default: break;
        }
        out.v[s] = r;
      }
      return out;
    }
    case ExprKind::Ite: {
      if (a[0].type != Type::Bool) fail(error, e.range, "the condition of '? :' must be bool");
      out.type = a[1].type == a[2].type ? a[1].type : Type::Double;
      for (uint32_t s = 0; s < n_; ++s) out.v[s] = a[0].v[s] != 0 ? a[1].v[s] : a[2].v[s];
      return out;
    }
    case ExprKind::Call: {
      const std::string& f = e.name;
      bool all_int = std::all_of(a.begin(), a.end(), [](const Values& x) { return x.type == Type::Int; });
      for (uint32_t s = 0; s < n_; ++s) {
        double r = 0;
        if (f == "min" || f == "max") {
          r = a[0].v[s];
          for (size_t k = 1; k < a.size(); ++k) r = f == "min" ? std::min(r, a[k].v[s]) : std::max(r, a[k].v[s]);
        } else if (f == "floor") r = std::floor(a[0].v[s]);
        else if (f == "ceil") r = std::ceil(a[0].v[s]);
        else if (f == "round") r = std::floor(a[0].v[s] + 0.5);
        else if (f == "pow" && a.size() == 2) r = std::pow(a[0].v[s], a[1].v[s]);
        else if (f == "log" && a.size() == 2) r = std::log(a[0].v[s]) / std::log(a[1].v[s]);
        else if (f == "mod" && a.size() == 2) {
          double y = a[1].v[s];
          if (y == 0) fail(error, e.range, "division by zero in mod");
          r = std::fmod(a[0].v[s], y);
          if (r < 0) r += std::fabs(y);
        } else fail(error, e.range, "unknown function '" + f + "' over property results");
        out.v[s] = r;
      }
      out.type = (f == "floor" || f == "ceil" || f == "round" || f == "mod") ? Type::Int
                 : (f == "log") ? Type::Double
                 : all_int ? Type::Int : Type::Double;
      return out;
    }
    default:
      fail(error, e.range, "unexpected expression");
  }
}

}  // namespace recur::logic
