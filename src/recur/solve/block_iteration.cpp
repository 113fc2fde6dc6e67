// Interval iteration on one block (see block_iteration.h).
//
// Why a compact copy: the blocks of a large model are scattered over its state numbering, so
// sweeping them in place touches a cache line of the full-size vectors per transition; the
// copy holds the block's rows with local columns and one constant per row and bound (reward
// plus the probability mass into the states the block reaches, at their lower or upper
// bound), so a sweep reads the block's own rows and two vectors of its size.
//
// Why the extrapolation: on slowly mixing blocks (random walks such as the consensus
// protocols' shared counter) both bounds approach the fixed point x* geometrically, each
// error keeping its shape: lo_k ~ x* - rho^k a, hi_k ~ x* + rho^k b. Snapshots m sweeps
// apart give rho^m as the ratio of successive changes (largest entries) and the limit
// g = lo_k + (lo_k - lo_{k-m}) rho^m / (1 - rho^m) (likewise from above). The candidate
// lo_k + (1 - theta) (g - lo_k) (theta = 0.01, then 0.1) has the error of lo_k, only smaller,
// so one Bellman step still has slack where lo_k had it. Only candidates that pass
// F(u) <= u, resp. F(l) >= l (with a rounding margin, as in certify.cpp; the failing states
// may be moved for a few rounds) replace a bound, so the extrapolation never costs
// soundness; a failed one costs a sweep.
#include "recur/solve/block_iteration.h"

#include <algorithm>
#include <cmath>

namespace recur::solve {

namespace {

constexpr double kUnit = 1.2e-16;  // above 2^-53, the unit roundoff of double
constexpr uint32_t kPeriod = 16;   // sweeps between snapshots of the bounds
constexpr uint32_t kRepairRounds = 4;
// Rounds for the upper candidates of the reward phase: such a candidate fails at few states
// (where the lower sweeps have not yet found the best choice), which a few more rounds raise.
// On consensus N=6 `R{"steps"}max`, the 104,214-state block's candidates never verified with
// 4 rounds (the guess verified only after 1,408 sweeps and ~4,000 raising rounds, 6.8 s);
// with 8 rounds and the candidate below the block took 1,454 sweeps and rounds in all (2.1 s).
constexpr uint32_t kRewardRepairRounds = 8;

// The block with local indices in sweep order.
struct LocalBlock {
  std::vector<uint32_t> state;        // local -> global state
  std::vector<uint32_t> row_start;    // local state -> its rows
  std::vector<uint64_t> entry_start;  // local row -> its entries
  std::vector<uint32_t> col;          // local successor
  std::vector<double> val;
  std::vector<double> out_lo, out_hi;  // per row: reward + mass into outside states at lo / hi
  std::vector<double> margin;          // per state: relative rounding margin of its update
  uint32_t size() const { return static_cast<uint32_t>(state.size()); }
};

// Breadth-first order backwards from the states with a row leaving the block, so that a
// Gauss-Seidel sweep sees the values its successors got in the same sweep; states that reach
// no exit (none, when the fixed point is unique) go last.
// The index of state t in the block's sorted states, or kNoState: from `map` (filled for the
// block's states) when the caller lends one, else by binary search (log k per entry, 5 % of
// consensus N=6 `Pmax`).
struct BlockIndex {
  const std::vector<uint32_t>& states;
  const std::vector<uint32_t>* map;
  uint32_t operator()(uint32_t t) const {
    if (map) return (*map)[t];
    auto it = std::lower_bound(states.begin(), states.end(), t);
    return it != states.end() && *it == t ? static_cast<uint32_t>(it - states.begin()) : kNoState;
  }
};

std::vector<uint32_t> exit_order(const Equations& eq, const BlockIndex& local) {
  const model::SparseMatrix& m = *eq.matrix;
  const std::vector<uint32_t>& states = eq.unknown;
  auto k = static_cast<uint32_t>(states.size());
  std::vector<uint64_t> pred_start(k + 1, 0);
  std::vector<char> exits(k, 0);
  for (uint32_t i = 0; i < k; ++i)
    for (uint32_t r = m.first_row(states[i]); r < m.end_row(states[i]); ++r) {
      if (eq.allowed && !eq.allowed->test(r)) continue;
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) {
        uint32_t j = local(m.cols[e]);
        if (j == kNoState)
          exits[i] = 1;
        else if (j != i)
          ++pred_start[j + 1];
      }
    }
  for (uint32_t j = 0; j < k; ++j) pred_start[j + 1] += pred_start[j];
  std::vector<uint32_t> pred(pred_start[k]);
  {
    std::vector<uint64_t> fill(pred_start.begin(), pred_start.end() - 1);
    for (uint32_t i = 0; i < k; ++i)
      for (uint32_t r = m.first_row(states[i]); r < m.end_row(states[i]); ++r) {
        if (eq.allowed && !eq.allowed->test(r)) continue;
        for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
          if (uint32_t j = local(m.cols[e]); j != kNoState && j != i) pred[fill[j]++] = i;
      }
  }
  std::vector<uint32_t> order;
  order.reserve(k);
  std::vector<char> seen(k, 0);
  for (uint32_t i = 0; i < k; ++i)
    if (exits[i]) {
      seen[i] = 1;
      order.push_back(i);
    }
  for (size_t head = 0; head < order.size(); ++head)
    for (uint64_t e = pred_start[order[head]]; e < pred_start[order[head] + 1]; ++e)
      if (!seen[pred[e]]) {
        seen[pred[e]] = 1;
        order.push_back(pred[e]);
      }
  for (uint32_t i = 0; i < k; ++i)
    if (!seen[i]) order.push_back(i);
  return order;  // position -> index in states
}

LocalBlock compact(const Equations& eq, const std::vector<double>& lo,
                   const std::vector<double>& hi, const BlockIndex& index) {
  const model::SparseMatrix& m = *eq.matrix;
  const std::vector<uint32_t>& states = eq.unknown;
  auto k = static_cast<uint32_t>(states.size());
  std::vector<uint32_t> order = exit_order(eq, index);
  std::vector<uint32_t> pos(k);
  for (uint32_t p = 0; p < k; ++p) pos[order[p]] = p;
  auto local = [&](uint32_t t) {
    uint32_t i = index(t);
    return i == kNoState ? kNoState : pos[i];
  };
  const bool sr = eq.state_reward && !eq.state_reward->empty();
  const bool cr = eq.choice_reward && !eq.choice_reward->empty();
  LocalBlock b;
  b.state.resize(k);
  b.row_start.reserve(k + 1);
  b.row_start.push_back(0);
  b.entry_start.push_back(0);
  b.margin.resize(k);
  for (uint32_t p = 0; p < k; ++p) {
    uint32_t s = states[order[p]];
    b.state[p] = s;
    double reward_s = sr ? (*eq.state_reward)[s] : 0.0;
    uint64_t longest = 0;
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) {
      if (eq.allowed && !eq.allowed->test(r)) continue;
      double base = reward_s + (cr ? (*eq.choice_reward)[r] : 0.0);
      double l = base, h = base;
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) {
        uint32_t t = m.cols[e];
        if (uint32_t j = local(t); j != kNoState) {
          b.col.push_back(j);
          b.val.push_back(m.vals[e]);
        } else {
          l += m.vals[e] * lo[t];
          h += m.vals[e] * hi[t];
        }
      }
      b.out_lo.push_back(l);
      b.out_hi.push_back(h);
      b.entry_start.push_back(b.col.size());
      longest = std::max<uint64_t>(longest, m.row_start[r + 1] - m.row_start[r]);
    }
    if (b.out_lo.size() == b.row_start.back()) {  // no allowed row: the value is the reward
      b.out_lo.push_back(reward_s);
      b.out_hi.push_back(reward_s);
      b.entry_start.push_back(b.col.size());
    }
    b.row_start.push_back(static_cast<uint32_t>(b.out_lo.size()));
    b.margin[p] = static_cast<double>(longest + 3) * kUnit;
  }
  return b;
}

// The Bellman value of local state p under x, with row constants `out`.
template <bool Max>
inline double update(const LocalBlock& b, uint32_t p, const double* x, const double* out) {
  const uint32_t* col = b.col.data();
  const double* val = b.val.data();
  double best = 0;
  for (uint32_t r = b.row_start[p], end = b.row_start[p + 1]; r < end; ++r) {
    double v = out[r];
    for (uint64_t e = b.entry_start[r], ee = b.entry_start[r + 1]; e < ee; ++e)
      v += val[e] * x[col[e]];
    if (r == b.row_start[p] || (Max ? v > best : v < best)) best = v;
  }
  return best;
}

// Both bounds at once (one pass over the rows).
template <bool Max>
inline void update2(const LocalBlock& b, uint32_t p, const double* lo, const double* hi, double& l,
                    double& h) {
  const uint32_t* col = b.col.data();
  const double* val = b.val.data();
  for (uint32_t r = b.row_start[p], end = b.row_start[p + 1]; r < end; ++r) {
    double vl = b.out_lo[r], vh = b.out_hi[r];
    for (uint64_t e = b.entry_start[r], ee = b.entry_start[r + 1]; e < ee; ++e) {
      vl += val[e] * lo[col[e]];
      vh += val[e] * hi[col[e]];
    }
    if (r == b.row_start[p]) {
      l = vl;
      h = vh;
    } else if (Max) {
      l = std::max(l, vl);
      h = std::max(h, vh);
    } else {
      l = std::min(l, vl);
      h = std::min(h, vh);
    }
  }
}

class Iteration {
 public:
  Iteration(const LocalBlock& b, const SolveOptions& opts, bool max)
      : b_(b), eps_(opts.epsilon / 4), relative_(opts.relative), max_(max) {}

  double rel(double d, double v) const {
    if (!relative_) return d;
    double a = std::fabs(v);
    return a > 0 ? d / a : (d > 0 ? kInfinity : 0);
  }
  double eps() const { return eps_; }

  // One Gauss-Seidel sweep of the lower bound; returns the largest (relative) change.
  double sweep_lower(std::vector<double>& lo) const {
    return max_ ? sweep_lower_t<true>(lo) : sweep_lower_t<false>(lo);
  }
  // One Gauss-Seidel sweep of both bounds; width gets the largest half-width, moved the
  // largest change of either bound.
  void sweep_both(std::vector<double>& lo, std::vector<double>& hi, double& width,
                  double& moved) const {
    if (max_)
      sweep_both_t<true>(lo, hi, width, moved);
    else
      sweep_both_t<false>(lo, hi, width, moved);
  }

  // Checks F(x) <= x (above) or F(x) >= x, with outside states at hi (above) or lo, moving
  // the states that break it to the checked value, for a few rounds; true once a round
  // changes nothing. `rounds` counts the sweeps spent.
  bool verify(std::vector<double>& x, bool above, uint32_t max_rounds, uint32_t& rounds) const {
    const double* out = above ? b_.out_hi.data() : b_.out_lo.data();
    for (uint32_t k = 0; k < max_rounds; ++k) {
      ++rounds;
      bool moved = false;
      for (uint32_t p = 0; p < b_.size(); ++p) {
        double v = max_ ? update<true>(b_, p, x.data(), out) : update<false>(b_, p, x.data(), out);
        double margin = b_.margin[p] * std::fabs(v);
        v = above ? v + margin : v - margin;
        if (!std::isfinite(v)) return false;
        if (above ? v > x[p] : v < x[p]) {
          x[p] = v;
          moved = true;
        }
      }
      if (!moved) return true;
    }
    return false;
  }

 private:
  template <bool Max>
  double sweep_lower_t(std::vector<double>& lo) const {
    double diff = 0;
    for (uint32_t p = 0; p < b_.size(); ++p) {
      double v = std::max(lo[p], update<Max>(b_, p, lo.data(), b_.out_lo.data()));
      diff = std::max(diff, rel(v - lo[p], v));
      lo[p] = v;
    }
    return diff;
  }
  template <bool Max>
  void sweep_both_t(std::vector<double>& lo, std::vector<double>& hi, double& width,
                    double& moved) const {
    width = 0;
    moved = 0;
    for (uint32_t p = 0; p < b_.size(); ++p) {
      double l = 0, h = 0;
      update2<Max>(b_, p, lo.data(), hi.data(), l, h);
      l = std::max(lo[p], l);
      h = std::min(hi[p], h);
      moved = std::max({moved, rel(l - lo[p], h), rel(hi[p] - h, h)});
      lo[p] = l;
      hi[p] = h;
      width = std::max(width, rel((h - l) / 2, l + (h - l) / 2));
    }
  }

  const LocalBlock& b_;
  double eps_;
  bool relative_;
  bool max_;
};

// Snapshots of one bound every kPeriod sweeps, and the extrapolated limit of the last three.
struct Trend {
  std::vector<double> older, old;
  uint32_t count = 0;
  // Takes a snapshot; true with the extrapolated `limit` once the last three snapshots show a
  // decay (a ratio of successive largest changes strictly between 0 and 1).
  bool take(const std::vector<double>& now, std::vector<double>& limit) {
    bool ok = false;
    if (count >= 2) {
      double d1 = 0, d2 = 0;
      for (size_t i = 0; i < now.size(); ++i) {
        d1 = std::max(d1, std::fabs(old[i] - older[i]));
        d2 = std::max(d2, std::fabs(now[i] - old[i]));
      }
      double rho = d1 > 0 ? d2 / d1 : 0;
      if (rho > 0 && rho < 1) {
        double f = rho / (1 - rho);
        limit.resize(now.size());
        for (size_t i = 0; i < now.size(); ++i) limit[i] = now[i] + (now[i] - old[i]) * f;
        ok = true;
      }
    }
    older.swap(old);
    old = now;
    ++count;
    return ok;
  }
};

}  // namespace

BlockOutcome interval_block(const Equations& block, std::vector<double>& lo_full,
                            std::vector<double>& hi_full, std::optional<double> upper,
                            const SolveOptions& opts, SolveStats& stats,
                            std::vector<uint32_t>* index_map) {
  const std::vector<uint32_t>& states = block.unknown;
  if (index_map)
    for (uint32_t i = 0; i < states.size(); ++i) (*index_map)[states[i]] = i;
  const LocalBlock b = compact(block, lo_full, hi_full, BlockIndex{states, index_map});
  if (index_map)
    for (uint32_t s : states) (*index_map)[s] = kNoState;
  const uint32_t k = b.size();
  const Iteration it(b, opts, block.dir == Direction::Max);
  const uint32_t first = stats.iterations;
  auto budget_left = [&] { return stats.iterations - first < opts.max_iterations; };
  std::vector<double> lo(k), hi(k, kInfinity), guess_lo, guess_hi, cand;
  for (uint32_t p = 0; p < k; ++p) lo[p] = lo_full[b.state[p]];
  auto store = [&] {
    for (uint32_t p = 0; p < k; ++p) {
      lo_full[b.state[p]] = lo[p];
      hi_full[b.state[p]] = hi[p];
    }
  };
  // Target half-width at p around the value v.
  auto target = [&](double v) { return it.eps() * (opts.relative ? std::fabs(v) : 1.0); };
  auto try_upper = [&](std::vector<double>& u) {
    uint32_t rounds = 0;
    bool ok = it.verify(u, true, kRepairRounds, rounds);
    stats.iterations += rounds;
    return ok;
  };
  auto try_lower = [&](std::vector<double>& l) {
    uint32_t rounds = 0;
    bool ok = it.verify(l, false, kRepairRounds, rounds);
    stats.iterations += rounds;
    return ok;
  };

  if (upper) {
    std::fill(hi.begin(), hi.end(), *upper);
  } else {
    // No upper bound yet (rewards): iterate from below and extrapolate a candidate every
    // kPeriod sweeps; when the lower sweeps settle, fall back to a uniform guess above them
    // raised until it verifies (optimistic value iteration, Hartmanns & Kaminski 2020).
    Trend trend;
    bool verified = false;
    for (uint32_t sweep = 1; !verified; ++sweep) {
      if (!budget_left()) return BlockOutcome::Failed;
      double diff = it.sweep_lower(lo);
      ++stats.iterations;
      if (diff < it.eps()) {
        uint32_t used = stats.iterations - first;
        for (double delta = it.eps(); !verified && delta < 1; delta *= 100) {
          for (uint32_t p = 0; p < k; ++p)
            hi[p] = lo[p] + std::max(std::fabs(lo[p]) * delta, delta);
          uint32_t rounds = 0;
          verified = it.verify(hi, true, std::max<uint32_t>(100, used), rounds);
          stats.iterations += rounds;
          if (!budget_left()) break;
        }
        if (!verified) return BlockOutcome::Failed;
        break;
      }
      if (sweep % kPeriod == 0 && trend.take(lo, guess_lo)) {
        // Candidate: the extrapolated limit plus its distance from lo (at least the target
        // half-width), along the direction of the last changes. Twice the extrapolated step
        // is loose, but it covers a misjudged decay ratio, and the sweeps of both bounds
        // below (with their own extrapolation) close a loose upper bound quickly; a tenth
        // of the distance failed at some state on every try of the large consensus blocks.
        cand = guess_lo;
        for (uint32_t p = 0; p < k; ++p) {
          double ahead = guess_lo[p] - lo[p];
          cand[p] = guess_lo[p] + std::max(ahead, 0.5 * target(guess_lo[p]));
        }
        uint32_t rounds = 0;
        bool ok = it.verify(cand, true, kRewardRepairRounds, rounds);
        stats.iterations += rounds;
        if (ok) {
          hi = cand;
          verified = true;
        }
      }
    }
  }

  Trend lower_trend, upper_trend;
  for (uint32_t sweep = 1; budget_left(); ++sweep) {
    double width = 0, moved = 0;
    it.sweep_both(lo, hi, width, moved);
    ++stats.iterations;
    if (width <= it.eps() || moved <= 1e-4 * it.eps()) {
      store();
      return width <= it.eps() ? BlockOutcome::Precise : BlockOutcome::Stalled;
    }
    if (sweep % kPeriod != 0) continue;
    bool have_lo = lower_trend.take(lo, guess_lo);
    bool have_hi = upper_trend.take(hi, guess_hi);
    if (!have_lo || !have_hi) continue;
    // Each bound moves most of the way towards its own extrapolated limit (kept inside the
    // current bounds): its error keeps its shape, only smaller, so one step has slack. A
    // fraction theta of the distance is left; the smaller theta is tried first.
    bool up = false, down = false;
    for (double theta : {0.01, 0.1}) {
      if (!up) {
        cand.resize(k);
        for (uint32_t p = 0; p < k; ++p)
          cand[p] = hi[p] - (1 - theta) * (hi[p] - std::clamp(guess_hi[p], lo[p], hi[p]));
        if ((up = try_upper(cand))) hi.swap(cand);
      }
      if (!down) {
        cand.resize(k);
        for (uint32_t p = 0; p < k; ++p)
          cand[p] = lo[p] + (1 - theta) * (std::clamp(guess_lo[p], lo[p], hi[p]) - lo[p]);
        if ((down = try_lower(cand))) lo.swap(cand);
      }
    }
  }
  return BlockOutcome::Failed;
}

}  // namespace recur::solve
