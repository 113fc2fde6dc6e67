// Reading multi(...) into LP objectives, with PRISM's rules (NondetModelChecker's
// extractInfoFromMultiObjectiveOperand): P and R operators only, no strict bounds, min/max or
// a bound on each, R over C or C<=k, step bounds only as upper bounds.
#include "recur/logic/multi_objective.h"

#include <cmath>
#include <limits>
#include <string>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/lang/compile.h"
#include "recur/logic/ltl/formula.h"
#include "recur/solve/multi_objective.h"

namespace recur::logic {

namespace {

using lang::ast::Expr;
using lang::ast::ExprKind;
using lang::ast::ExprPtr;
using lang::ast::MinMax;
using lang::ast::Op;
namespace mo = solve::multi;

class Reader {
 public:
  Reader(const model::Model& m, const MultiHooks& h) : m_(m), h_(h) {}

  mo::Objective objective(const ExprPtr& ep) {
    const Expr& e = *ep;
    if (e.kind != ExprKind::Prob && e.kind != ExprKind::Reward)
      h_.error(e.range, "multi(...) takes P and R operators only");
    mo::Objective o;
    if (e.minmax == MinMax::Max) {
      o.sense = mo::Sense::Max;
    } else if (e.minmax == MinMax::Min) {
      o.sense = mo::Sense::Min;
    } else if (e.relop == Op::Ge || e.relop == Op::Le) {
      o.sense = *e.relop == Op::Ge ? mo::Sense::AtLeast : mo::Sense::AtMost;
      o.bound = h_.number(e.bound);
    } else if (e.relop) {
      h_.error(e.range, "multi(...) objectives cannot use strict bounds (< or >)");
    } else {
      h_.error(e.range, "multi(...) objectives need min=?, max=? or a bound >= / <=");
    }
    if (e.kind == ExprKind::Prob) {
      if (e.relop && !(o.bound >= 0 && o.bound <= 1))
        h_.error(e.bound->range, "probability bound " +
                                     lang::Value::of_double(o.bound).to_string() +
                                     " is outside [0,1]");
      path(*e.args[0], o);
    } else {
      reward(e, o);
    }
    return o;
  }

 private:
  Bitset states(const ExprPtr& x) {
    if (ltl::has_temporal(x))
      throw Error::unsupported(
          "nested temporal operators in a multi(...) objective (recur handles F, U, G, W, R and G "
          "F)");
    return h_.states(x);
  }

  uint32_t upper_bound(const Expr& p) {
    if (p.time.lower)
      throw Error::unsupported("lower time bounds in multi(...) objectives (as in PRISM)");
    if (!p.time.upper) return solve::kUnbounded;
    int64_t k = h_.integer(p.time.upper);
    if (p.time.upper_strict) --k;
    if (k < 0) h_.error(p.time.upper->range, "time bound must not be negative");
    return static_cast<uint32_t>(k);
  }

  void no_time(const Expr& p) {
    if (p.time.present())
      throw Error::unsupported(
          "time bounds on G, W or R in multi(...) objectives (PRISM allows them on F and C only)");
  }

  void path(const Expr& p, mo::Objective& o) {
    const uint32_t n = m_.num_states();
    o.kind = mo::Kind::Until;
    switch (p.kind) {
      case ExprKind::Finally:
        o.stay = Bitset(n, true);
        o.goal = states(p.args[0]);
        o.step_bound = upper_bound(p);
        return;
      case ExprKind::Until:
        o.stay = states(p.args[0]);
        o.goal = states(p.args[1]);
        o.step_bound = upper_bound(p);
        return;
      case ExprKind::Globally: {
        no_time(p);
        const Expr& inner = *p.args[0];
        if (inner.kind == ExprKind::Finally && !inner.time.present()) {  // G F a
          o.kind = mo::Kind::Buchi;
          o.goal = states(inner.args[0]);
          return;
        }
        o.stay = states(p.args[0]);  // G a = a W false
        o.goal = Bitset(n, false);
        o.weak = true;
        return;
      }
      case ExprKind::WeakUntil:
        no_time(p);
        o.stay = states(p.args[0]);
        o.goal = states(p.args[1]);
        o.weak = true;
        return;
      case ExprKind::Release: {  // a R b = b W (a & b)
        no_time(p);
        Bitset a = states(p.args[0]);
        o.stay = states(p.args[1]);
        o.goal = a & o.stay;
        o.weak = true;
        return;
      }
      default:
        throw Error::unsupported(
            "this path formula in a multi(...) objective (recur handles F, U, G, W, R and G F)");
    }
  }

  void reward(const Expr& e, mo::Objective& o) {
    int r = 0;
    if (!e.name.empty()) {
      r = m_.reward_index(e.name);
      if (r < 0) {
        std::vector<std::string> names;
        for (const auto& rs : m_.rewards) names.push_back(rs.name);
        h_.error(e.range,
                 "unknown reward structure \"" + e.name + "\"" + did_you_mean(e.name, names));
      }
    } else if (e.reward_index) {
      r = static_cast<int>(h_.integer(e.reward_index)) - 1;
      if (r < 0 || r >= static_cast<int>(m_.rewards.size()))
        h_.error(e.reward_index->range,
                 "reward structure " + std::to_string(r + 1) + " does not exist");
    } else if (m_.rewards.empty()) {
      h_.error(e.range, "the model has no reward structure");
    }
    const Expr& p = *e.args[0];
    if (p.kind != ExprKind::Cumul)
      throw Error::unsupported(
          "R[...] other than C and C<=k in multi(...) objectives (as in PRISM)");
    o.kind = mo::Kind::Reward;
    o.step_bound = upper_bound(p);
    const model::RewardStructure& rs = m_.rewards[static_cast<size_t>(r)];
    o.reward.assign(m_.num_choices(), 0.0);
    for (uint32_t s = 0; s < m_.num_states(); ++s)
      for (uint32_t row = m_.matrix.first_row(s); row < m_.matrix.end_row(s); ++row)
        o.reward[row] =
            (rs.has_state() ? rs.state[s] : 0.0) + (rs.has_choice() ? rs.choice[row] : 0.0);
  }

  const model::Model& m_;
  const MultiHooks& h_;
};

}  // namespace

bool is_multi(const ExprPtr& e) { return e && e->kind == ExprKind::Call && e->name == "multi"; }

void check_multi(const model::Model& m, const Expr& e, const MultiHooks& hooks, uint64_t max_states,
                 PropertyResult& result) {
  if (m.type == model::ModelType::Pomdp) throw Error::unsupported("multi(...) on a POMDP");
  if (m.initial_states.size() != 1)
    throw Error::unsupported(
        "multi(...) on a model with several initial states (PRISM computes multi-objective values "
        "from a single state)");
  mo::Query q;
  q.initial = m.initial_states.front();
  if (max_states) q.max_product_states = max_states;
  Reader reader(m, hooks);
  for (const auto& a : e.args) q.objectives.push_back(reader.objective(a));
  mo::Outcome out = mo::check(m, q);
  // Unless the final LP basis was checked exactly, the answer carries CLP's floating-point
  // tolerances, not a certified bound.
  result.unverified = !out.exact;
  if (out.exact && out.type == mo::Outcome::Type::Value && !std::isnan(out.value))
    result.enclosure = Bounds{out.value, out.value};
  switch (out.type) {
    case mo::Outcome::Type::Achievable:
      result.value = out.achievable;
      break;
    case mo::Outcome::Type::Value:
      result.value = out.value;
      break;
    case mo::Outcome::Type::Pareto:
      result.value = std::numeric_limits<double>::quiet_NaN();
      result.pareto = out.pareto;
      // A Pareto query has exactly two objectives, both =?: x is the first, y the second.
      for (size_t i = 0; i < 2 && i < e.args.size(); ++i) {
        std::string axis = hooks.text ? hooks.text(e.args[i]) : "";
        result.pareto_axes[i] = axis.empty() ? "objective " + std::to_string(i + 1) : axis;
      }
      break;
  }
}

}  // namespace recur::logic
