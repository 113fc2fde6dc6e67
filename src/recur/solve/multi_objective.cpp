// The product with the objectives' monitors, its end components, and the LPs over it (see
// multi_objective.h). Why the LP is exact: every strategy ends, almost surely, in an end
// component of the product, and the monitors' statuses are constant inside one, so each run's
// satisfaction of the until-like objectives is fixed by where it "stays"; a Büchi objective
// G F a is satisfied by staying in a component with an a-state (the stay strategy can visit
// all its states), which is why only its lower bounds and maxima are offered.
#include "recur/solve/multi_objective.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "recur/base/error.h"
#include "recur/lp/linear_program.h"
#include "recur/solve/scc.h"

namespace recur::solve::multi {

namespace {

enum Status : uint32_t { kPending = 0, kDone = 1, kFailed = 2 };

struct Key {
  uint32_t state, time;
  uint64_t memory;
  bool operator==(const Key&) const = default;
};

struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = k.memory * 0x9E3779B97F4A7C15ull;
    h ^= (uint64_t{k.state} << 20) ^ k.time;
    return std::hash<uint64_t>{}(h);
  }
};

/// The product of the MDP with the monitors of the until-like objectives and a saturating
/// step counter (0..horizon) when some objective has a step bound.
struct Product {
  model::SparseMatrix matrix;
  std::vector<uint32_t> state;   // model state per product state
  std::vector<uint32_t> time;    // step counter per product state
  std::vector<uint64_t> memory;  // monitor statuses, base 3, per product state
  std::vector<uint32_t> row;     // model row per product row
};

class Builder {
 public:
  Builder(const model::Model& m, const Query& q) : m_(m), q_(q) {
    uint64_t p = 1;
    for (size_t i = 0; i < q.objectives.size(); ++i) {
      const Objective& o = q.objectives[i];
      if (o.step_bound != kUnbounded) horizon_ = std::max(horizon_, o.step_bound);
      if (o.kind != Kind::Until) continue;
      if (until_.size() >= 39)
        throw Error::unsupported("multi(...) with more than 39 until objectives");
      until_.push_back(i);
      pow3_.push_back(p);
      p *= 3;
    }
  }

  uint32_t status(uint64_t memory, size_t u) const {
    return static_cast<uint32_t>((memory / pow3_[u]) % 3);
  }

  Product build() {
    Product p;
    p.matrix.group_start.clear();
    p.matrix.group_start.push_back(0);
    Key init{q_.initial, 0, advance(q_.initial, 0, 0)};
    index(init, p);
    for (uint32_t ps = 0; ps < p.state.size(); ++ps) {
      const uint32_t s = p.state[ps], t = p.time[ps];
      const uint64_t mem = p.memory[ps];
      const uint32_t t2 = std::min(t + 1, horizon_);
      for (uint32_t r = m_.matrix.first_row(s); r < m_.matrix.end_row(s); ++r) {
        auto cols = m_.matrix.row_cols(r);
        auto vals = m_.matrix.row_vals(r);
        for (size_t k = 0; k < cols.size(); ++k) {
          uint32_t succ = index(Key{cols[k], t2, advance(cols[k], t2, mem)}, p);
          p.matrix.cols.push_back(succ);
          p.matrix.vals.push_back(vals[k]);
        }
        p.matrix.close_row();
        p.row.push_back(r);
      }
      p.matrix.group_start.push_back(static_cast<uint32_t>(p.row.size()));
    }
    return p;
  }

 private:
  // The monitors' statuses after entering model state s at step t.
  uint64_t advance(uint32_t s, uint32_t t, uint64_t mem) const {
    for (size_t u = 0; u < until_.size(); ++u) {
      if (status(mem, u) != kPending) continue;
      const Objective& o = q_.objectives[until_[u]];
      const bool in_time = o.step_bound == kUnbounded || t <= o.step_bound;
      uint32_t next = kPending;
      if (o.goal.test(s) && in_time)
        next = kDone;
      else if (!o.stay.test(s) || (o.step_bound != kUnbounded && t >= o.step_bound))
        next = kFailed;
      mem += pow3_[u] * next;
    }
    return mem;
  }

  uint32_t index(const Key& k, Product& p) {
    auto [it, fresh] = ids_.try_emplace(k, static_cast<uint32_t>(p.state.size()));
    if (fresh) {
      if (p.state.size() >= q_.max_product_states)
        throw Error::unsupported("multi-objective product with more than " +
                                 std::to_string(q_.max_product_states) + " states");
      p.state.push_back(k.state);
      p.time.push_back(k.time);
      p.memory.push_back(k.memory);
    }
    return it->second;
  }

  const model::Model& m_;
  const Query& q_;
  uint32_t horizon_ = 0;
  std::vector<size_t> until_;  // objective index per monitor
  std::vector<uint64_t> pow3_;
  std::unordered_map<Key, uint32_t, KeyHash> ids_;
};

bool minimised_reward(const Objective& o) {
  return o.kind == Kind::Reward && (o.sense == Sense::AtMost || o.sense == Sense::Min);
}
bool is_query(const Objective& o) { return o.sense == Sense::Max || o.sense == Sense::Min; }

using Expr = std::vector<std::pair<int, double>>;  // sparse linear form over LP columns

/// The flow LP over the product: flow rows, one column per choice and per stay, and each
/// objective's linear form.
struct FlowLp {
  lp::LinearProgram program;
  std::vector<Expr> objective;
};

FlowLp flow_lp(const Product& p, const Query& q, const Builder& b) {
  const uint32_t n = static_cast<uint32_t>(p.state.size());
  const auto& objs = q.objectives;
  FlowLp f;
  f.objective.resize(objs.size());
  for (uint32_t s = 0; s < n; ++s) {
    const double inflow = s == 0 ? 1.0 : 0.0;  // the initial product state is state 0
    f.program.add_row(inflow, inflow);
  }
  // A choice earning a minimised reward cannot be used forever (PRISM drops them before
  // looking for end components to stay in).
  Bitset eligible(p.matrix.num_rows(), true);
  for (uint32_t s = 0; s < n; ++s) {
    for (uint32_t r = p.matrix.first_row(s); r < p.matrix.end_row(s); ++r) {
      // Outflow 1 at s, inflow -p at each successor (a self-loop's two entries are summed
      // by the LP layer, exactly by exact_vertex).
      lp::Column c;
      c.rows.push_back(static_cast<int>(s));
      c.values.push_back(1.0);
      auto cols = p.matrix.row_cols(r);
      auto vals = p.matrix.row_vals(r);
      for (size_t k = 0; k < cols.size(); ++k) {
        c.rows.push_back(static_cast<int>(cols[k]));
        c.values.push_back(-vals[k]);
      }
      const int col = f.program.add_column(std::move(c));
      for (size_t j = 0; j < objs.size(); ++j) {
        const Objective& o = objs[j];
        if (o.kind != Kind::Reward) continue;
        if (o.step_bound != kUnbounded && p.time[s] >= o.step_bound) continue;
        const double w = o.reward[p.row[r]];
        if (w == 0) continue;
        f.objective[j].emplace_back(col, w);
        if (minimised_reward(o)) eligible.reset(r);
      }
    }
  }
  // Stay columns: one per state of an end component, counted by the objectives it meets.
  Components mecs = maximal_end_components(p.matrix, Bitset(n, true), &eligible);
  std::vector<std::vector<uint8_t>> meets(mecs.count, std::vector<uint8_t>(objs.size(), 0));
  std::vector<bool> seen(mecs.count, false);
  for (uint32_t s = 0; s < n; ++s) {
    const uint32_t c = mecs.of[s];
    if (c == kNoComponent) continue;
    size_t u = 0;
    for (size_t j = 0; j < objs.size(); ++j) {
      const Objective& o = objs[j];
      if (o.kind == Kind::Until) {
        // Statuses only move away from pending, so they are constant on a component.
        const uint32_t st = b.status(p.memory[s], u++);
        if (!seen[c]) meets[c][j] = st == kDone || (st == kPending && o.weak);
      } else if (o.kind == Kind::Buchi && o.goal.test(p.state[s])) {
        meets[c][j] = 1;
      }
    }
    seen[c] = true;
  }
  for (uint32_t s = 0; s < n; ++s) {
    const uint32_t c = mecs.of[s];
    if (c == kNoComponent) continue;
    lp::Column col;
    col.rows.push_back(static_cast<int>(s));
    col.values.push_back(1.0);
    const int id = f.program.add_column(std::move(col));
    for (size_t j = 0; j < objs.size(); ++j)
      if (meets[c][j]) f.objective[j].emplace_back(id, 1.0);
  }
  return f;
}

double scale_of(const Objective& o) { return std::max(1.0, std::fabs(o.bound)); }

void add_row(lp::LinearProgram& lp, const Expr& e, double lo, double hi) {
  const int row = lp.add_row(lo, hi);
  for (const auto& [c, w] : e) {
    lp.columns[static_cast<size_t>(c)].rows.push_back(row);
    lp.columns[static_cast<size_t>(c)].values.push_back(w);
  }
}

double value_of(const Expr& e, const lp::LpSolution& s) {
  double v = 0;
  for (const auto& [c, w] : e) v += w * s.primal[static_cast<size_t>(c)];
  return v;
}

/// `lp` with the cost -e (the LP layer minimises).
lp::LinearProgram with_cost(lp::LinearProgram lp, const Expr& e) {
  for (auto& c : lp.columns) c.cost = 0;
  for (const auto& [c, w] : e) lp.columns[static_cast<size_t>(c)].cost -= w;
  return lp;
}

/// Solves `lp`; nullopt if unbounded. An infeasible flow LP (no strategy keeps every
/// minimised reward finite) is returned as such.
std::optional<lp::LpSolution> solve_counted(const lp::LinearProgram& lp, Outcome& out) {
  ++out.lp_solves;
  lp::LpSolution s = lp::solve_lp(lp);
  if (s.status == lp::Status::Unbounded) return std::nullopt;
  if (s.status != lp::Status::Optimal && s.status != lp::Status::Infeasible)
    throw Error::unsupported(std::string("multi-objective LP: the LP solver reports \"") +
                             lp::to_string(s.status) + "\"");
  return s;
}

std::optional<lp::LpSolution> maximise(const lp::LinearProgram& lp, const Expr& e, Outcome& out) {
  return solve_counted(with_cost(lp, e), out);
}

Error infinite_minimum() {
  return Error::unsupported("multi(...) where every strategy makes a minimised reward infinite");
}

Expr scaled(const Expr& e, double w) {
  Expr out;
  for (const auto& [c, x] : e) out.emplace_back(c, x * w);
  return out;
}

Expr sum(const Expr& a, const Expr& b) {
  Expr out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

double clamp_value(const Objective& o, double v) {
  if (o.kind != Kind::Reward) return std::clamp(v, 0.0, 1.0);
  return std::max(v, 0.0);
}

// The vertices of the 2D frontier by the weighted-sum (chord) method: between two frontier
// points, the LP with the chord's normal as weights either finds a point beyond the chord
// (a new vertex) or shows the chord is a facet.
void pareto(const FlowLp& f, const Query& q, Outcome& out) {
  const Objective& o1 = q.objectives[0];
  const Objective& o2 = q.objectives[1];
  const double s1 = o1.sense == Sense::Max ? 1.0 : -1.0;
  const double s2 = o2.sense == Sense::Max ? 1.0 : -1.0;
  const Expr f1 = scaled(f.objective[0], s1), f2 = scaled(f.objective[1], s2);
  using Point = std::array<double, 2>;  // signed (both maximised)
  auto point = [&](const lp::LpSolution& s) { return Point{value_of(f1, s), value_of(f2, s)}; };
  auto unbounded = [] {
    return Error::unsupported(
        "a Pareto curve with an objective that is unbounded (infinite reward)");
  };
  // The extreme point of one objective, the other maximised among its optima.
  auto extreme = [&](const Expr& a, const Expr& b) {
    auto s = maximise(f.program, a, out);
    if (!s) throw unbounded();
    if (s->status != lp::Status::Optimal) throw infinite_minimum();
    const double best = value_of(a, *s);
    // At the optimum; if the floating-point LP finds that infeasible, slightly below it.
    lp::LinearProgram lp = f.program;
    add_row(lp, a, best, lp::kInfinity);
    auto t = maximise(lp, b, out);
    if (t && t->status != lp::Status::Optimal) {
      lp = f.program;
      add_row(lp, a, best - 1e-9 * std::max(1.0, std::fabs(best)), lp::kInfinity);
      t = maximise(lp, b, out);
    }
    if (!t) throw unbounded();
    if (t->status != lp::Status::Optimal) throw infinite_minimum();
    return point(*t);
  };
  const Point a = extreme(f1, f2), b = extreme(f2, f1);
  std::vector<Point> pts{a};
  std::function<void(const Point&, const Point&, int)> refine = [&](const Point& l, const Point& r,
                                                                    int depth) {
    const double w1 = r[1] - l[1], w2 = l[0] - r[0];  // normal of the chord, outwards
    if (w1 <= q.tolerance && w2 <= q.tolerance) return;
    if (depth > 40 || out.pareto.size() + pts.size() > 1000) return;
    auto s = maximise(f.program, sum(scaled(f1, w1), scaled(f2, w2)), out);
    if (!s) throw unbounded();
    if (s->status != lp::Status::Optimal) throw infinite_minimum();
    const Point c = point(*s);
    const double gain = w1 * c[0] + w2 * c[1] - (w1 * l[0] + w2 * l[1]);
    const double norm = std::max({1.0, std::fabs(c[0]), std::fabs(c[1])}) * std::hypot(w1, w2);
    if (gain <= q.tolerance * norm) return;
    refine(l, c, depth + 1);
    pts.push_back(c);
    refine(c, r, depth + 1);
  };
  refine(a, b, 0);
  pts.push_back(b);
  for (const Point& p : pts) {
    Point v{clamp_value(o1, s1 * p[0]), clamp_value(o2, s2 * p[1])};
    if (out.pareto.empty() || std::fabs(out.pareto.back()[0] - v[0]) > q.tolerance ||
        std::fabs(out.pareto.back()[1] - v[1]) > q.tolerance)
      out.pareto.push_back(v);
  }
  std::sort(out.pareto.begin(), out.pareto.end());
}

}  // namespace

Outcome check(const model::Model& m, const Query& q) {
  Outcome out;
  std::vector<size_t> queries, bounds;
  for (size_t j = 0; j < q.objectives.size(); ++j) {
    const Objective& o = q.objectives[j];
    (is_query(o) ? queries : bounds).push_back(j);
    if (o.kind == Kind::Reward)
      for (double w : o.reward)
        if (w < 0) throw Error::unsupported("multi-objective queries with negative rewards");
    if (o.kind == Kind::Buchi && (o.sense == Sense::AtMost || o.sense == Sense::Min))
      throw Error::unsupported("an upper bound or minimum on P[G F ...] in multi(...)");
  }
  if (queries.size() > 2)
    throw Error::unsupported(
        "multi(...) with more than two =? objectives (Pareto sets in 3 or more dimensions)");
  if (queries.size() == 2 && !bounds.empty())
    throw Error::unsupported(
        "a Pareto curve (two =? objectives) together with bounded objectives, as in PRISM");

  Builder builder(m, q);
  const Product p = builder.build();
  out.product_states = p.state.size();
  FlowLp f = flow_lp(p, q, builder);
  out.lp_rows = f.program.rows.size();
  out.lp_columns = f.program.columns.size();

  if (queries.size() == 2) {
    out.type = Outcome::Type::Pareto;
    pareto(f, q, out);
    return out;
  }

  // Phase 1: the largest margin delta by which all bounds can be met together (in units of
  // max(1, |bound|)); its sign decides them unless it is within the tolerance of 0.
  if (!bounds.empty()) {
    lp::LinearProgram lp = f.program;
    lp::Column delta;
    delta.lower = -lp::kInfinity;
    delta.upper = 1;
    const int d = lp.add_column(delta);
    for (size_t j : bounds) {
      const Objective& o = q.objectives[j];
      Expr e = f.objective[j];
      const bool ge = o.sense == Sense::AtLeast;
      e.emplace_back(d, ge ? -scale_of(o) : scale_of(o));
      if (ge)
        add_row(lp, e, o.bound, lp::kInfinity);
      else
        add_row(lp, e, -lp::kInfinity, o.bound);
    }
    ++out.lp_solves;
    for (auto& c : lp.columns) c.cost = 0;
    lp.columns[static_cast<size_t>(d)].cost = -1;
    lp::LpSolution s = lp::solve_lp(lp);
    if (s.status == lp::Status::Infeasible) throw infinite_minimum();
    if (s.status != lp::Status::Optimal)
      throw Error::unsupported(std::string("multi-objective LP: the LP solver reports \"") +
                               lp::to_string(s.status) + "\"");
    double margin = s.primal[static_cast<size_t>(d)];
    // The final basis recomputed exactly decides (when the LP is small enough): a feasible
    // vertex with delta >= 0 meets the bounds, an optimal one with delta < 0 shows that they
    // cannot be met. Otherwise the floating-point margin decides, unless it is too small.
    auto v = lp::exact_vertex(lp, s);
    if (v && v->feasible && v->objective_sign <= 0) {
      margin = 1;
      out.exact = true;
    } else if (v && v->feasible && v->optimal) {
      margin = -1;
      out.exact = true;
    } else if (std::fabs(margin) <= q.tolerance) {
      throw Error::unsupported(
          "deciding multi(...): the bounds can be met only within the LP's tolerance (margin " +
          std::to_string(margin) + "), too close to decide from a floating-point LP");
    }
    if (margin < 0) {
      out.type = queries.empty() ? Outcome::Type::Achievable : Outcome::Type::Value;
      out.achievable = false;
      out.value = std::numeric_limits<double>::quiet_NaN();
      return out;
    }
    if (queries.empty()) {
      out.type = Outcome::Type::Achievable;
      out.achievable = true;
      return out;
    }
  }

  // Phase 2: the optimum of the =? objective subject to the exact bounds.
  if (queries.empty()) throw Error::internal("multi(...) without objectives");
  const Objective& o = q.objectives[queries[0]];
  lp::LinearProgram lp = f.program;
  for (size_t j : bounds) {
    const Objective& c = q.objectives[j];
    if (c.sense == Sense::AtLeast)
      add_row(lp, f.objective[j], c.bound, lp::kInfinity);
    else
      add_row(lp, f.objective[j], -lp::kInfinity, c.bound);
  }
  const double sign = o.sense == Sense::Max ? 1.0 : -1.0;
  const lp::LinearProgram costed = with_cost(lp, scaled(f.objective[queries[0]], sign));
  auto s = solve_counted(costed, out);
  out.type = Outcome::Type::Value;
  out.exact = false;
  if (!s) {
    if (o.sense == Sense::Min) throw Error::internal("multi-objective LP unbounded below");
    out.value = std::numeric_limits<double>::infinity();
    return out;
  }
  if (s->status != lp::Status::Optimal) {
    // Without bounds, an empty flow LP means that every strategy earns the minimised reward
    // forever (the only minimised reward is the =? one).
    if (!bounds.empty() || o.kind != Kind::Reward || o.sense != Sense::Min)
      throw infinite_minimum();
    out.value = std::numeric_limits<double>::infinity();
    return out;
  }
  out.value = clamp_value(o, value_of(f.objective[queries[0]], *s));
  // An exactly optimal basis gives the exact optimum (the cost is -sign * objective).
  if (auto v = lp::exact_vertex(costed, *s); v && v->feasible && v->optimal) {
    out.value = -sign * v->objective;
    out.exact = true;
  }
  return out;
}

}  // namespace recur::solve::multi
