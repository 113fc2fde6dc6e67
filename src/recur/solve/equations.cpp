// Solving Bellman equations over explicit models (PRISM's explicit value iteration,
// mvMultMinMax / mvMultRewMinMax, and its stopping rule).
//
// 1. Acyclic case: a depth-first search over the unknown states (explicit stack) looks for a
//    topological order; if the only cycles are self-loops, one backward pass in that order
//    solves the equations exactly: a choice with self-loop probability p < 1 is worth
//    (reward + sum over other successors) / (1 - p), the value of repeating it until it
//    leaves, and a pure self-loop is worth 0 (or +Infinity with positive reward).
// 2. Value iteration (Jacobi or Gauss-Seidel) from the caller's start vector, which lies
//    below the least fixed point, stopping when max_s |x'(s)-x(s)| / |x'(s)| < epsilon
//    (absolute when not relative), exactly as PRISM does; hitting max_iterations clears
//    SolveStats::converged.
// 3. Interval iteration (Haddad & Monmege 2014; Baier, Klein, Leuschner, Parker, Wunderlich,
//    CAV 2017): a lower and an upper sequence, both monotone, until every half-width is
//    below epsilon; the midpoint is reported. It is sound when the unknown part has a unique
//    fixed point (callers collapse or exclude end components first). When the caller has no
//    upper bound (rewards), one is guessed above the converged lower values and accepted only
//    if one Bellman step does not increase it, which proves it is above the least fixed
//    point (optimistic value iteration, Hartmanns & Kaminski, CAV 2020).
#include "recur/solve/equations.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <thread>

#include "recur/base/huge_vector.h"
#include "recur/solve/block_iteration.h"
#include "recur/solve/block_schedule.h"
#include "recur/solve/certify.h"
#include "recur/solve/graph.h"
#include "recur/solve/interval_update.h"
#include "recur/solve/policy_iteration.h"
#include "recur/solve/scc.h"

namespace recur::solve {

namespace {

inline bool better(Direction dir, double a, double b) {
  return dir == Direction::Max ? a > b : a < b;
}

inline double row_reward(const Equations& eq, uint32_t s, uint32_t r) {
  double v = 0;
  if (eq.state_reward && !eq.state_reward->empty()) v += (*eq.state_reward)[s];
  if (eq.choice_reward && !eq.choice_reward->empty()) v += (*eq.choice_reward)[r];
  return v;
}

// eq with an empty list of unknown states, made without copying that list.
Equations without_unknown(const Equations& eq) {
  Equations e;
  e.matrix = eq.matrix;
  e.state_reward = eq.state_reward;
  e.choice_reward = eq.choice_reward;
  e.allowed = eq.allowed;
  e.dir = eq.dir;
  e.known_positive = eq.known_positive;
  return e;
}

inline double difference(double next, double prev, bool relative) {
  if (next == prev) return 0;  // also both infinite
  double d = std::fabs(next - prev);
  if (relative && next != 0) d /= std::fabs(next);
  return d;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A reverse topological order of the unknown states (successors first), or false if the
// unknown part has a cycle other than a self-loop. `done(s)` is called as each state closes,
// in that order: its successors are closed already, and their entries are still in cache.
template <class Done>
bool acyclic_order(const Equations& eq, const Bitset& unknown, std::vector<uint32_t>& order,
                   Done done) {
  const model::SparseMatrix& m = *eq.matrix;
  uint32_t n = m.num_states();
  // Models whose exploration order is topological (every transition of an unknown state goes
  // to a higher-numbered state, itself or a known state: nand, with its step counter) need no
  // search: decreasing ids are the order, found by one sequential scan of their rows.
  bool forward = true;
  for (size_t i = 0; i < eq.unknown.size() && forward; ++i) {
    const uint32_t s = eq.unknown[i];
    for (uint32_t r = m.first_row(s); r < m.end_row(s) && forward; ++r) {
      if (eq.allowed && !eq.allowed->test(r)) continue;
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
        if (const uint32_t t = m.cols[e]; t < s && unknown.test(t)) {
          forward = false;
          break;
        }
    }
  }
  if (forward) {
    order.assign(eq.unknown.rbegin(), eq.unknown.rend());
    for (uint32_t s : order) done(s);
    return true;
  }
  std::vector<uint8_t> color = huge_vector<uint8_t>(n, 0);  // 0 new, 1 open, 2 done
  struct Frame {
    uint32_t state, row;
    uint64_t pos;
  };
  std::vector<Frame> frames;
  order.clear();
  order.reserve(eq.unknown.size());
  for (uint32_t root : eq.unknown) {
    if (color[root]) continue;
    color[root] = 1;
    frames.push_back({root, m.first_row(root), m.row_start[m.first_row(root)]});
    while (!frames.empty()) {
      Frame& f = frames.back();
      uint32_t end = m.end_row(f.state);
      uint32_t next = kNoState;
      while (f.row < end) {
        if ((eq.allowed && !eq.allowed->test(f.row)) || f.pos >= m.row_start[f.row + 1]) {
          ++f.row;
          if (f.row < end) f.pos = m.row_start[f.row];
          continue;
        }
        uint32_t w = m.cols[f.pos++];
        if (w == f.state || !unknown.test(w) || color[w] == 2) continue;
        if (color[w] == 1) return false;
        next = w;
        break;
      }
      if (next != kNoState) {
        color[next] = 1;
        frames.push_back({next, m.first_row(next), m.row_start[m.first_row(next)]});
        continue;
      }
      color[f.state] = 2;
      order.push_back(f.state);
      done(f.state);
      frames.pop_back();
    }
  }
  return true;
}

// The exact value of s given final values of all its other successors.
double exact_update(const Equations& eq, uint32_t s, const std::vector<double>& x) {
  const model::SparseMatrix& m = *eq.matrix;
  bool found = false;
  double best = 0;
  for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) {
    if (eq.allowed && !eq.allowed->test(r)) continue;
    double self = 0, rest = 0;
    auto cols = m.row_cols(r);
    auto vals = m.row_vals(r);
    for (size_t i = 0; i < cols.size(); ++i) {
      if (cols[i] == s)
        self += vals[i];
      else
        rest += vals[i] * x[cols[i]];
    }
    double rew = row_reward(eq, s, r);
    double q;
    if (self >= 1.0 - 1e-15)
      q = rew > 0 ? kInfinity : 0.0;
    else
      q = (rew + rest) / (1.0 - self);
    if (!found || better(eq.dir, q, best)) best = q;
    found = true;
  }
  if (!found) return eq.state_reward && !eq.state_reward->empty() ? (*eq.state_reward)[s] : 0;
  return best;
}

// Plain value iteration; returns the stats (iterations accumulate onto `stats`).
void value_iteration(const Equations& eq, std::vector<double>& x, double epsilon, bool relative,
                     uint32_t max_iterations, bool gauss_seidel, SolveStats& stats) {
  std::vector<double> y;
  if (!gauss_seidel) y = x;
  stats.converged = false;
  for (uint32_t it = 0; it < max_iterations; ++it) {
    double diff = 0;
    if (gauss_seidel) {
      for (uint32_t s : eq.unknown) {
        double v = bellman(eq, s, x.data(), nullptr);
        double d = difference(v, x[s], relative);
        if (d > diff) diff = d;
        x[s] = v;
      }
    } else {
      for (uint32_t s : eq.unknown) {
        double v = bellman(eq, s, x.data(), nullptr);
        double d = difference(v, x[s], relative);
        if (d > diff) diff = d;
        y[s] = v;
      }
      x.swap(y);
    }
    ++stats.iterations;
    stats.residual = diff;
    if (diff < epsilon) {
      stats.converged = true;
      // Jacobi: y holds the previous iterate now; keep x, which is the newest.
      return;
    }
  }
}

// One sweep for both bounds; returns the largest relative/absolute half-width.
double interval_sweep(const Equations& eq, std::vector<double>& lo, std::vector<double>& hi,
                      std::vector<double>& lo2, std::vector<double>& hi2, bool gauss_seidel,
                      bool relative) {
  double width = 0;
  std::vector<double>& lo_out = gauss_seidel ? lo : lo2;
  std::vector<double>& hi_out = gauss_seidel ? hi : hi2;
  for (uint32_t s : eq.unknown) {
    double l = bellman(eq, s, lo.data(), nullptr);
    double h = bellman(eq, s, hi.data(), nullptr);
    if (l < lo[s]) l = lo[s];  // keep both sequences monotone despite rounding
    if (h > hi[s]) h = hi[s];
    lo_out[s] = l;
    hi_out[s] = h;
    double half = (h - l) / 2;
    if (relative) {
      double mid = std::fabs(l + half);
      half = mid > 0 ? half / mid : (half > 0 ? kInfinity : 0);
    }
    if (half > width) width = half;
  }
  if (!gauss_seidel) {
    lo.swap(lo2);
    hi.swap(hi2);
  }
  return width;
}

void interval_iteration(const Equations& eq, std::vector<double>& lo, std::vector<double>& hi,
                        const SolveOptions& opts, SolveStats& stats) {
  std::vector<double> lo2, hi2;
  if (!opts.gauss_seidel) {
    lo2 = lo;
    hi2 = hi;
  }
  stats.converged = false;
  for (uint32_t it = stats.iterations; it < opts.max_iterations; ++it) {
    double width = interval_sweep(eq, lo, hi, lo2, hi2, opts.gauss_seidel, opts.relative);
    ++stats.iterations;
    stats.residual = width;
    if (width <= opts.epsilon) {
      stats.converged = true;
      break;
    }
  }
}

// Optimistic guess of an upper bound above the converged lower values, then verification:
// iterate hi <- max(hi, F(hi)) until one step raises no state (then F(hi) <= hi, so hi is a
// post-fixed point and above the least fixed point), for at most `budget` steps. A uniform
// guess alone can fail where the optimal choice earns nothing; raising the states that F
// pushes up spreads the slack of the rewarded states backwards. Only raising, rather than
// hi <- F(hi), matters: the sequence is then monotone and bounded (F(hi) - x* is at most
// the largest excess of hi over the fixed point x*), so in floating point it must come to
// rest, whereas F alone can oscillate for ever on a periodic cycle through a state that
// earns nothing (s -> t -> s: the excess of the guess swaps between s and t each step and
// one of them always goes up). The exact rational cross-check (tests/unit/solve/
// exact_test.cpp) found such DTMCs and MDPs, where --sound ran into max_iterations.
bool guess_upper(const Equations& eq, const std::vector<double>& lo, double delta,
                 std::vector<double>& hi, uint32_t budget, SolveStats& stats) {
  hi = lo;
  for (uint32_t s : eq.unknown) hi[s] = lo[s] + std::max(std::fabs(lo[s]) * delta, delta);
  std::vector<double> next = hi;
  for (uint32_t k = 0; k < budget; ++k) {
    bool none_rose = true;
    for (uint32_t s : eq.unknown) {
      double v = bellman(eq, s, hi.data(), nullptr);
      if (v > hi[s]) none_rose = false;
      next[s] = std::max(v, hi[s]);
    }
    ++stats.iterations;
    hi.swap(next);
    if (none_rose) return true;
  }
  return false;
}

// The unknown states whose least fixed point is positive (all others are exactly 0):
// for Max, some allowed row earns or reaches a positive state; for Min, every allowed row
// does. Interval iteration needs this, as a relative gap never closes at a true 0.
std::vector<uint32_t> positive_unknown(const Equations& eq, const Bitset& unknown,
                                       const std::vector<double>& x) {
  const model::SparseMatrix& m = *eq.matrix;
  uint32_t n = m.num_states();
  Predecessors pre = predecessors(m);
  std::vector<uint32_t> pending = huge_vector<uint32_t>(n, 0);
  for (uint32_t s : eq.unknown)
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
      if (!eq.allowed || eq.allowed->test(r)) ++pending[s];
  std::vector<char> row_pos = huge_vector<char>(m.num_rows(), 0);
  Bitset pos(n);
  std::vector<uint32_t> queue;
  auto mark_row = [&](uint32_t r) {
    if (row_pos[r]) return;
    row_pos[r] = 1;
    uint32_t s = pre.owner(r);
    if (pos.test(s)) return;
    if (eq.dir == Direction::Max || --pending[s] == 0) {
      pos.set(s);
      queue.push_back(s);
    }
  };
  for (uint32_t t = 0; t < n; ++t)
    if (!unknown.test(t) && x[t] > 0) queue.push_back(t);
  for (uint32_t s : eq.unknown)
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
      if ((!eq.allowed || eq.allowed->test(r)) && row_reward(eq, s, r) > 0) mark_row(r);
  for (size_t head = 0; head < queue.size(); ++head) {
    uint32_t t = queue[head];
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t r = pre.row[e];
      if (unknown.test(pre.owner(r)) && (!eq.allowed || eq.allowed->test(r))) mark_row(r);
    }
  }
  std::vector<uint32_t> out;
  for (uint32_t s : eq.unknown)
    if (pos.test(s)) out.push_back(s);
  return out;
}

}  // namespace

double bellman(const Equations& eq, uint32_t s, const double* x, uint32_t* best_row) {
  const model::SparseMatrix& m = *eq.matrix;
  const double* vals = m.vals.data();
  const uint32_t* cols = m.cols.data();
  const double* cr =
      eq.choice_reward && !eq.choice_reward->empty() ? eq.choice_reward->data() : nullptr;
  double sr = eq.state_reward && !eq.state_reward->empty() ? (*eq.state_reward)[s] : 0;
  bool found = false;
  double best = 0;
  for (uint32_t r = m.group_start[s], end = m.group_start[s + 1]; r < end; ++r) {
    if (eq.allowed && !eq.allowed->test(r)) continue;
    double v = cr ? cr[r] : 0;
    for (uint64_t e = m.row_start[r], ee = m.row_start[r + 1]; e < ee; ++e)
      v += vals[e] * x[cols[e]];
    if (!found || better(eq.dir, v, best)) {
      best = v;
      if (best_row) *best_row = r;
    }
    found = true;
  }
  return best + sr;
}

namespace {

// Within the requested precision: every half-width max(hi - x, x - lo) at most epsilon
// (relative to |x| when relative).
bool precise(const Equations& eq, const std::vector<double>& x, const std::vector<double>& lo,
             const std::vector<double>& hi, const SolveOptions& opts) {
  for (uint32_t s : eq.unknown) {
    double half = std::max(hi[s] - x[s], x[s] - lo[s]);
    if (!(half <= opts.epsilon * (opts.relative ? std::fabs(x[s]) : 1.0))) return false;
  }
  return true;
}

// The rows bellman() picks under x, per unknown state.
std::vector<uint32_t> greedy_rows(const Equations& eq, const std::vector<double>& x) {
  std::vector<uint32_t> rows(eq.matrix->num_states(), kNoState);
  for (uint32_t s : eq.unknown) bellman(eq, s, x.data(), &rows[s]);
  return rows;
}

// Certifies the one-pass solution of an acyclic problem: the policy equations for y are
// acyclic too and solved by the same backward pass.
bool certify_acyclic(const Equations& eq, const std::vector<double>& x,
                     const std::vector<uint32_t>& order, Enclosure& out, SolveStats& stats) {
  std::vector<uint32_t> rows = greedy_rows(eq, x);
  Bitset chosen(eq.matrix->num_rows());
  for (uint32_t s : eq.unknown) {
    if (rows[s] == kNoState) return false;
    chosen.set(rows[s]);
  }
  uint32_t n = eq.matrix->num_states();
  std::vector<double> w(n, 0.0), y(n, 0.0);
  Equations ey;
  ey.matrix = eq.matrix;
  ey.unknown = eq.unknown;
  ey.state_reward = &w;
  ey.allowed = &chosen;
  ey.dir = Direction::Max;
  PolicySolve solve_policy = [&](std::vector<double>& v) {
    for (size_t i = 0; i < eq.unknown.size(); ++i) w[eq.unknown[i]] = v[i];
    for (uint32_t s : order) y[s] = exact_update(ey, s, y);
    for (size_t i = 0; i < eq.unknown.size(); ++i) v[i] = y[eq.unknown[i]];
  };
  return certify(eq, x, rows, solve_policy, out.lower, out.upper, stats);
}

// Policy iteration plus certification; true with x and `out` filled when it worked.
bool direct_solve(const Equations& eq, std::vector<double>& x, Enclosure& out, SolveStats& stats) {
  std::vector<double> cand = x;
  std::vector<uint32_t> rows(eq.matrix->num_states(), kNoState);
  ProfileLU lu;
  if (!policy_iteration(eq, cand, rows, lu, DirectLimits{}, stats)) return false;
  PolicySolve solve_policy = [&](std::vector<double>& v) { lu.solve(v); };
  if (!certify(eq, cand, rows, solve_policy, out.lower, out.upper, stats)) return false;
  x = std::move(cand);
  return true;
}

// Block by block (topological value iteration's order, Dai et al. 2011, with direct
// solves): the SCCs of the unknown part, successors first, each solved by policy iteration
// with the states it reaches fixed at their values, and certified with the bounds of those
// states: with r the residual of the candidate x on the block, w = |r| + 1e-13 |x| and d the
// half-widths of the states the block reaches, h = (I - P)^{-1} (4w + P_out d) on the
// block (the same factorisation), and x -/+ h are checked by verify_bound against the
// downstream bounds (for the policy's row, b + P_in (x + h) + P_out (x + d) =
// x + r + h - 4w <= x + h - 3w, likewise below; other rows and rounding are what the
// check's rounds repair). The widths add up along the SCC graph instead of multiplying, and
// a state that fans out to every SCC (the initial state of many models) no longer widens
// one large LU profile. A block whose factorisation would be too costly (a policy round
// above 2e7 multiply-adds, i.e. about a hundredth of a second), or whose solve does not
// certify, gets interval iteration instead (interval_block), with the same downstream
// bounds. False (x reset to 0, the start value, on the unknown states) when some block can be
// solved neither way; true with x and `out` filled otherwise, precise or not.
bool block_solve(const Equations& eq, std::vector<double>& x, Enclosure& out,
                 std::optional<double> upper, const SolveOptions& opts, SolveStats& stats) {
  const model::SparseMatrix& m = *eq.matrix;
  uint32_t n = m.num_states();
  Bitset unknown(n);
  for (uint32_t s : eq.unknown) unknown.set(s);
  Components comp = strongly_connected(m, unknown, eq.allowed);
  if (comp.count < 2) return false;
  // The states of each component, in increasing order (eq.unknown is increasing).
  std::vector<uint32_t> start(comp.count + 1, 0), members(eq.unknown.size());
  for (uint32_t s : eq.unknown) ++start[comp.of[s] + 1];
  for (uint32_t k = 0; k < comp.count; ++k) start[k + 1] += start[k];
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t s : eq.unknown) members[fill[comp.of[s]]++] = s;
  }
  // The solving order, then the component of each state (4 bytes per state) is not needed: it
  // goes before the bounds are made, the check's peak on crowds.
  std::vector<std::vector<uint32_t>> levels = component_levels(m, comp, start, members, eq.allowed);
  release(comp.of);
  // The unknown states start at 0 (the caller's valid lower bound), so no copy of the start
  // vector is kept: a block that fails restarts from 0.
  std::vector<double> lo = huge_copy(x), hi = huge_copy(x);
  auto fail = [&] {
    for (uint32_t s : eq.unknown) x[s] = 0;
    return false;
  };
  // A policy round above 2e7 multiply-adds (about a hundredth of a second) costs more than the
  // interval iteration of block_iteration.h on such blocks (consensus N=6: 25 rounds on
  // 5,815-state blocks took 0.45 s each, the interval iteration a tenth of that).
  DirectLimits limits;
  limits.max_flops = 2e7;
  // What one thread needs of its own: blocks of one level write disjoint entries of x, lo
  // and hi, and read only entries of lower levels, which are final. The state -> local
  // index map (4 bytes per state) is shared likewise: a block sets and clears the entries of
  // its own states only, and reads those and the entries of the lower levels it leads to,
  // which stay unset while the level runs (blocks of one level do not reach each other).
  struct Worker {
    Equations block;
    SolveStats stats;
    std::vector<double> h;
    std::vector<uint32_t> rows;  // the policy of the block being solved, in its local order
  };
  BlockWorkspace ws(m);
  std::vector<Worker> workers;
  workers.push_back({without_unknown(eq), {}, {}, {}});
  // Solves component k with worker w; false when it can be solved neither way.
  auto solve_block = [&](uint32_t k, Worker& w) {
    // A single state (most blocks of crowds and nand) needs no solve: its update from the
    // blocks it reaches is exact, and the same pass gives its bounds.
    if (start[k + 1] - start[k] == 1 && interval_update(eq, members[start[k]], x, lo, hi))
      return true;
    Equations& block = w.block;
    SolveStats& st = w.stats;
    std::vector<double>& h = w.h;
    block.unknown.assign(members.begin() + start[k], members.begin() + start[k + 1]);
    auto by_intervals = [&] {
      for (uint32_t s : block.unknown) lo[s] = 0;
      if (interval_block(block, lo, hi, upper, opts, st, &ws.local) == BlockOutcome::Failed)
        return false;
      for (uint32_t s : block.unknown) x[s] = lo[s] + (hi[s] - lo[s]) / 2;
      return true;
    };
    ProfileLU lu;
    std::vector<uint32_t>& rows = w.rows;
    if (!block_policy_iteration(block, x, rows, lu, limits, ws, st)) return by_intervals();
    std::vector<uint32_t>& local = ws.local;
    for (uint32_t i = 0; i < block.unknown.size(); ++i) local[block.unknown[i]] = i;
    h.assign(block.unknown.size(), 0.0);
    bool finite = true;
    for (size_t i = 0; i < block.unknown.size(); ++i) {
      uint32_t s = block.unknown[i], r = rows[i];
      double v = row_reward(eq, s, r), out_width = 0;
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) {
        uint32_t t = m.cols[e];
        v += m.vals[e] * x[t];
        if (local[t] == kNoState) out_width += m.vals[e] * std::max(hi[t] - x[t], x[t] - lo[t]);
      }
      if (!std::isfinite(v) || !std::isfinite(x[s]) || !std::isfinite(out_width)) finite = false;
      h[i] = 4 * (std::fabs(v - x[s]) + 1e-13 * std::fabs(x[s])) + out_width;
    }
    for (uint32_t s : block.unknown) local[s] = kNoState;
    bool certified = finite;
    if (certified) {
      lu.solve(h);
      for (size_t i = 0; i < block.unknown.size() && certified; ++i) {
        if (!(h[i] >= 0) || !std::isfinite(h[i])) {
          certified = false;
          break;
        }
        uint32_t s = block.unknown[i];
        lo[s] = x[s] - h[i];
        hi[s] = x[s] + h[i];
      }
    }
    certified = certified && verify_bound(block, hi, true, 50, st) &&
                verify_bound(block, lo, false, 50, st);
    return certified || by_intervals();
  };
  // Levels with enough work run on all cores (consensus N=6 `Pmax`: 12 blocks of 23,261
  // states at 0.33 s each sit on 3 levels of 4); small levels stay on this thread, where a
  // thread would cost more than it saves.
  constexpr uint32_t kParallelStates = 20000;
  const uint32_t cores = std::max(1u, std::thread::hardware_concurrency());
  bool ok = true;
  for (std::vector<uint32_t>& level : levels) {
    uint64_t states = 0;
    for (uint32_t k : level) states += start[k + 1] - start[k];
    if (cores < 2 || level.size() < 2 || states < kParallelStates) {
      for (uint32_t k : level)
        if (!(ok = solve_block(k, workers[0]))) break;
    } else {
      // Largest blocks first, so that the threads end together.
      std::stable_sort(level.begin(), level.end(), [&](uint32_t a, uint32_t b) {
        return start[a + 1] - start[a] > start[b + 1] - start[b];
      });
      uint32_t used = std::min<uint32_t>(cores, static_cast<uint32_t>(level.size()));
      while (workers.size() < used) {
        workers.push_back(workers[0]);
        workers.back().stats = {};
      }
      std::atomic<bool> failed{false};
      run_parallel(static_cast<uint32_t>(level.size()), used, [&](uint32_t i, uint32_t w) {
        if (!failed && !solve_block(level[i], workers[w])) failed = true;
      });
      ok = !failed;
    }
    if (!ok) break;
  }
  for (const Worker& w : workers) stats.iterations += w.stats.iterations;
  if (!ok) return fail();
  out = {std::move(lo), std::move(hi)};
  return true;
}

// The whole problem as one block (one SCC whose LU is too large): interval_block from the
// start values in x (valid lower bounds); true with x the midpoint and `out` the bounds unless
// it failed, which leaves x and `out` alone for the whole-problem iteration below.
bool whole_intervals(const Equations& eq, std::vector<double>& x, Enclosure& out,
                     std::optional<double> upper, const SolveOptions& opts, SolveStats& stats) {
  std::vector<double> lo = x, hi = x;
  if (interval_block(eq, lo, hi, upper, opts, stats) == BlockOutcome::Failed) return false;
  for (uint32_t s : eq.unknown) x[s] = lo[s] + (hi[s] - lo[s]) / 2;
  out = {std::move(lo), std::move(hi)};
  return true;
}

}  // namespace

SolveStats solve_equations(const Equations& eq, std::vector<double>& x, const SolveOptions& opts,
                           std::optional<double> upper, Enclosure* bounds) {
  auto t0 = std::chrono::steady_clock::now();
  SolveStats stats;
  Enclosure local_bounds;
  Enclosure& out = bounds ? *bounds : local_bounds;
  if (eq.unknown.empty()) {
    if (opts.sound) out = {x, x};
    return stats;
  }
  uint32_t n = eq.matrix->num_states();
  Bitset unknown(n);
  for (uint32_t s : eq.unknown) unknown.set(s);

  // Sound mode computes each state's value and certified bounds as the search closes it
  // (interval_update.h; the pass is exact only up to rounding). Where that does not apply, the
  // pass is redone and certified afterwards (the check's sweeps are not counted, so
  // iterations == 1 still means "one exact pass"), and should that fail (an infinite value,
  // say), the iterative sound path below decides; it starts the unknown states from 0 again,
  // so what a search that meets a cycle has written there does not matter.
  std::vector<uint32_t> order;
  bool bounded = opts.sound, started = false;
  auto update = [&](uint32_t s) {
    if (!bounded) return;
    if (!started) {  // the bounds start as copies of x, made once a state closes
      copy_huge(out.lower, x);
      copy_huge(out.upper, x);
      started = true;
    }
    bounded = interval_update(eq, s, x, out.lower, out.upper);
  };
  const bool acyclic = acyclic_order(eq, unknown, order, update);
  if (!acyclic) {
    release(order);         // the partial order of the search, 4 bytes per unknown state
    if (started) out = {};  // the paths below make their own bounds; these would add to the peak
  }
  if (acyclic) {
    stats.iterations = 1;
    if (bounded) {
      // Wider than asked (a tight --epsilon against the slack, or an ill-conditioned state):
      // one sweep of interval iteration in the same order, which for an acyclic part is as
      // good as any number of them (each bound stays monotone, as in interval_sweep; and
      // keeps x inside, which a sweep without rounding margins could pass by an ulp).
      if (!precise(eq, x, out.lower, out.upper, opts))
        for (uint32_t s : order) {
          double l = std::max(out.lower[s], bellman(eq, s, out.lower.data(), nullptr));
          double h = std::min(out.upper[s], bellman(eq, s, out.upper.data(), nullptr));
          out.lower[s] = std::min(l, x[s]);
          out.upper[s] = std::max(h, x[s]);
        }
      stats.seconds = seconds_since(t0);
      return stats;
    }
    for (uint32_t s : order) x[s] = exact_update(eq, s, x);
    SolveStats check;
    if (!opts.sound || certify_acyclic(eq, x, order, out, check)) {
      stats.seconds = seconds_since(t0);
      return stats;
    }
  }

  if (!opts.sound) {
    value_iteration(eq, x, opts.epsilon, opts.relative, opts.max_iterations, opts.gauss_seidel,
                    stats);
    stats.unverified = true;
    stats.seconds = seconds_since(t0);
    return stats;
  }
  // Sound mode: states whose value is exactly 0 are fixed first.
  // eq itself when the caller proved every unknown state positive: a copy would duplicate its
  // list of unknown states (4 bytes each) at the check's peak (crowds).
  Equations reduced;
  if (!eq.known_positive) {
    reduced = without_unknown(eq);
    reduced.unknown = positive_unknown(eq, unknown, x);
  }
  const Equations& eq_pos = eq.known_positive ? eq : reduced;
  for (uint32_t s : eq.unknown) x[s] = 0;
  if (eq_pos.unknown.empty()) {
    out = {x, x};
    stats.seconds = seconds_since(t0);
    return stats;
  }
  std::vector<double> lo, hi;
  bool solved = block_solve(eq_pos, x, out, upper, opts, stats) ||
                direct_solve(eq_pos, x, out, stats) ||
                whole_intervals(eq_pos, x, out, upper, opts, stats);
  // The iterations the direct and block solves spent (policy rounds, per-block interval
  // sweeps) are reported but leave the iterative paths below their whole budget.
  const uint32_t direct_iterations = stats.iterations;
  stats.iterations = 0;
  auto finish = [&] {
    stats.iterations += direct_iterations;
    stats.seconds = seconds_since(t0);
    return stats;
  };
  if (solved) {
    if (precise(eq_pos, x, out.lower, out.upper, opts)) {
      stats.residual = 0;
      return finish();
    }
    // Certified but too wide (ill-conditioned): both bounds are valid starts.
    lo = out.lower;
    hi = out.upper;
  } else if (upper) {
    lo = x;
    hi = x;
    for (uint32_t s : eq_pos.unknown) hi[s] = *upper;
  } else {
    // Optimistic value iteration: converge from below ever more tightly until a guessed
    // upper bound verifies, then close the gap by interval iteration.
    double eps = opts.epsilon;
    bool verified = false;
    for (int attempt = 0; attempt < 10 && stats.iterations < opts.max_iterations; ++attempt) {
      value_iteration(eq_pos, x, eps, opts.relative, opts.max_iterations - stats.iterations,
                      opts.gauss_seidel, stats);
      uint32_t left =
          opts.max_iterations > stats.iterations ? opts.max_iterations - stats.iterations : 0;
      if (guess_upper(eq_pos, x, eps, hi, std::min(left, std::max<uint32_t>(100, stats.iterations)),
                      stats)) {
        verified = true;
        break;
      }
      eps /= 10;
    }
    lo = x;
    if (!verified) {
      // The lower iterate is a valid lower bound (value iteration from 0 stays below the
      // least fixed point); no upper bound is known.
      hi = x;
      for (uint32_t s : eq_pos.unknown) hi[s] = kInfinity;
      out = {lo, hi};
      stats.converged = false;
      return finish();
    }
  }
  interval_iteration(eq_pos, lo, hi, opts, stats);
  x = lo;
  for (uint32_t s : eq_pos.unknown) x[s] = lo[s] + (hi[s] - lo[s]) / 2;
  out = {std::move(lo), std::move(hi)};
  return finish();
}

void choose(const Equations& eq, const std::vector<double>& x, double tolerance, bool relative,
            const Bitset* progress, std::vector<int32_t>& choices) {
  const model::SparseMatrix& m = *eq.matrix;
  uint32_t n = m.num_states();
  std::vector<uint32_t> best_row(n, kNoState);
  std::vector<double> best_value(n, 0);
  for (uint32_t s : eq.unknown) {
    uint32_t r = kNoState;
    best_value[s] = bellman(eq, s, x.data(), &r);
    best_row[s] = r;
  }
  if (progress) {
    // Attractor of `progress` over near-optimal rows, breadth first.
    Bitset unknown(n);
    for (uint32_t s : eq.unknown) unknown.set(s);
    Bitset done = *progress;
    Predecessors pre = predecessors(m);
    std::deque<uint32_t> queue;
    for (uint32_t s : progress->indices()) queue.push_back(s);
    while (!queue.empty()) {
      uint32_t t = queue.front();
      queue.pop_front();
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
        uint32_t r = pre.row[e];
        uint32_t s = pre.owner(r);
        if (done.test(s) || !unknown.test(s)) continue;
        if (eq.allowed && !eq.allowed->test(r)) continue;
        double q = row_reward(eq, s, r);
        for (uint64_t k = m.row_start[r]; k < m.row_start[r + 1]; ++k)
          q += m.vals[k] * x[m.cols[k]];
        double best = best_value[s];
        double tol = relative ? tolerance * std::max(std::fabs(best), 1e-300) : tolerance;
        if (std::fabs(q - best) > tol && !(q == best)) continue;
        best_row[s] = r;
        done.set(s);
        queue.push_back(s);
      }
    }
  }
  for (uint32_t s : eq.unknown)
    choices[s] = best_row[s] == kNoState ? -1 : static_cast<int32_t>(best_row[s] - m.first_row(s));
}

}  // namespace recur::solve
