// Property checking by recursion on the formula, as PRISM's StateModelChecker does: state
// formulas evaluate to a value per state; P, R, S, E and A call the solvers on the sets their
// operands denote; filters reduce to one value. Semantics follow PRISM, including MDP
// thresholds (P>=p means "for all strategies": Pmin), qualitative thresholds (P>0, P>=1)
// decided by graph algorithms, and G/W/R via the complement of an until.
#include "recur/logic/checker.h"

#include "recur/logic/state_values.h"
#include "recur/logic/multi_objective.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>

#include "recur/base/edit_distance.h"
#include "recur/base/huge_vector.h"
#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/lang/compile.h"
#include "recur/logic/ltl/ltl_check.h"
#include "recur/logic/state_values.h"
#include "recur/solve/bounded_ctl.h"
#include "recur/solve/graph.h"
#include "recur/solve/pomdp/fixed_grid.h"
#include "recur/solve/reach.h"
#include "recur/solve/reward.h"
#include "recur/solve/scc.h"
#include "recur/solve/steady.h"

namespace recur::logic {

namespace {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::ExprPtr;
using lang::ast::MinMax;
using lang::ast::Op;
using lang::ast::Type;
using solve::Direction;

constexpr double kInfinityBound = std::numeric_limits<double>::infinity();


class Checker {
 public:
  Checker(const model::Model& m, const lang::CheckedProgram& p, const PropertyContext& c,
          const EngineOptions& o, const std::vector<uint32_t>& disc)
      : m_(m), prog_(p), ctx_(c), opts_(o), discovery_(disc), n_(m.num_states()) {
    for (const auto& [k, v] : p.formulas) formulas_[k] = v;
    for (const auto& [k, v] : c.formulas) formulas_[k] = v;
    scope_.constants = &ctx_.constants;
    scope_.formulas = &formulas_;
    scope_.variables = &prog_.variable_refs;
    scope_.forbidden = &ctx_.undefined;
  }

  PropertyResult check(const ExprPtr& e);

 private:
  ErrorFn error_fn() const {
    return [this](SourceRange r, const std::string& msg) { error(r, msg); };
  }
  [[noreturn]] void error(SourceRange r, const std::string& msg) const {
    Diagnostic d{Severity::Error, r, msg};
    throw Error::input(ctx_.source ? render(*ctx_.source, d) : "error: " + msg);
  }
  Values eval(const ExprPtr& e);
  Bitset eval_set(const ExprPtr& e);
  Values eval_plain(const ExprPtr& e);
  Values eval_prob(const Expr& e);
  Values eval_reward(const Expr& e);
  Values eval_steady(const Expr& e);
  Values eval_ctl(const Expr& e);
  Values eval_filter(const Expr& e);
  Values eval_label(const Expr& e);
  Values combine(const Expr& e, const std::vector<Values>& args);
  Direction direction(const Expr& e, const char* op);
  int64_t const_int(const ExprPtr& e, const char* what);
  double const_double(const ExprPtr& e);
  void bounds_of(const Expr& path, uint32_t& lo, uint32_t& hi);
  void check_path_bounds(const Expr& path);
  UndecidedThreshold undecided_threshold(const Expr& e, const solve::Solution& sol,
                                         double b) const;
  Values eval_bounded_ctl(const Expr& path, bool exists);
  void check_non_negative(const model::RewardStructure& rew, const Expr& e);
  std::string state_text(uint32_t s) const;
  std::string source_text(const ExprPtr& x) const;
  Values pomdp_query(const Expr& e, bool reward);
  void note_solution(const solve::Solution& s, bool top);
  std::optional<Values> eval_recurrence(const Expr& e, Direction dir, const ExprPtr& path);
  Values threshold(const Expr& e, const std::function<solve::Solution(const solve::SolveOptions&)>& run,
                   solve::SolveOptions so, bool top);

  const model::Model& m_;
  const lang::CheckedProgram& prog_;
  const PropertyContext& ctx_;
  const EngineOptions& opts_;
  const std::vector<uint32_t>& discovery_;
  uint32_t n_;
  std::map<std::string, ExprPtr> formulas_;
  lang::Scope scope_;
  std::vector<std::string> refs_;  // property references being evaluated (cycle check)
  int depth_ = 0;                  // nesting depth of P/R operators (0 = top)
  // POMDP: the state whose point belief a query is solved from (PRISM's single state of
  // interest, set by a filter); kNoState: the first initial state.
  uint32_t pomdp_start_ = solve::kNoState;
  PropertyResult result_;
};

// A temporal operator not shielded by P/R/S/E/A marks an LTL (or CTL*) path formula.
using ltl::has_temporal;
inline bool has_bare_temporal(const ExprPtr& e) { return has_temporal(e); }

bool is_const_bool(const ExprPtr& e, bool v) { return e->kind == ExprKind::Bool && e->bool_value == v; }

// Removes `& true`, `| false` and double negation around path formulas, so that
// `(F goal) & true` is recognised as `F goal`.
ExprPtr simplify(const ExprPtr& e) {
  if (!e) return e;
  if (e->kind == ExprKind::Binary && (e->op == Op::And || e->op == Op::Or)) {
    ExprPtr a = simplify(e->args[0]), b = simplify(e->args[1]);
    bool unit = e->op == Op::And;  // true is the unit of &, false of |
    if (is_const_bool(a, unit)) return b;
    if (is_const_bool(b, unit)) return a;
    if (a == e->args[0] && b == e->args[1]) return e;
    auto c = std::make_shared<Expr>(*e);
    c->args = {a, b};
    return c;
  }
  if (e->kind == ExprKind::Unary && e->op == Op::Not && e->args[0]->kind == ExprKind::Unary &&
      e->args[0]->op == Op::Not)
    return simplify(e->args[0]->args[0]);
  return e;
}


// 1 - p turns the bounds [l, u] of p into [1 - u, 1 - l].
void flip_bounds(solve::Solution& sol) {
  std::swap(sol.lower, sol.upper);
  for (auto& y : sol.lower) y = 1.0 - y;
  for (auto& y : sol.upper) y = 1.0 - y;
}

void Checker::note_solution(const solve::Solution& s, bool top) {
  if (s.stats.unverified) result_.unverified = true;
  if (!s.stats.converged)
    result_.warnings.push_back("warning: iterative method did not converge within " +
                               std::to_string(s.stats.iterations) +
                               " iterations (residual " + std::to_string(s.stats.residual) +
                               "); raise --max-iters");
  if (top && !s.choices.empty()) result_.strategy = s.choices;
}

int64_t Checker::const_int(const ExprPtr& e, const char* what) {
  Diagnostics d;
  auto v = lang::evaluate_constant(e, scope_, d, Type::Unknown, what);
  if (!v) error(d.all().empty() ? e->range : d.all().front().range,
                d.all().empty() ? "bad constant" : d.all().front().message);
  if (v->type == Type::Double) {
    if (v->d != std::floor(v->d)) error(e->range, std::string(what) + " must be an integer for a discrete-time model");
    return static_cast<int64_t>(v->d);
  }
  if (v->type == Type::Bool) error(e->range, std::string(what) + " must be a number");
  return v->i;
}

double Checker::const_double(const ExprPtr& e) {
  Diagnostics d;
  auto v = lang::evaluate_constant(e, scope_, d, Type::Double, "a probability or reward bound");
  if (!v) error(d.all().empty() ? e->range : d.all().front().range,
                d.all().empty() ? "bad constant" : d.all().front().message);
  return v->as_double();
}

void Checker::bounds_of(const Expr& p, uint32_t& lo, uint32_t& hi) {
  lo = 0;
  hi = solve::kUnbounded;
  if (p.time.lower) {
    int64_t l = const_int(p.time.lower, "a time bound");
    if (p.time.lower_strict) ++l;
    if (l < 0) error(p.time.lower->range, "time bound must not be negative");
    lo = static_cast<uint32_t>(l);
  }
  if (p.time.upper) {
    int64_t h = const_int(p.time.upper, "a time bound");
    if (p.time.upper_strict) --h;
    if (h < 0) error(p.time.upper->range, "time bound must not be negative");
    hi = static_cast<uint32_t>(h);
  }
  // PRISM refuses an interval without a step in it ("Empty bound in ...").
  if (lo > hi)
    error(p.range, "empty time bound [" + std::to_string(lo) + "," + std::to_string(hi) +
                       "]: no step lies in it");
}

// PRISM's validity rules for bounds on temporal operators (PropertiesSemanticCheck and
// CheckValid): X takes none, and W takes no lower bound.
void Checker::check_path_bounds(const Expr& p) {
  if (p.kind == ExprKind::Next && p.time.present())
    error(p.range, "bounds cannot be attached to the X operator (PRISM refuses them too)");
  if (p.kind == ExprKind::WeakUntil && p.time.lower)
    error(p.time.lower->range,
          "the weak until operator (W) with a lower bound is not supported by PRISM, whose "
          "semantics recur follows");
}

Direction Checker::direction(const Expr& e, const char* op) {
  if (e.minmax == MinMax::Min) return Direction::Min;
  if (e.minmax == MinMax::Max) return Direction::Max;
  if (!m_.is_nondeterministic()) return Direction::Max;
  if (e.relop) return (*e.relop == Op::Gt || *e.relop == Op::Ge) ? Direction::Min : Direction::Max;
  error(e.range, std::string("\"") + op + "=?\" needs \"" + op + "min=?\" or \"" + op +
                     "max=?\" for nondeterministic models");
}

Values Checker::eval_plain(const ExprPtr& e) {
  Diagnostics d;
  auto c = lang::compile(e, scope_, d);
  if (!c) {
    const auto& first = d.all().front();
    error(first.range, first.message);
  }
  Values v;
  v.type = c->type();
  assign_huge(v.v, n_, 0.0);
  const size_t nv = m_.variable_names.size();
  try {
    if (c->is_constant()) {
      double x = c->eval({}).as_double();
      std::fill(v.v.begin(), v.v.end(), x);
    } else {
      std::vector<int32_t> vals(nv);
      // Booleans (labels, state formulas) through eval_bool: conjunctions of comparisons
      // with constants skip the interpreter there, as the builder's guards do.
      const bool boolean = c->type() == Type::Bool;
      for (uint32_t s = 0; s < n_; ++s) {
        m_.valuations.unpack(s, vals);
        v.v[s] = boolean ? (c->eval_bool(vals) ? 1.0 : 0.0) : c->eval(vals).as_double();
      }
    }
  } catch (const lang::EvalError& err) {
    error(e->range, err.message);
  }
  return v;
}

Values Checker::eval_label(const Expr& e) {
  auto it = m_.labels.find(e.name);
  if (it != m_.labels.end() && (e.name == "init" || e.name == "deadlock" || prog_.label_index(e.name) >= 0))
    return bool_values(it->second);
  auto fl = ctx_.labels.find(e.name);
  if (fl != ctx_.labels.end()) return eval(fl->second);
  auto pr = ctx_.properties.find(e.name);
  if (pr != ctx_.properties.end()) {
    if (std::count(refs_.begin(), refs_.end(), e.name))
      error(e.range, "property \"" + e.name + "\" refers to itself");
    refs_.push_back(e.name);
    Values v = eval(pr->second);
    refs_.pop_back();
    return v;
  }
  std::vector<std::string> names{"init", "deadlock"};
  for (const auto& [k, v] : m_.labels) names.push_back(k);
  for (const auto& [k, v] : ctx_.labels) names.push_back(k);
  for (const auto& [k, v] : ctx_.properties) names.push_back(k);
  error(e.range, "unknown label \"" + e.name + "\"" + did_you_mean(e.name, names));
}

Bitset Checker::eval_set(const ExprPtr& e) {
  Values v = eval(e);
  if (v.type != Type::Bool) error(e->range, std::string("expected a bool (state formula), found ") + lang::ast::type_name(v.type));
  return to_set(v);
}

Values Checker::pomdp_query(const Expr& e, bool reward) {
  if (depth_ > 1) throw Error::unsupported("nested property operators on a POMDP");
  if (e.minmax == MinMax::None && !e.relop)
    error(e.range, reward ? "POMDP queries need Rmin=? or Rmax=?" : "POMDP queries need Pmin=? or Pmax=?");
  if (e.relop) throw Error::unsupported("probability/reward bounds (P~p) on a POMDP; use Pmin=?/Pmax=?");
  const Expr& path = *e.args[0];
  solve::pomdp::GridOptions go;
  go.resolution = opts_.grid_resolution;
  go.epsilon = opts_.solve.epsilon;
  go.max_iterations = opts_.solve.max_iterations;
  go.memory_limit_bytes = opts_.memory_limit;
  if (opts_.max_states) go.max_grid_points = opts_.max_states;
  go.progress = opts_.progress;
  go.min = direction(e, reward ? "R" : "P") == Direction::Min;
  go.start_state = pomdp_start_;
  go.unobservation = solve::pomdp::prism_unobservations(m_, discovery_);
  solve::pomdp::GridResult gr;
  if (!reward) {
    Bitset remain, target;
    if (path.kind == ExprKind::Finally && !path.time.present()) {
      target = eval_set(path.args[0]);
    } else if (path.kind == ExprKind::Until && !path.time.present()) {
      remain = eval_set(path.args[0]);
      target = eval_set(path.args[1]);
    } else {
      throw Error::unsupported("this path formula on a POMDP (recur's POMDP engine handles F and U)");
    }
    gr = solve::pomdp::fixed_grid_reach(m_, remain, target, go);
  } else {
    if (path.kind != ExprKind::Finally || path.time.present())
      throw Error::unsupported("this reward query on a POMDP (recur's POMDP engine handles R[F phi])");
    int r = 0;
    if (!e.name.empty()) r = m_.reward_index(e.name);
    else if (e.reward_index) r = static_cast<int>(const_int(e.reward_index, "a reward structure index")) - 1;
    if (r < 0 || r >= static_cast<int>(m_.rewards.size())) error(e.range, "unknown reward structure");
    check_non_negative(m_.rewards[static_cast<size_t>(r)], e);
    Bitset target = eval_set(path.args[0]);
    gr = solve::pomdp::fixed_grid_reward(m_, m_.rewards[static_cast<size_t>(r)], target, go);
  }
  Values v;
  v.is_bounds = true;
  // The two bounds come from different computations; round-off can cross them by an ulp.
  v.bounds = {std::min(gr.lower, gr.upper), std::max(gr.lower, gr.upper)};
  v.v.assign(n_, gr.lower);
  result_.grid_stats = gr.stats;
  result_.grid_resolution = go.resolution;
  if (!gr.stats.converged)
    result_.warnings.push_back("warning: grid value iteration stopped at --max-iters before converging");
  result_.belief_strategy = std::make_shared<solve::pomdp::BeliefStrategy>(std::move(gr.strategy));
  return v;
}

Values Checker::eval_prob(const Expr& e) {
  if (e.relop) {
    double b = const_double(e.bound);
    if (!(b >= 0 && b <= 1))
      error(e.bound->range, "probability bound " + lang::Value::of_double(b).to_string() +
                                " is outside [0,1]");
  }
  if (m_.type == model::ModelType::Pomdp) return pomdp_query(e, false);
  Direction dir = direction(e, "P");
  const ExprPtr pp = simplify(e.args[0]);
  const Expr& path = *pp;
  // Reduce every supported path formula to (negate?) P(phi1 U[lo,hi] phi2).
  Bitset phi1, phi2;
  bool negate = false;
  bool is_next = false;
  uint32_t lo = 0, hi = solve::kUnbounded;
  auto is_temporal = [](const ExprPtr& x) {
    switch (x->kind) {
      case ExprKind::Next: case ExprKind::Until: case ExprKind::Finally: case ExprKind::Globally:
      case ExprKind::WeakUntil: case ExprKind::Release: return true;
      default: return false;
    }
  };
  (void)is_temporal;
  // P[ state formula ]: 1 where it holds now, else 0.
  auto state_formula_probability = [&] {
    Values v = bool_values(eval_set(pp));
    v.type = Type::Double;
    if (e.relop) {
      double b = const_double(e.bound);
      for (auto& x : v.v) x = compare(x, *e.relop, b) ? 1 : 0;
      v.type = Type::Bool;
    }
    return v;
  };
  if (!has_bare_temporal(pp)) return state_formula_probability();
  if (auto rec = eval_recurrence(e, dir, pp)) return *rec;
  for (const auto& a : path.args)
    if (has_bare_temporal(a)) {  // general LTL: automaton product (recur/logic/ltl)
      auto ltl_run = [&](const solve::SolveOptions& o) {
        return ltl::ltl_probability(m_, pp, [this](const ExprPtr& x) { return eval_set(x); }, dir, o,
                                    [this](const ExprPtr& x) { return const_int(x, "a time bound"); });
      };
      return threshold(e, ltl_run, opts_.solve, false);
    }
  switch (path.kind) {
    case ExprKind::Next:
      check_path_bounds(path);
      phi2 = eval_set(path.args[0]);
      is_next = true;
      break;
    case ExprKind::Finally:
      phi1 = Bitset(n_, true);
      phi2 = eval_set(path.args[0]);
      bounds_of(path, lo, hi);
      break;
    case ExprKind::Until:
      phi1 = eval_set(path.args[0]);
      phi2 = eval_set(path.args[1]);
      bounds_of(path, lo, hi);
      break;
    case ExprKind::Globally:  // G a = !(true U !a)
      phi1 = Bitset(n_, true);
      phi2 = ~eval_set(path.args[0]);
      negate = true;
      bounds_of(path, lo, hi);
      break;
    case ExprKind::WeakUntil: {  // a W b = !((a & !b) U (!a & !b))
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      phi1 = a - b;
      phi2 = ~(a | b);
      negate = true;
      check_path_bounds(path);
      bounds_of(path, lo, hi);
      break;
    }
    case ExprKind::Release: {  // a R b = !(!a U !b)
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      phi1 = ~a;
      phi2 = ~b;
      negate = true;
      bounds_of(path, lo, hi);
      break;
    }
    default:
      if (path.kind == ExprKind::Unary || path.kind == ExprKind::Binary)
        throw Error::unsupported("LTL path formulas (boolean combinations of temporal operators) inside P");
      return state_formula_probability();
  }
  Direction inner = negate ? (dir == Direction::Min ? Direction::Max : Direction::Min) : dir;
  bool top = depth_ == 1 && opts_.want_strategy;
  // Qualitative thresholds are decided exactly by graph algorithms, as PRISM does.
  if (e.relop && !is_next && lo == 0 && hi == solve::kUnbounded) {
    double b = const_double(e.bound);
    Op op = *e.relop;
    bool gt0 = (op == Op::Gt && b == 0), ge1 = (op == Op::Ge && b == 1);
    bool le0 = (op == Op::Le && b == 0), lt1 = (op == Op::Lt && b == 1);
    if (gt0 || ge1 || le0 || lt1) {
      Bitset res;
      // P(psi) > 0  <=>  P(core) < 1 (negated) or P(core) > 0; P(psi) = 1 likewise.
      bool want_pos = gt0 || le0;  // the test is about "> 0" (le0 is its complement)
      if (!negate)
        res = want_pos ? ~solve::prob0(m_, phi1, phi2, inner) : solve::prob1(m_, phi1, phi2, inner);
      else
        res = want_pos ? ~solve::prob1(m_, phi1, phi2, inner) : solve::prob0(m_, phi1, phi2, inner);
      if (le0 || lt1) res = ~res;
      return bool_values(res);
    }
  }
  solve::SolveOptions so = opts_.solve;
  so.produce_choices = top;
  auto run = [&](const solve::SolveOptions& o) {
    solve::Solution sol;
    if (is_next)
      sol = solve::next(m_, phi2, inner);
    else if (lo > hi)
      sol.values.assign(n_, 0.0);
    else if (lo == 0 && hi == solve::kUnbounded)
      sol = solve::until(m_, phi1, phi2, inner, o);
    else
      sol = solve::bounded_until(m_, phi1, phi2, lo, hi, inner, o);
    if (negate) {
      for (auto& y : sol.values) y = 1.0 - y;
      flip_bounds(sol);
    }
    return sol;
  };
  return threshold(e, run, so, top);
}

// Why a bound could not be decided, naming the first state (an initial one if it is among
// them) whose value stays on both sides of it.
UndecidedThreshold Checker::undecided_threshold(const Expr& e, const solve::Solution& sol,
                                               double b) const {
  auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return std::string(buf);
  };
  auto straddles = [&](uint32_t s) {
    if (!std::isfinite(sol.values[s]) || sol.values[s] == b) return false;
    if (sol.lower.empty()) return true;
    return compare(sol.lower[s], *e.relop, b) != compare(sol.upper[s], *e.relop, b);
  };
  uint32_t at = solve::kNoState;
  for (uint32_t s : m_.initial_states)
    if (at == solve::kNoState && straddles(s)) at = s;
  for (uint32_t s = 0; s < n_ && at == solve::kNoState; ++s)
    if (straddles(s)) at = s;
  std::string what = "deciding " + std::string(lang::ast::op_text(*e.relop)) + " " + num(b) + ": ";
  if (at == solve::kNoState) return UndecidedThreshold(what + "the value stays too close to the bound");
  if (!sol.lower.empty())
    return UndecidedThreshold(what + "the certified bounds [" + num(sol.lower[at]) + ", " +
                              num(sol.upper[at]) + "] of the value in state " + state_text(at) +
                              " contain the bound, also after a more precise solve");
  return UndecidedThreshold(what + "the value " + num(sol.values[at]) + " in state " +
                            state_text(at) +
                            " is within the solver's accuracy of the bound, also after a more "
                            "precise solve, and has no certified error bound");
}

Values Checker::threshold(const Expr& e, const std::function<solve::Solution(const solve::SolveOptions&)>& run,
                          solve::SolveOptions so, bool top) {
  solve::Solution sol = run(so);
  note_solution(sol, top);
  if (!e.relop) {
    Values v = numbers(std::move(sol.values));
    v.lower = std::move(sol.lower);
    v.upper = std::move(sol.upper);
    return v;
  }
  // A value within the solver's accuracy of the bound cannot be decided from an approximate
  // solution: solve again more precisely, and give up (rather than guess) if it stays close.
  double b = const_double(e.bound);
  auto ambiguous = [&](const solve::Solution& x) {
    if (!x.lower.empty()) {
      // Certified bounds decide, unless they straddle the bound; a value equal to the bound
      // decides nothing when its bounds straddle it (R<4 with bounds 4 +/- 2e-12 may be true).
      for (size_t s = 0; s < x.values.size(); ++s)
        if (std::isfinite(x.values[s]) &&
            compare(x.lower[s], *e.relop, b) != compare(x.upper[s], *e.relop, b))
          return true;
      return false;
    }
    if (x.stats.iterations <= 1 && x.stats.converged) return false;  // exact one-pass result
    double tol = 10 * so.epsilon * std::max(std::fabs(b), so.relative ? 0.0 : 1.0) + 1e-14;
    for (double y : x.values)
      if (std::isfinite(y) && std::fabs(y - b) <= tol && y != b) return true;
    return false;
  };
  for (int attempt = 0; attempt < 2 && ambiguous(sol); ++attempt) {
    so.epsilon = std::max(so.epsilon * 1e-4, 1e-15);
    sol = run(so);
  }
  if (ambiguous(sol)) throw undecided_threshold(e, sol, b);
  Values v = numbers(std::move(sol.values));
  for (auto& y : v.v) y = compare(y, *e.relop, b) ? 1 : 0;
  v.type = Type::Bool;
  return v;
}

// Long-run patterns of LTL, decided on end components (for a DTMC these are its bottom SCCs):
// G F a (some end component containing an a-state can be reached), F G a (an end component
// inside a), and G a & G F b. Pmax is the maximal probability of reaching the union U of the
// accepting components (Baier & Katoen, Thm. 10.127); Pmin uses the dual formula.
std::optional<Values> Checker::eval_recurrence(const Expr& e, Direction dir, const ExprPtr& path) {
  auto plain = [](const ExprPtr& x) { return !has_bare_temporal(x); };
  auto gf = [&](const ExprPtr& x) -> ExprPtr {
    if (x->kind == ExprKind::Globally && !x->time.present() && x->args[0]->kind == ExprKind::Finally &&
        !x->args[0]->time.present() && plain(x->args[0]->args[0]))
      return x->args[0]->args[0];
    return nullptr;
  };
  auto fg = [&](const ExprPtr& x) -> ExprPtr {
    if (x->kind == ExprKind::Finally && !x->time.present() && x->args[0]->kind == ExprKind::Globally &&
        !x->args[0]->time.present() && plain(x->args[0]->args[0]))
      return x->args[0]->args[0];
    return nullptr;
  };
  auto g = [&](const ExprPtr& x) -> ExprPtr {
    if (x->kind == ExprKind::Globally && !x->time.present() && plain(x->args[0])) return x->args[0];
    return nullptr;
  };
  enum class Kind { GF, FG, SafeGF } kind;
  ExprPtr a, b;
  if ((a = gf(path))) {
    kind = Kind::GF;
  } else if ((a = fg(path))) {
    kind = Kind::FG;
  } else if (path->kind == ExprKind::Binary && path->op == Op::And &&
             (((a = g(path->args[0])) && (b = gf(path->args[1]))) ||
              ((a = g(path->args[1])) && (b = gf(path->args[0]))))) {
    kind = Kind::SafeGF;
  } else {
    return std::nullopt;
  }
  Bitset sa = eval_set(a);
  Bitset sb = b ? eval_set(b) : Bitset();
  // Pmin of GF a = 1 - Pmax of FG !a, and vice versa.
  bool complement = dir == Direction::Min;
  if (complement) {
    if (kind == Kind::SafeGF) return std::nullopt;  // the general LTL path handles it
    kind = kind == Kind::GF ? Kind::FG : Kind::GF;
    sa = ~sa;
  }
  Bitset within = kind == Kind::GF ? Bitset(n_, true) : sa;
  solve::Components mecs = solve::maximal_end_components(m_.matrix, within);
  const Bitset& marker = kind == Kind::GF ? sa : kind == Kind::SafeGF ? sb : within;
  std::vector<bool> good(mecs.count, kind == Kind::FG);
  if (kind != Kind::FG)
    for (uint32_t s = marker.first(); s < n_; s = marker.next(s + 1))
      if (mecs.of[s] != solve::kNoComponent) good[mecs.of[s]] = true;
  Bitset accept(n_);
  for (uint32_t s = 0; s < n_; ++s)
    if (mecs.of[s] != solve::kNoComponent && good[mecs.of[s]]) accept.set(s);
  Bitset stay = kind == Kind::SafeGF ? sa : Bitset(n_, true);
  auto run = [&, accept, stay](const solve::SolveOptions& o) {
    solve::Solution sol = solve::until(m_, stay, accept, Direction::Max, o);
    if (complement) {
      for (auto& y : sol.values) y = 1.0 - y;
      flip_bounds(sol);
      sol.choices.clear();
    }
    return sol;
  };
  solve::SolveOptions so = opts_.solve;
  so.produce_choices = false;
  return threshold(e, run, so, false);
}

Values Checker::eval_reward(const Expr& e) {
  if (m_.type == model::ModelType::Pomdp) return pomdp_query(e, true);
  Direction dir = direction(e, "R");
  int r = -1;
  if (!e.name.empty()) {
    r = m_.reward_index(e.name);
    if (r < 0) {
      std::vector<std::string> names;
      for (const auto& rs : m_.rewards) names.push_back(rs.name);
      error(e.range, "unknown reward structure \"" + e.name + "\"" + did_you_mean(e.name, names));
    }
  } else if (e.reward_index) {
    r = static_cast<int>(const_int(e.reward_index, "a reward structure index")) - 1;
    if (r < 0 || r >= static_cast<int>(m_.rewards.size()))
      error(e.reward_index->range, "reward structure " + std::to_string(r + 1) + " does not exist");
  } else {
    if (m_.rewards.empty()) error(e.range, "the model has no reward structure");
    r = 0;
  }
  const model::RewardStructure& rew = m_.rewards[static_cast<size_t>(r)];
  check_non_negative(rew, e);
  const Expr& path = *e.args[0];
  bool top = depth_ == 1 && opts_.want_strategy;
  solve::SolveOptions so = opts_.solve;
  so.produce_choices = top;
  solve::Solution sol;
  std::function<solve::Solution(const solve::SolveOptions&)> run;
  switch (path.kind) {
    case ExprKind::Finally: {
      if (path.time.present()) throw Error::unsupported("time-bounded F inside R");
      const ExprPtr& t = path.args[0];
      if (has_bare_temporal(t)) {  // co-safe LTL: DFA product (recur/logic/ltl)
        run = [&](const solve::SolveOptions& o) {
          return ltl::cosafe_reward(m_, rew, e.args[0], [this](const ExprPtr& x) { return eval_set(x); }, dir, o,
                                    [this](const ExprPtr& x) { return const_int(x, "a time bound"); });
        };
        break;
      }
      Bitset target = eval_set(t);
      run = [&, target](const solve::SolveOptions& o) { return solve::reach_reward(m_, rew, target, dir, o); };
      break;
    }
    case ExprKind::Cumul:
      if (path.time.upper) {
        int64_t k = const_int(path.time.upper, "a cumulative reward bound");
        if (path.time.upper_strict) --k;
        if (k < 0)
          error(path.time.upper->range,
                "invalid time bound " + std::to_string(k) +
                    " in a cumulative reward formula (it must not be negative)");
        run = [&, k](const solve::SolveOptions&) { return solve::cumulative_reward(m_, rew, static_cast<uint32_t>(k), dir); };
      } else {
        run = [&](const solve::SolveOptions& o) { return solve::total_reward(m_, rew, dir, o); };
      }
      break;
    case ExprKind::Inst: {
      int64_t k = const_int(path.time.upper, "an instantaneous reward time");
      if (k < 0) error(path.range, "time must not be negative");
      run = [&, k](const solve::SolveOptions&) { return solve::instantaneous_reward(m_, rew, static_cast<uint32_t>(k), dir); };
      break;
    }
    case ExprKind::SteadyRew: {
      if (m_.is_nondeterministic()) throw Error::unsupported("R[S] (long-run rewards) for MDPs");
      std::vector<double> sr(n_, 0.0);
      for (uint32_t s = 0; s < n_; ++s) {
        if (rew.has_state()) sr[s] += rew.state[s];
        if (rew.has_choice()) sr[s] += rew.choice[m_.matrix.first_row(s)];
      }
      run = [&, sr](const solve::SolveOptions& o) { return solve::steady_state(m_, sr, o); };
      break;
    }
    default:  // co-safe LTL: DFA product (recur/logic/ltl)
      run = [&](const solve::SolveOptions& o) {
        return ltl::cosafe_reward(m_, rew, e.args[0], [this](const ExprPtr& x) { return eval_set(x); }, dir, o,
                                  [this](const ExprPtr& x) { return const_int(x, "a time bound"); });
      };
      break;
  }
  (void)sol;
  return threshold(e, run, so, top);
}

Values Checker::eval_steady(const Expr& e) {
  if (m_.is_nondeterministic()) throw Error::unsupported("S (steady-state) for MDPs");
  Bitset phi = eval_set(e.args[0]);
  std::vector<double> ind(n_, 0.0);
  for (uint32_t s = phi.first(); s < n_; s = phi.next(s + 1)) ind[s] = 1.0;
  auto run = [&](const solve::SolveOptions& o) { return solve::steady_state(m_, ind, o); };
  return threshold(e, run, opts_.solve, false);
}

Values Checker::eval_ctl(const Expr& e) {
  const ExprPtr pe = simplify(e.args[0]);
  const Expr& path = *pe;
  bool exists = e.kind == ExprKind::Exists;
  if (!has_bare_temporal(pe)) return bool_values(eval_set(pe));  // E[phi] = A[phi] = phi
  if (path.time.present()) return eval_bounded_ctl(path, exists);
  for (const auto& a : path.args)
    if (has_bare_temporal(a)) {  // CTL*: Büchi product (recur/logic/ltl)
      auto atom = [this](const ExprPtr& x) { return eval_set(x); };
      auto bound = [this](const ExprPtr& x) { return const_int(x, "a time bound"); };
      return bool_values(exists ? ltl::ctl_star_exists(m_, pe, atom, bound) : ltl::ctl_star_forall(m_, pe, atom, bound));
    }
  Bitset all(n_, true);
  switch (path.kind) {
    case ExprKind::Next: {
      Bitset p = eval_set(path.args[0]);
      return bool_values(exists ? solve::exists_next(m_, p) : solve::forall_next(m_, p));
    }
    case ExprKind::Finally: {
      Bitset p = eval_set(path.args[0]);
      return bool_values(exists ? solve::exists_until(m_, all, p) : solve::forall_until(m_, all, p));
    }
    case ExprKind::Until: {
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      return bool_values(exists ? solve::exists_until(m_, a, b) : solve::forall_until(m_, a, b));
    }
    case ExprKind::Globally: {
      Bitset p = eval_set(path.args[0]);
      // A[G p] = !E[F !p]
      return bool_values(exists ? solve::exists_globally(m_, p) : ~solve::exists_until(m_, all, ~p));
    }
    case ExprKind::WeakUntil: {
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      // E[a W b] = E[a U b] | E[G a];  A[a W b] = !E[(a&!b) U (!a&!b)]
      if (exists) return bool_values(solve::exists_until(m_, a, b) | solve::exists_globally(m_, a));
      return bool_values(~solve::exists_until(m_, a - b, ~(a | b)));
    }
    case ExprKind::Release: {
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      // a R b = !(!a U !b):  E[a R b] = !A[!a U !b];  A[a R b] = !E[!a U !b]
      if (exists) return bool_values(~solve::forall_until(m_, ~a, ~b));
      return bool_values(~solve::exists_until(m_, ~a, ~b));
    }
    default:
      throw Error::unsupported("this path formula inside E/A");
  }
}

// E/A over a step-bounded path formula, reduced to until form as PRISM's bounded P operator
// does (G a = !(true U !a), a W b = !((a&!b) U (!a&!b)), a R b = !(!a U !b), with the same
// bounds); under a negation E and A swap.
Values Checker::eval_bounded_ctl(const Expr& path, bool exists) {
  check_path_bounds(path);
  Bitset all(n_, true);
  Bitset phi1, phi2;
  bool negate = false;
  switch (path.kind) {
    case ExprKind::Finally:
      phi1 = all;
      phi2 = eval_set(path.args[0]);
      break;
    case ExprKind::Until:
      phi1 = eval_set(path.args[0]);
      phi2 = eval_set(path.args[1]);
      break;
    case ExprKind::Globally:
      phi1 = all;
      phi2 = ~eval_set(path.args[0]);
      negate = true;
      break;
    case ExprKind::WeakUntil: {
      Bitset a = eval_set(path.args[0]), b = eval_set(path.args[1]);
      phi1 = a - b;
      phi2 = ~(a | b);
      negate = true;
      break;
    }
    case ExprKind::Release:
      phi1 = ~eval_set(path.args[0]);
      phi2 = ~eval_set(path.args[1]);
      negate = true;
      break;
    default:
      throw Error::unsupported("this time-bounded path formula inside E/A");
  }
  uint32_t lo = 0, hi = solve::kUnbounded;
  bounds_of(path, lo, hi);
  bool some = exists != negate;  // !E[psi] = A[!psi]
  Bitset res = some ? solve::exists_bounded_until(m_, phi1, phi2, lo, hi)
                    : solve::forall_bounded_until(m_, phi1, phi2, lo, hi);
  return bool_values(negate ? ~res : res);
}

std::string Checker::state_text(uint32_t s) const {
  const size_t nv = m_.variable_names.size();
  std::string out = "(";
  for (size_t k = 0; k < nv; ++k) {
    int32_t v = m_.value(s, static_cast<uint32_t>(k));
    bool is_bool = k < m_.variable_is_bool.size() && m_.variable_is_bool[k];
    out += (k ? "," : "") + m_.variable_names[k] + "=" +
           (is_bool ? (v ? "true" : "false") : std::to_string(v));
  }
  return out + ")";
}

// As PRISM (both engines), an R operator refuses a reward structure with a negative reward
// in a (reachable) state or on a choice.
void Checker::check_non_negative(const model::RewardStructure& rew, const Expr& e) {
  auto refuse = [&](const char* what, double v, uint32_t s) {
    error(e.range, std::string(what) + " " + lang::Value::of_double(v).to_string() + " in state " +
                       state_text(s) + " of reward structure" +
                       (rew.name.empty() ? std::string() : " \"" + rew.name + "\"") +
                       ": the R operator needs non-negative rewards, as in PRISM");
  };
  for (uint32_t s = 0; s < n_ && rew.has_state(); ++s)
    if (rew.state[s] < 0) refuse("negative state reward", rew.state[s], s);
  if (rew.has_choice())
    for (uint32_t s = 0; s < n_; ++s)
      for (uint32_t row = m_.matrix.first_row(s); row < m_.matrix.end_row(s); ++row)
        if (rew.choice[row] < 0) refuse("negative transition reward", rew.choice[row], s);
}

Values Checker::eval_filter(const Expr& e) {
  Bitset states = e.args.size() > 1 ? eval_set(e.args[1]) : Bitset(n_, true);
  if (m_.type == model::ModelType::Pomdp && lang::has_property_operators(e.args[0])) {
    // A POMDP value exists only for one start belief. As PRISM (POMDPModelChecker: the
    // filter's states are the "states of interest", solved from the point belief of a
    // single one), solve from the filter's state; several states cannot be computed.
    if (states.count() != 1)
      throw Error::unsupported("filter(" + e.name + ", ...) over " + std::to_string(states.count()) +
                               " states of a POMDP (POMDPs are solved from a single start state, as in PRISM)");
    uint32_t saved = pomdp_start_;
    pomdp_start_ = states.first();
    Values prop = eval(e.args[0]);
    pomdp_start_ = saved;
    return apply_filter(e, prop, states, n_, error_fn());
  }
  Values prop = eval(e.args[0]);
  Values out = apply_filter(e, prop, states, n_, error_fn());
  // Filters that are monotone in every value carry the certified bounds along.
  const std::string& op = e.name;
  bool monotone = op == "state" || op == "first" || op == "min" || op == "max" || op == "sum" ||
                  op == "+" || op == "avg";
  if (monotone && !prop.lower.empty() && !prop.is_bounds && prop.type != Type::Bool) {
    Values lo = prop, hi = prop;
    lo.v = prop.lower;
    hi.v = prop.upper;
    out.lower = apply_filter(e, lo, states, n_, error_fn()).v;
    out.upper = apply_filter(e, hi, states, n_, error_fn()).v;
  }
  return out;
}

Values Checker::combine(const Expr& e, const std::vector<Values>& a) {
  return combine_pointwise(e, a, n_, error_fn());
}

Values Checker::eval(const ExprPtr& ep) {
  const Expr& e = *ep;
  if (!lang::has_property_operators(ep)) return eval_plain(ep);
  switch (e.kind) {
    case ExprKind::Label:
      return eval_label(e);
    case ExprKind::Prob:
    case ExprKind::Reward:
    case ExprKind::Steady: {
      ++depth_;
      Values v = e.kind == ExprKind::Prob ? eval_prob(e) : e.kind == ExprKind::Reward ? eval_reward(e) : eval_steady(e);
      --depth_;
      return v;
    }
    case ExprKind::Exists:
    case ExprKind::Forall:
      return eval_ctl(e);
    case ExprKind::Filter:
      return eval_filter(e);
    case ExprKind::Ident: {
      auto f = formulas_.find(e.name);
      if (f != formulas_.end()) return eval(f->second);
      return eval_plain(ep);
    }
    case ExprKind::Unary:
    case ExprKind::Binary:
    case ExprKind::Call: {
      if (e.name == "multi") throw Error::unsupported("multi(...) inside another expression (only a whole property)");
      [[fallthrough]];
    }
    case ExprKind::Ite: {
      std::vector<Values> args;
      for (const auto& a : e.args) args.push_back(eval(a));
      return combine(e, args);
    }
    case ExprKind::Next: case ExprKind::Until: case ExprKind::Finally: case ExprKind::Globally:
    case ExprKind::WeakUntil: case ExprKind::Release: case ExprKind::Cumul: case ExprKind::Inst:
    case ExprKind::SteadyRew:
      error(e.range, "a path formula must be inside P[ ], R[ ], E[ ] or A[ ]");
    default:
      return eval_plain(ep);
  }
}

// An expression as written in the properties file, its white space runs made single spaces.
std::string Checker::source_text(const ExprPtr& x) const {
  const SourceRange r = x->range;
  if (!ctx_.source || r.end <= r.begin || r.end > ctx_.source->text.size()) return "";
  std::string out;
  for (char c : ctx_.source->text.substr(r.begin, r.end - r.begin)) {
    const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (!space)
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

PropertyResult Checker::check(const ExprPtr& e) {
  Timer timer;
  if (is_multi(e)) {  // multi-objective queries: logic/multi_objective.h
    MultiHooks hooks{[this](const ExprPtr& x) { return eval_set(x); },
                     [this](const ExprPtr& x) { return const_double(x); },
                     [this](const ExprPtr& x) { return const_int(x, "a time bound"); }, error_fn(),
                     [this](const ExprPtr& x) { return source_text(x); }};
    check_multi(m_, *e, hooks, opts_.max_states, result_);
    result_.seconds = timer.seconds();
    return std::move(result_);
  }
  Values v = eval(e);
  const auto& init = m_.initial_states;
  if (v.is_bounds) {
    result_.value = v.bounds;
  } else if (e->kind == ExprKind::Filter) {
    uint32_t s = 0;
    if (v.type == Type::Bool) result_.value = v.v[s] != 0;
    else result_.value = v.v[s];
    if (!v.lower.empty() && v.type != Type::Bool) result_.enclosure = Bounds{v.lower[s], v.upper[s]};
  } else if (init.size() == 1 || v.type != Type::Bool) {
    // PRISM's default filter: the value in the initial state; with several initial states,
    // booleans must hold in all of them and numbers are reported as their range.
    double lo = v.v[init.front()], hi = lo;
    for (uint32_t s : init) {
      lo = std::min(lo, v.v[s]);
      hi = std::max(hi, v.v[s]);
    }
    if (v.type == Type::Bool) result_.value = lo != 0;
    else if (lo == hi || std::isnan(lo)) result_.value = lo;
    else result_.value = Bounds{lo, hi};
    if (!v.lower.empty() && v.type != Type::Bool) {
      Bounds enc{v.lower[init.front()], v.upper[init.front()]};
      for (uint32_t s : init) {
        enc.lower = std::min(enc.lower, v.lower[s]);
        enc.upper = std::max(enc.upper, v.upper[s]);
      }
      result_.enclosure = enc;
    }
  } else {
    bool all = true;
    for (uint32_t s : init) all &= v.v[s] != 0;
    result_.value = all;
  }
  result_.is_int = v.type == Type::Int;
  result_.seconds = timer.seconds();
  return std::move(result_);
}

}  // namespace

std::optional<double> error_bound(const PropertyResult& r) {
  if (!r.enclosure) return std::nullopt;
  const Bounds& b = *r.enclosure;
  if (b.lower == b.upper) return 0.0;
  if (std::isinf(b.lower) || std::isinf(b.upper)) return kInfinityBound;
  double lo = b.lower, hi = b.upper;
  if (auto d = std::get_if<double>(&r.value)) return std::max(hi - *d, *d - lo);
  const Bounds& range = std::get<Bounds>(r.value);  // several initial states
  return std::max(hi - range.upper, range.lower - lo);
}

std::string to_string(const PropertyResult& r) {
  auto num = [](double x) {
    if (std::isinf(x)) return std::string(x > 0 ? "Infinity" : "-Infinity");
    if (std::isnan(x)) return std::string("NaN");
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
  };
  if (auto b = std::get_if<bool>(&r.value)) return *b ? "true" : "false";
  if (auto d = std::get_if<double>(&r.value)) {
    if (r.is_int && std::isfinite(*d)) return std::to_string(static_cast<int64_t>(*d));
    return num(*d);
  }
  const Bounds& b = std::get<Bounds>(r.value);
  return "[" + num(b.lower) + ", " + num(b.upper) + "]";
}

PropertyResult check_property(const model::Model& model, const lang::CheckedProgram& prog,
                              const PropertyContext& ctx, const ExprPtr& expr,
                              const EngineOptions& opts, const std::vector<uint32_t>& discovery) {
  Checker c(model, prog, ctx, opts, discovery);
  return c.check(expr);
}

}  // namespace recur::logic
