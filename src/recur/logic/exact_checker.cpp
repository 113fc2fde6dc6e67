#include "recur/logic/exact_checker.h"

#include <algorithm>
#include <limits>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/lang/compile.h"
#include "recur/solve/exact/exact_solve.h"
#include "recur/solve/graph.h"

namespace recur::logic {

namespace {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::ExprPtr;
using lang::ast::MinMax;
using lang::ast::Op;
using lang::ast::Type;
using solve::Direction;
using solve::exact::QVec;

[[noreturn]] void unsupported(const std::string& what) {
  throw Error::unsupported(what + " in exact mode");
}

// Per state: a bool, or a rational with +Infinity marked (rewards).
struct ExactValues {
  Type type = Type::Double;
  Bitset truth;     // Bool
  QVec q;           // Int/Double
  Bitset infinite;  // Int/Double: +Infinity
};

class ExactChecker {
 public:
  ExactChecker(const model::Model& m, const model::ExactModel& ex, const lang::CheckedProgram& p,
               const PropertyContext& c)
      : m_(m), ex_(ex), view_{m, ex}, prog_(p), ctx_(c), n_(m.num_states()) {
    for (const auto& [k, v] : p.formulas) formulas_[k] = v;
    for (const auto& [k, v] : c.formulas) formulas_[k] = v;
    scope_.constants = &ctx_.constants;
    scope_.formulas = &formulas_;
    scope_.variables = &prog_.variable_refs;
    scope_.forbidden = &ctx_.undefined;
    scope_.exact = true;
    scope_.exact_constants = &ctx_.exact_constants;
  }

  PropertyResult check(const ExprPtr& e);

 private:
  [[noreturn]] void error(SourceRange r, const std::string& msg) const {
    Diagnostic d{Severity::Error, r, msg};
    throw Error::input(ctx_.source ? render(*ctx_.source, d) : "error: " + msg);
  }
  ExactValues eval(const ExprPtr& e);
  ExactValues eval_plain(const ExprPtr& e);
  Bitset eval_set(const ExprPtr& e);
  ExactValues eval_label(const Expr& e);
  ExactValues eval_prob(const Expr& e);
  ExactValues eval_reward(const Expr& e);
  ExactValues with_bound(const Expr& e, ExactValues v);
  ExactValues eval_filter(const Expr& e);
  ExactValues eval_ctl(const Expr& e);
  QVec bounded(const Expr& path, const Bitset& phi1, const Bitset& phi2, Direction dir);
  ExactValues combine(const Expr& e);
  Direction direction(const Expr& e, const char* op) const;
  Rational constant(const ExprPtr& e, const char* what);
  uint32_t upper_bound(const Expr& path);

  const model::Model& m_;
  const model::ExactModel& ex_;
  solve::exact::ExactView view_;
  const lang::CheckedProgram& prog_;
  const PropertyContext& ctx_;
  uint32_t n_;
  std::map<std::string, ExprPtr> formulas_;
  lang::Scope scope_;
  std::vector<std::string> refs_;
};

ExactValues numbers(QVec q, Bitset inf) {
  ExactValues v;
  v.q = std::move(q);
  v.infinite = std::move(inf);
  return v;
}

ExactValues bools(Bitset b) {
  ExactValues v;
  v.type = Type::Bool;
  v.truth = std::move(b);
  return v;
}

Direction ExactChecker::direction(const Expr& e, const char* op) const {
  if (e.minmax == MinMax::Min) return Direction::Min;
  if (e.minmax == MinMax::Max) return Direction::Max;
  if (!m_.is_nondeterministic()) return Direction::Max;
  if (e.relop) return (*e.relop == Op::Gt || *e.relop == Op::Ge) ? Direction::Min : Direction::Max;
  error(e.range, std::string("\"") + op + "=?\" needs \"" + op + "min=?\" or \"" + op +
                     "max=?\" for nondeterministic models");
}

Rational ExactChecker::constant(const ExprPtr& e, const char* what) {
  Diagnostics d;
  auto v = lang::evaluate_constant_exact(e, scope_, d, Type::Unknown, what);
  if (!v)
    error(d.all().empty() ? e->range : d.all().front().range,
          d.all().empty() ? "bad constant" : d.all().front().message);
  if (v->type == Type::Bool) error(e->range, std::string(what) + " must be a number");
  return v->as_rational();
}

// The largest step of a path formula bounded by `<=k` or `<k`; other bounds exit 3.
uint32_t ExactChecker::upper_bound(const Expr& path) {
  if (path.time.lower) unsupported("lower time bounds (>=k, >k, =k, [a,b])");
  Rational k = constant(path.time.upper, "a time bound");
  auto ki = k.to_int64();
  if (!ki) error(path.time.upper->range, "a time bound must be an integer");
  int64_t h = *ki - (path.time.upper_strict ? 1 : 0);
  if (h < 0) error(path.time.upper->range, "time bound must not be negative");
  if (h > 10000000) unsupported("time bounds above 10^7");
  return static_cast<uint32_t>(h);
}

// P(phi1 U[lo,hi] phi2): phi1 U<=hi-lo phi2 (or unbounded), then lo steps through phi1.
QVec ExactChecker::bounded(const Expr& path, const Bitset& phi1, const Bitset& phi2,
                           Direction dir) {
  auto step_of = [&](const ExprPtr& b, bool strict, int64_t shift) {
    Rational k = constant(b, "a time bound");
    auto ki = k.to_int64();
    if (!ki) error(b->range, "a time bound must be an integer");
    int64_t h = *ki + (strict ? shift : 0);
    if (h < 0) error(b->range, "time bound must not be negative");
    if (h > 10000000) unsupported("time bounds above 10^7");
    return static_cast<uint32_t>(h);
  };
  uint32_t lo = path.time.lower ? step_of(path.time.lower, path.time.lower_strict, 1) : 0;
  if (!path.time.upper) {
    QVec x = solve::exact::until(view_, phi1, phi2, dir);
    return solve::exact::bounded_until(view_, phi1, Bitset(n_), lo, dir, &x);
  }
  uint32_t hi = step_of(path.time.upper, path.time.upper_strict, -1);
  if (hi < lo) return QVec(n_);
  QVec x = solve::exact::bounded_until(view_, phi1, phi2, hi - lo, dir);
  if (lo == 0) return x;
  return solve::exact::bounded_until(view_, phi1, Bitset(n_), lo, dir, &x);
}

ExactValues ExactChecker::eval_ctl(const Expr& e) {
  const Expr& path = *e.args[0];
  const bool exists = e.kind == ExprKind::Exists;
  if (path.time.present()) unsupported("time-bounded CTL operators");
  Bitset all(n_, true);
  auto set = [&](size_t i) { return eval_set(path.args[i]); };
  // The graph algorithms of the double checker: no arithmetic, so exact as they are.
  switch (path.kind) {
    case ExprKind::Next:
      return bools(exists ? solve::exists_next(m_, set(0)) : solve::forall_next(m_, set(0)));
    case ExprKind::Finally:
      return bools(exists ? solve::exists_until(m_, all, set(0))
                          : solve::forall_until(m_, all, set(0)));
    case ExprKind::Until: {
      Bitset a = set(0), b = set(1);
      return bools(exists ? solve::exists_until(m_, a, b) : solve::forall_until(m_, a, b));
    }
    case ExprKind::Globally: {
      Bitset p = set(0);
      return bools(exists ? solve::exists_globally(m_, p) : ~solve::exists_until(m_, all, ~p));
    }
    case ExprKind::WeakUntil: {
      Bitset a = set(0), b = set(1);
      if (exists) return bools(solve::exists_until(m_, a, b) | solve::exists_globally(m_, a));
      return bools(~solve::exists_until(m_, a - b, ~(a | b)));
    }
    case ExprKind::Release: {
      Bitset a = set(0), b = set(1);
      if (exists) return bools(~solve::forall_until(m_, ~a, ~b));
      return bools(~solve::exists_until(m_, ~a, ~b));
    }
    default:
      if (!lang::has_property_operators(e.args[0])) return eval(e.args[0]);
      unsupported("CTL* inside E/A");
  }
}

ExactValues ExactChecker::eval_plain(const ExprPtr& e) {
  Diagnostics d;
  auto c = lang::compile(e, scope_, d);
  if (!c) {
    const auto& first = d.all().front();
    error(first.range, first.message);
  }
  ExactValues v;
  v.type = c->type();
  const size_t nv = m_.variable_names.size();
  if (v.type == Type::Bool)
    v.truth = Bitset(n_);
  else {
    v.q.assign(n_, Rational());
    v.infinite = Bitset(n_);
  }
  try {
    std::optional<lang::ExactValue> same;
    if (c->is_constant()) same = c->eval_exact({});
    std::vector<int32_t> vals(nv);
    for (uint32_t s = 0; s < n_; ++s) {
      if (!same) m_.valuations.unpack(s, vals);
      lang::ExactValue x = same ? *same : c->eval_exact(vals);
      if (v.type == Type::Bool)
        v.truth.set(s, x.i != 0);
      else
        v.q[s] = x.as_rational();
    }
  } catch (const lang::EvalError& err) {
    error(e->range, err.message);
  }
  return v;
}

Bitset ExactChecker::eval_set(const ExprPtr& e) {
  ExactValues v = eval(e);
  if (v.type != Type::Bool)
    error(e->range,
          std::string("expected a bool (state formula), found ") + lang::ast::type_name(v.type));
  return v.truth;
}

ExactValues ExactChecker::eval_label(const Expr& e) {
  auto it = m_.labels.find(e.name);
  if (it != m_.labels.end() &&
      (e.name == "init" || e.name == "deadlock" || prog_.label_index(e.name) >= 0))
    return bools(it->second);
  auto fl = ctx_.labels.find(e.name);
  if (fl != ctx_.labels.end()) return eval(fl->second);
  auto pr = ctx_.properties.find(e.name);
  if (pr != ctx_.properties.end()) {
    if (std::count(refs_.begin(), refs_.end(), e.name))
      error(e.range, "property \"" + e.name + "\" refers to itself");
    refs_.push_back(e.name);
    ExactValues v = eval(pr->second);
    refs_.pop_back();
    return v;
  }
  std::vector<std::string> names{"init", "deadlock"};
  for (const auto& [k, v] : m_.labels) names.push_back(k);
  for (const auto& [k, v] : ctx_.labels) names.push_back(k);
  error(e.range, "unknown label \"" + e.name + "\"" + did_you_mean(e.name, names));
}

ExactValues ExactChecker::with_bound(const Expr& e, ExactValues v) {
  if (!e.relop) return v;
  Rational b = constant(e.bound, "a probability or reward bound");
  Bitset out(n_);
  for (uint32_t s = 0; s < n_; ++s) {
    bool inf = v.infinite.size() && v.infinite.test(s);
    const Rational& x = v.q[s];
    bool holds = false;
    switch (*e.relop) {
      case Op::Lt:
        holds = !inf && x < b;
        break;
      case Op::Le:
        holds = !inf && x <= b;
        break;
      case Op::Gt:
        holds = inf || x > b;
        break;
      case Op::Ge:
        holds = inf || x >= b;
        break;
      default:
        error(e.range, "bad comparison in a bound");
    }
    out.set(s, holds);
  }
  return bools(std::move(out));
}

ExactValues ExactChecker::eval_prob(const Expr& e) {
  if (m_.type == model::ModelType::Pomdp) unsupported("POMDPs");
  Direction dir = direction(e, "P");
  auto flip = [](Direction d) { return d == Direction::Min ? Direction::Max : Direction::Min; };
  auto complement = [](QVec q) {
    for (auto& x : q) x = Rational(1) - x;
    return q;
  };
  const Expr& path = *e.args[0];
  auto set = [&](size_t i) { return eval_set(path.args[i]); };
  Bitset all(n_, true);
  QVec q;
  switch (path.kind) {
    case ExprKind::Next:
      if (path.time.present()) unsupported("time-bounded X");
      q = solve::exact::next(view_, set(0), dir);
      break;
    case ExprKind::Finally:
    case ExprKind::Until: {
      Bitset phi1 = path.kind == ExprKind::Until ? set(0) : all;
      Bitset phi2 = set(path.kind == ExprKind::Until ? 1 : 0);
      q = path.time.present() ? bounded(path, phi1, phi2, dir)
                              : solve::exact::until(view_, phi1, phi2, dir);
      break;
    }
    case ExprKind::Globally: {
      // G phi = not F not phi, optimised the other way.
      Bitset bad = ~set(0);
      q = complement(path.time.present() ? bounded(path, all, bad, flip(dir))
                                         : solve::exact::until(view_, all, bad, flip(dir)));
      break;
    }
    case ExprKind::WeakUntil:
    case ExprKind::Release: {
      if (path.time.present()) unsupported("time-bounded W and R");
      // a W b = not (!b U (!a & !b)); a R b = not (!a U !b).
      Bitset a = set(0), b = set(1);
      q = path.kind == ExprKind::WeakUntil
              ? complement(solve::exact::until(view_, ~b, ~a & ~b, flip(dir)))
              : complement(solve::exact::until(view_, ~a, ~b, flip(dir)));
      break;
    }
    default:
      unsupported("this path formula inside P (LTL)");
  }
  return with_bound(e, numbers(std::move(q), Bitset(n_)));
}

ExactValues ExactChecker::eval_reward(const Expr& e) {
  if (m_.type == model::ModelType::Pomdp) unsupported("POMDPs");
  Direction dir = direction(e, "R");
  int r = -1;
  if (!e.name.empty()) {
    r = m_.reward_index(e.name);
    if (r < 0) error(e.range, "unknown reward structure \"" + e.name + "\"");
  } else if (e.reward_index) {
    auto k = constant(e.reward_index, "a reward structure index").to_int64();
    r = k ? static_cast<int>(*k) - 1 : -1;
    if (r < 0 || r >= static_cast<int>(m_.rewards.size()))
      error(e.reward_index->range, "reward structure does not exist");
  } else {
    if (m_.rewards.empty()) error(e.range, "the model has no reward structure");
    r = 0;
  }
  const model::ExactRewards& rew = ex_.rewards[static_cast<size_t>(r)];
  const Expr& path = *e.args[0];
  ExactValues v;
  switch (path.kind) {
    case ExprKind::Finally: {
      if (path.time.present()) unsupported("time-bounded F inside R");
      auto res =
          solve::exact::reach_reward(view_, rew.state, rew.choice, eval_set(path.args[0]), dir);
      v = numbers(std::move(res.value), std::move(res.infinite));
      break;
    }
    case ExprKind::Cumul:
      if (!path.time.upper) unsupported("total reward R[C]");
      v = numbers(
          solve::exact::cumulative_reward(view_, rew.state, rew.choice, upper_bound(path), dir),
          Bitset(n_));
      break;
    case ExprKind::Inst: {
      uint32_t k = upper_bound(path);
      v = numbers(solve::exact::instantaneous_reward(view_, rew.state, k, dir), Bitset(n_));
      break;
    }
    default:
      unsupported(path.kind == ExprKind::SteadyRew ? "long-run rewards R[S]"
                                                   : "co-safe LTL rewards");
  }
  return with_bound(e, std::move(v));
}

// filter(op, prop, states): the result is the same in every state.
ExactValues ExactChecker::eval_filter(const Expr& e) {
  const std::string& op = e.name;
  Bitset states = e.args.size() > 1 ? eval_set(e.args[1]) : Bitset(n_, true);
  ExactValues prop = eval(e.args[0]);
  std::vector<uint32_t> idx = states.indices();
  const bool num = prop.type != Type::Bool;
  auto need = [&](bool want_num) {
    if (num != want_num)
      error(e.range,
            "filter(" + op + ", ...) needs a " + (want_num ? "numeric" : "bool") + " property");
  };
  auto inf = [&](uint32_t s) { return num && prop.infinite.size() && prop.infinite.test(s); };
  if (idx.empty() && op != "count" && op != "sum" && op != "+" && op != "forall" && op != "&" &&
      op != "exists" && op != "|")
    error(e.range, "filter(" + op + ", ...) over an empty set of states");
  auto constant_number = [&](const Rational& x, bool infinite, Type t) {
    ExactValues v = numbers(QVec(n_, x), Bitset(n_, infinite));
    v.type = t;
    return v;
  };
  if (op == "forall" || op == "&" || op == "exists" || op == "|") {
    need(false);
    bool all = op == "forall" || op == "&";
    bool r = all;
    for (uint32_t s : idx) r = all ? r && prop.truth.test(s) : r || prop.truth.test(s);
    return bools(Bitset(n_, r));
  }
  if (op == "count") {
    need(false);
    int64_t c = 0;
    for (uint32_t s : idx) c += prop.truth.test(s);
    return constant_number(Rational(c), false, Type::Int);
  }
  if (op == "state" || op == "first") {
    if (op == "state" && idx.size() != 1)
      error(e.range, "filter(state, ...) needs exactly one state, but " +
                         std::to_string(idx.size()) + " satisfy the filter");
    uint32_t s = idx.front();
    if (!num) return bools(Bitset(n_, prop.truth.test(s)));
    return constant_number(prop.q[s], inf(s), prop.type);
  }
  if (op == "min" || op == "max") {
    need(true);
    uint32_t best = idx.front();
    for (uint32_t s : idx) {
      if (inf(best) || inf(s)) {
        if (op == "min" ? inf(best) && !inf(s) : inf(s)) best = s;
      } else if (op == "min" ? prop.q[s] < prop.q[best] : prop.q[s] > prop.q[best]) {
        best = s;
      }
    }
    return constant_number(prop.q[best], inf(best), prop.type);
  }
  if (op == "sum" || op == "+" || op == "avg") {
    need(true);
    Rational sum;
    bool infinite = false;
    for (uint32_t s : idx) {
      infinite = infinite || inf(s);
      if (!inf(s)) sum += prop.q[s];
    }
    if (op == "avg")
      return constant_number(
          infinite ? Rational() : sum / Rational(static_cast<int64_t>(idx.size())), infinite,
          Type::Double);
    return constant_number(sum, infinite, prop.type);
  }
  unsupported("filter(" + op + ", ...)");
}

// Operators over evaluated operands, state by state (PRISM's arithmetic on results).
ExactValues ExactChecker::combine(const Expr& e) {
  std::vector<ExactValues> a;
  for (const auto& x : e.args) a.push_back(eval(x));
  auto any_inf = [&](uint32_t s) {
    for (const auto& v : a)
      if (v.type != Type::Bool && v.infinite.size() && v.infinite.test(s)) return true;
    return false;
  };
  auto is_num = [](const ExactValues& v) { return v.type != Type::Bool; };
  ExactValues out;
  if (e.kind == ExprKind::Ite) {
    if (a[0].type != Type::Bool) error(e.range, "the condition of '? :' must be bool");
    if (is_num(a[1]) != is_num(a[2]))
      error(e.range, "the branches of '? :' have incompatible types");
    out = a[1];
    if (is_num(a[1])) {
      out.type = a[1].type == Type::Int && a[2].type == Type::Int ? Type::Int : Type::Double;
      for (uint32_t s = 0; s < n_; ++s)
        if (!a[0].truth.test(s)) {
          out.q[s] = a[2].q[s];
          out.infinite.set(s, a[2].infinite.test(s));
        }
    } else {
      out.truth = (a[0].truth & a[1].truth) | (~a[0].truth & a[2].truth);
    }
    return out;
  }
  for (const auto& v : a)
    if (!is_num(v)) unsupported("this operator over property results");
  for (uint32_t s = 0; s < n_; ++s)
    if (any_inf(s)) unsupported("arithmetic with an infinite result");
  bool ints =
      std::all_of(a.begin(), a.end(), [](const ExactValues& v) { return v.type == Type::Int; });
  if (e.kind == ExprKind::Unary && e.op == Op::Neg) {
    out = a[0];
    for (auto& x : out.q) x = -x;
    return out;
  }
  if (e.kind == ExprKind::Call && (e.name == "min" || e.name == "max")) {
    out = a[0];
    out.type = ints ? Type::Int : Type::Double;
    for (size_t k = 1; k < a.size(); ++k)
      for (uint32_t s = 0; s < n_; ++s)
        if (e.name == "min" ? a[k].q[s] < out.q[s] : a[k].q[s] > out.q[s]) out.q[s] = a[k].q[s];
    return out;
  }
  if (e.kind == ExprKind::Call && (e.name == "floor" || e.name == "ceil" || e.name == "round") &&
      a.size() == 1) {
    out = a[0];
    out.type = Type::Int;
    for (auto& x : out.q)
      x = e.name == "floor"  ? x.floor()
          : e.name == "ceil" ? x.ceil()
                             : (x + Rational(1, 2)).floor();
    return out;
  }
  if (e.kind != ExprKind::Binary) unsupported("this function over property results");
  Bitset truth(n_);
  out = numbers(QVec(n_), Bitset(n_));
  out.type = ints && e.op != Op::Div ? Type::Int : Type::Double;
  for (uint32_t s = 0; s < n_; ++s) {
    const Rational &x = a[0].q[s], &y = a[1].q[s];
    switch (e.op) {
      case Op::Add:
        out.q[s] = x + y;
        break;
      case Op::Sub:
        out.q[s] = x - y;
        break;
      case Op::Mul:
        out.q[s] = x * y;
        break;
      case Op::Div:
        if (y.is_zero()) unsupported("division by zero over property results");
        out.q[s] = x / y;
        break;
      case Op::Eq:
        truth.set(s, x == y);
        break;
      case Op::Neq:
        truth.set(s, x != y);
        break;
      case Op::Lt:
        truth.set(s, x < y);
        break;
      case Op::Le:
        truth.set(s, x <= y);
        break;
      case Op::Gt:
        truth.set(s, x > y);
        break;
      case Op::Ge:
        truth.set(s, x >= y);
        break;
      default:
        unsupported("this operator over property results");
    }
  }
  if (e.op == Op::Eq || e.op == Op::Neq || e.op == Op::Lt || e.op == Op::Le || e.op == Op::Gt ||
      e.op == Op::Ge)
    return bools(std::move(truth));
  return out;
}

ExactValues ExactChecker::eval(const ExprPtr& ep) {
  const Expr& e = *ep;
  if (!lang::has_property_operators(ep)) return eval_plain(ep);
  switch (e.kind) {
    case ExprKind::Label:
      return eval_label(e);
    case ExprKind::Prob:
      return eval_prob(e);
    case ExprKind::Reward:
      return eval_reward(e);
    case ExprKind::Ident: {
      auto f = formulas_.find(e.name);
      if (f != formulas_.end()) return eval(f->second);
      return eval_plain(ep);
    }
    case ExprKind::Unary:
      if (e.op == Op::Not) {
        Bitset a = eval_set(e.args[0]);
        return bools(~a);
      }
      return combine(e);
    case ExprKind::Binary:
      if (e.op == Op::And || e.op == Op::Or || e.op == Op::Implies || e.op == Op::Iff) {
        Bitset a = eval_set(e.args[0]), b = eval_set(e.args[1]);
        switch (e.op) {
          case Op::And:
            return bools(a & b);
          case Op::Or:
            return bools(a | b);
          case Op::Implies:
            return bools(~a | b);
          default:
            return bools((a & b) | (~a & ~b));
        }
      }
      return combine(e);
    case ExprKind::Ite:
      return combine(e);
    case ExprKind::Filter:
      return eval_filter(e);
    case ExprKind::Exists:
    case ExprKind::Forall:
      return eval_ctl(e);
    default:
      break;
  }
  switch (e.kind) {
    case ExprKind::Steady:
      unsupported("steady-state probabilities (S)");
    case ExprKind::Next:
    case ExprKind::Until:
    case ExprKind::Finally:
    case ExprKind::Globally:
    case ExprKind::WeakUntil:
    case ExprKind::Release:
      unsupported("LTL path formulas (temporal operators nested inside P or R)");
    case ExprKind::Cumul:
    case ExprKind::Inst:
    case ExprKind::SteadyRew:
      error(e.range, "a path formula must be inside P[ ], R[ ], E[ ] or A[ ]");
    case ExprKind::Call:
      if (e.name == "multi") unsupported("multi-objective queries (multi(...))");
      return combine(e);
    default:
      unsupported("arithmetic over property results");
  }
}

PropertyResult ExactChecker::check(const ExprPtr& e) {
  Timer timer;
  ExactValues v = eval(e);
  PropertyResult res;
  const auto& init = m_.initial_states;
  if (v.type == Type::Bool) {
    bool all = true;
    for (uint32_t s : init) all = all && v.truth.test(s);
    res.value = all;
  } else {
    uint32_t s0 = init.front();
    auto same = [&](uint32_t s) {
      bool i0 = v.infinite.size() && v.infinite.test(s0),
           i1 = v.infinite.size() && v.infinite.test(s);
      return i0 == i1 && (i0 || v.q[s] == v.q[s0]);
    };
    for (uint32_t s : init)
      if (!same(s)) unsupported("several initial states with different values");
    if (v.infinite.size() && v.infinite.test(s0)) {
      res.value = std::numeric_limits<double>::infinity();
      res.exact = "Infinity";
    } else {
      res.value = v.q[s0].to_double();
      res.exact = v.q[s0].to_string();
    }
    res.is_int = v.type == Type::Int;
  }
  res.seconds = timer.seconds();
  return res;
}

}  // namespace

PropertyResult check_property_exact(const model::Model& model, const model::ExactModel& exact,
                                    const lang::CheckedProgram& prog, const PropertyContext& ctx,
                                    const lang::ast::ExprPtr& expr, const EngineOptions& opts) {
  if (opts.want_strategy) unsupported("strategy export");
  ExactChecker c(model, exact, prog, ctx);
  return c.check(expr);
}

}  // namespace recur::logic
