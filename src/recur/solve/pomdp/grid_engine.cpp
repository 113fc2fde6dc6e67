// Fixed-resolution grid approximation of POMDP values (Lovejoy 1991, "Computationally
// feasible bounds for partially observed Markov decision processes"), as PRISM implements it
// in POMDPModelChecker.computeReachProbsFixedGrid / computeReachRewardsFixedGrid.
//
// The beliefs of each observation form a simplex over its states. Its grid at resolution g
// holds the beliefs whose probabilities are multiples of 1/g. Value iteration runs over grid
// points only: a backup takes each choice's successor beliefs (one per observation seen) and
// values each by interpolation over the vertices of its Freudenthal sub-simplex. Grid values
// start at 0 and the sweeps are Jacobi sweeps; PRISM stops when no value moves by epsilon.
// Interpolation over a triangulation of the (convex, resp. concave) value function
// over-approximates Pmax (under-approximates Rmin), so the grid value at the initial belief
// is the "outer" bound. The strategy choosing PRISM's backup action at each belief is then
// unfolded from the initial belief into a Markov chain, whose exact value is the "inner"
// bound: for max, [strategy, grid]; for min, [grid, strategy].
//
// Where recur departs from PRISM, only the effort changes, not the numbers: grid points are
// created on demand (only those the initial belief and the strategy's beliefs depend on), and
// values are computed backward over the strongly connected components of the observation
// graph. Where that graph is acyclic (time always advances) one pass gives exactly the
// fixpoint PRISM's sweeps reach; cyclic components get PRISM's Jacobi sweeps, component by
// component rather than globally, so results agree to within the convergence threshold.
#include "recur/solve/pomdp/grid_engine.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/solve/pomdp/qualitative.h"

namespace recur::solve::pomdp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// PRISM's PrismUtils.doublesAreCloseAbs.
bool close_abs(double d1, double d2, double eps) {
  if (std::isinf(d1)) return std::isinf(d2) && (d1 > 0) == (d2 > 0);
  if (std::isinf(d2)) return false;
  return std::fabs(d1 - d2) < eps;
}

/// PRISM's PrismUtils.doublesAreCloseRel.
bool close_rel(double d1, double d2, double eps) {
  if (std::isinf(d1)) return std::isinf(d2) && (d1 > 0) == (d2 > 0);
  if (std::isinf(d2)) return false;
  if (d2 == 0) return d1 == 0;
  return std::fabs((d1 - d2) / d1) < eps;
}

/// Runs f(begin, end) over [0, n) on up to `threads` threads.
template <class F>
void parallel_for(size_t n, unsigned threads, F&& f) {
  if (threads <= 1 || n < 2048) {
    f(size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  size_t chunk = (n + threads - 1) / threads;
  for (unsigned t = 1; t < threads; ++t) {
    size_t b = std::min(n, t * chunk), e = std::min(n, (t + 1) * chunk);
    if (b < e) pool.emplace_back([&f, b, e] { f(b, e); });
  }
  f(size_t{0}, std::min(n, chunk));
  for (auto& th : pool) th.join();
}

}  // namespace

void BackupRows::clear() {
  item_start.assign(1, 0);
  reward.clear();
  constant.clear();
  entry_start.assign(1, 0);
  col.clear();
  weight.clear();
}

size_t BackupRows::bytes() const {
  return item_start.capacity() * 8 + reward.capacity() * 8 + constant.capacity() * 8 +
         entry_start.capacity() * 8 + col.capacity() * 4 + weight.capacity() * 8;
}

GridEngine::GridEngine(const model::Model& m, const GridOptions& options, Objective objective,
                       const model::RewardStructure* rewards, std::vector<ObsKind> kinds)
    : m_(m),
      opt_(options),
      objective_(objective),
      rewards_(rewards),
      layout_(m, options.unobservation),
      kind_(std::move(kinds)),
      updater_(m, layout_) {
  std::vector<bool> unknown(m.num_observations);
  for (uint32_t o = 0; o < m.num_observations; ++o) unknown[o] = kind_[o] == ObsKind::Unknown;
  levels_ = observation_levels(m, unknown);
}

double GridEngine::fixed_value(ObsKind kind) const {
  if (objective_ == Objective::ReachProb) return kind == ObsKind::Target ? 1.0 : 0.0;
  return kind == ObsKind::Target ? 0.0 : kInf;
}

void GridEngine::report(const std::string& msg) const {
  if (opt_.progress) opt_.progress(msg);
}

void GridEngine::check_memory(size_t extra) const {
  // The engine's own structures are not all the process holds (the model, the allocator's
  // slack): the resident set is the truth, and since the structures grow by doubling, the
  // next growth is reserved too, so the limit is not overshot between two checks.
  const size_t own = extra + points_.memory_bytes() + value_.capacity() * 9 + strategy_bytes_;
  const size_t bytes =
      opt_.memory_limit_bytes != 0 ? std::max(own, current_memory_bytes()) + own / 4 : own;
  if (opt_.memory_limit_bytes != 0 && bytes > opt_.memory_limit_bytes)
    throw Error::limit("fixed-grid approximation at resolution " +
                       std::to_string(opt_.resolution) + " needs more than " +
                       std::to_string(opt_.memory_limit_bytes >> 20) +
                       " MiB (raise --memory-limit or lower --gridresolution)");
  if (points_.size() > opt_.max_grid_points)
    throw Error::limit("fixed-grid approximation needs more than " +
                       std::to_string(opt_.max_grid_points) +
                       " grid points (raise --max-states or lower --gridresolution)");
}

void GridEngine::expand(uint32_t obs, std::span<const BeliefEntry> b, BackupRows& rows,
                        std::vector<uint32_t>& fresh) {
  const auto& mx = m_.matrix;
  const uint32_t s0 = layout_.state(obs, 0);
  const uint32_t choices = mx.num_choices(s0);
  const bool with_rewards = objective_ == Objective::ReachReward && rewards_ != nullptr;
  for (uint32_t i = 0; i < choices; ++i) {
    double reward = 0;
    if (with_rewards) {
      for (const BeliefEntry& e : b) {
        if (e.prob == 0) continue;
        uint32_t s = layout_.state(obs, e.local);
        double r = 0;
        if (rewards_->has_choice()) r += rewards_->choice[mx.first_row(s) + i];
        if (rewards_->has_state()) r += rewards_->state[s];
        reward += e.prob * r;
      }
    }
    succ_entries_.clear();
    updater_.update(obs, b, i, succ_, succ_entries_);
    double constant = 0;
    for (const Successor& sc : succ_) {
      ObsKind kind = kind_[sc.obs];
      if (kind != ObsKind::Unknown) {
        constant += sc.prob * fixed_value(kind);
        continue;
      }
      probs_.clear();
      for (uint32_t k = sc.begin; k < sc.end; ++k) probs_.push_back(succ_entries_[k].prob);
      sub_simplex(probs_, opt_.resolution, simplex_, scratch_);
      for (uint32_t v = 0; v < simplex_.num_vertices(); ++v) {
        auto counts = simplex_.vertex(v);
        key_.clear();
        key_.push_back(sc.obs);
        for (uint32_t k = 0; k < counts.size(); ++k)
          if (counts[k] != 0) {
            key_.push_back(succ_entries_[sc.begin + k].local);
            key_.push_back(counts[k]);
          }
        auto [id, added] = points_.intern(key_);
        if (added) {
          value_.push_back(0.0);
          status_.push_back(0);
        }
        if (status_[id] == 0) {
          status_[id] = 1;
          fresh.push_back(id);
        }
        rows.col.push_back(id);
        rows.weight.push_back(sc.prob * simplex_.lambda[v]);
      }
    }
    rows.reward.push_back(reward);
    rows.constant.push_back(constant);
    rows.entry_start.push_back(rows.col.size());
  }
  rows.item_start.push_back(rows.reward.size());
}

std::pair<double, int32_t> GridEngine::backup(const BackupRows& rows, uint64_t item) const {
  const bool min = opt_.min;
  double chosen = min ? kInf : -kInf;
  int32_t index = objective_ == Objective::ReachProb ? -1 : 0;
  uint64_t first = rows.item_start[item], last = rows.item_start[item + 1];
  for (uint64_t a = first; a < last; ++a) {
    double value = rows.reward[a] + rows.constant[a];
    for (uint64_t k = rows.entry_start[a]; k < rows.entry_start[a + 1]; ++k)
      value += rows.weight[k] * value_[rows.col[k]];
    int32_t i = static_cast<int32_t>(a - first);
    if ((min && chosen - value > 1.0e-6) || (!min && value - chosen > 1.0e-6)) {
      chosen = value;
      index = i;
    } else if (std::fabs(value - chosen) < 1.0e-6) {
      index = i;
    }
  }
  return {chosen, index};
}

void GridEngine::grid_point_belief(uint32_t point, uint32_t& obs,
                                   std::vector<BeliefEntry>& b) const {
  auto key = points_.key(point);
  obs = key[0];
  b.clear();
  const double g = static_cast<double>(opt_.resolution);
  for (size_t k = 1; k + 1 < key.size(); k += 2)
    b.push_back({key[k], static_cast<double>(key[k + 1]) / g});
  normalise(b);
}

void GridEngine::solve_points(std::vector<uint32_t> batch) {
  if (batch.empty()) return;
  BackupRows rows;
  std::vector<BeliefEntry> b;
  uint32_t obs = 0;
  // Breadth-first closure: every queued point is expanded; the points its backups refer to
  // join the batch unless solved already.
  for (size_t i = 0; i < batch.size(); ++i) {
    grid_point_belief(batch[i], obs, b);
    expand(obs, b, rows, batch);
    if ((i & 1023) == 0) check_memory(rows.bytes() + batch.capacity() * 4);
    if ((i & 0x3ffff) == 0 && i > 0)
      report("grid: " + std::to_string(i) + " of " + std::to_string(batch.size()) +
             " points expanded");
  }
  check_memory(rows.bytes() + batch.capacity() * 4);
  // Backward over the levels of the observation graph: a point's successors lie in lower
  // levels or in its own component. Acyclic components take one pass; cyclic ones PRISM's
  // Jacobi sweeps (all cyclic components of one level together: they are independent).
  const size_t n = batch.size();
  std::vector<std::pair<uint32_t, uint32_t>> order(n);  // (level, batch index)
  for (size_t i = 0; i < n; ++i)
    order[i] = {levels_.level[points_.key(batch[i])[0]], static_cast<uint32_t>(i)};
  std::sort(order.begin(), order.end());
  uint32_t sweeps = 0;
  std::vector<uint32_t> once, cyclic;
  size_t lo = 0;
  while (lo < n) {
    size_t hi = lo;
    once.clear();
    cyclic.clear();
    for (; hi < n && order[hi].first == order[lo].first; ++hi) {
      uint32_t i = order[hi].second;
      (levels_.cyclic[points_.key(batch[i])[0]] ? cyclic : once).push_back(i);
    }
    parallel_for(once.size(), opt_.threads, [&](size_t b0, size_t e0) {
      for (size_t k = b0; k < e0; ++k) value_[batch[once[k]]] = backup(rows, once[k]).first;
    });
    sweeps += cyclic.empty() ? 1 : iterate_points(rows, batch, cyclic);
    lo = hi;
  }
  iterations_ = std::max(iterations_, sweeps + 1);  // as PRISM counts: plus the final check
  for (uint32_t p : batch) status_[p] = 2;
}

uint32_t GridEngine::iterate_points(const BackupRows& rows, const std::vector<uint32_t>& batch,
                                    const std::vector<uint32_t>& items) {
  const size_t n = items.size();
  std::vector<double> next(n);
  uint32_t iters = 0;
  bool done = false;
  while (!done && iters < opt_.max_iterations) {
    parallel_for(n, opt_.threads, [&](size_t b0, size_t e0) {
      for (size_t i = b0; i < e0; ++i) next[i] = backup(rows, items[i]).first;
    });
    done = true;
    for (size_t i = 0; i < n && done; ++i)
      done = close_abs(next[i], value_[batch[items[i]]], opt_.epsilon);
    for (size_t i = 0; i < n; ++i) value_[batch[items[i]]] = next[i];
    ++iters;
    if (iters % 1000 == 0)
      report("grid: value iteration " + std::to_string(iters) + " over " + std::to_string(n) +
             " points");
  }
  if (!done) converged_ = false;
  return iters;
}

void GridEngine::build_strategy(uint32_t initial_state, BeliefStrategy& st) {
  InternTable beliefs;  // key: obs, then (local, low word, high word of the probability)
  std::vector<uint32_t> key;
  auto intern_belief = [&](uint32_t obs, std::span<const BeliefEntry> b) {
    key.clear();
    key.push_back(obs);
    for (const BeliefEntry& e : b) {
      uint64_t bits = std::bit_cast<uint64_t>(e.prob);
      key.push_back(e.local);
      key.push_back(static_cast<uint32_t>(bits));
      key.push_back(static_cast<uint32_t>(bits >> 32));
    }
    return beliefs.intern(key);
  };
  st.action_names = m_.action_names;
  intern_belief(m_.observation[initial_state],
                std::vector<BeliefEntry>{{layout_.local(initial_state), 1.0}});
  BackupRows rows;
  std::vector<uint32_t> fresh;
  std::vector<BeliefEntry> b;
  std::vector<Successor> succ;
  std::vector<BeliefEntry> succ_entries;
  for (uint32_t id = 0; id < beliefs.size(); ++id) {
    auto k = beliefs.key(id);
    uint32_t obs = k[0];
    b.clear();
    for (size_t j = 1; j + 3 <= k.size(); j += 3)
      b.push_back({k[j], std::bit_cast<double>(uint64_t{k[j + 1]} | (uint64_t{k[j + 2]} << 32))});
    st.observation.push_back(obs);
    for (const auto& e : b) {
      st.belief_state.push_back(layout_.state(obs, e.local));
      st.belief_prob.push_back(e.prob);
    }
    st.belief_start.push_back(st.belief_state.size());
    st.target.push_back(kind_[obs] == ObsKind::Target);
    if (kind_[obs] != ObsKind::Unknown) {
      st.action.push_back(-1);
      st.local_choice.push_back(0);
      st.reward.push_back(0.0);
      st.succ_start.push_back(st.succ.size());
      continue;
    }
    normalise(b);
    rows.clear();
    fresh.clear();
    expand(obs, b, rows, fresh);
    solve_points(std::move(fresh));
    fresh = {};
    auto [value, choice] = backup(rows, 0);
    if (choice < 0) throw Error::internal("fixed grid: no choice at a strategy belief");
    uint32_t c = static_cast<uint32_t>(choice);
    uint32_t s0 = layout_.state(obs, 0);
    st.action.push_back(static_cast<int32_t>(m_.choice_action[m_.matrix.first_row(s0) + c]));
    st.local_choice.push_back(c);
    st.reward.push_back(rows.reward[c]);
    succ_entries.clear();
    updater_.update(obs, b, c, succ, succ_entries);
    for (const Successor& sc : succ) {
      auto [next, added] = intern_belief(
          sc.obs, std::span<const BeliefEntry>(succ_entries.data() + sc.begin, sc.end - sc.begin));
      st.succ.push_back(next);
      st.succ_prob.push_back(sc.prob);
    }
    st.succ_start.push_back(st.succ.size());
    if ((id & 1023) == 0) {
      strategy_bytes_ = beliefs.memory_bytes() + st.succ.capacity() * 12 +
                        st.belief_state.capacity() * 12 + st.observation.capacity() * 40;
      check_memory(0);
      if (beliefs.size() > opt_.max_grid_points)
        throw Error::limit("the strategy's belief unfolding exceeds " +
                           std::to_string(opt_.max_grid_points) +
                           " states (raise --max-states or lower --gridresolution)");
    }
  }
}

void GridEngine::solve_strategy(BeliefStrategy& st) {
  const uint32_t n = st.num_states();
  // Graph precomputation as PRISM's MDP checker does it: states that cannot reach the
  // target (probability 0), and those that reach it almost surely.
  std::vector<uint64_t> pstart(n + 1, 0);
  for (uint32_t t : st.succ) ++pstart[t + 1];
  for (uint32_t s = 0; s < n; ++s) pstart[s + 1] += pstart[s];
  std::vector<uint32_t> pred(st.succ.size());
  {
    std::vector<uint64_t> fill(pstart.begin(), pstart.end() - 1);
    for (uint32_t s = 0; s < n; ++s)
      for (uint32_t t : st.successors(s)) pred[fill[t]++] = s;
  }
  auto backward = [&](std::vector<uint8_t>& mark, auto&& through) {
    std::vector<uint32_t> queue;
    for (uint32_t s = 0; s < n; ++s)
      if (mark[s]) queue.push_back(s);
    for (size_t i = 0; i < queue.size(); ++i)
      for (uint64_t k = pstart[queue[i]]; k < pstart[queue[i] + 1]; ++k) {
        uint32_t p = pred[k];
        if (!mark[p] && through(p)) {
          mark[p] = 1;
          queue.push_back(p);
        }
      }
  };
  std::vector<uint8_t> reach(n, 0);
  for (uint32_t s = 0; s < n; ++s) reach[s] = st.target[s];
  backward(reach, [&](uint32_t p) { return !st.target[p]; });
  std::vector<uint8_t> not_one(n, 0);  // can reach a probability-0 state avoiding the target
  for (uint32_t s = 0; s < n; ++s) not_one[s] = !reach[s];
  backward(not_one, [&](uint32_t p) { return !st.target[p]; });
  const bool prob = objective_ == Objective::ReachProb;
  st.value.assign(n, 0.0);
  std::vector<uint32_t> maybe;  // states whose value needs computing
  for (uint32_t s = 0; s < n; ++s) {
    const bool one = reach[s] && !not_one[s];
    if (st.target[s])
      st.value[s] = prob ? 1.0 : 0.0;
    else if (prob && !reach[s])
      st.value[s] = 0.0;
    else if (prob && one)
      st.value[s] = 1.0;
    else if (!prob && !one)
      st.value[s] = kInf;
    else
      maybe.push_back(s);
  }
  auto step = [&](uint32_t s, const std::vector<double>& v) {
    double x = prob ? 0.0 : st.reward[s];
    auto succ = st.successors(s);
    auto p = st.successor_probs(s);
    for (size_t k = 0; k < succ.size(); ++k) x += p[k] * v[succ[k]];
    return x;
  };
  // Backward over the observation levels, as for the grid; beliefs of cyclic components
  // take PRISM's value iteration from 0, Jacobi, to relative epsilon.
  std::stable_sort(maybe.begin(), maybe.end(), [&](uint32_t a, uint32_t b) {
    return levels_.level[st.observation[a]] < levels_.level[st.observation[b]];
  });
  std::vector<double> next;
  std::vector<uint32_t> cyclic;
  bool done = true;
  size_t lo = 0;
  while (lo < maybe.size()) {
    size_t hi = lo;
    uint32_t lvl = levels_.level[st.observation[maybe[lo]]];
    cyclic.clear();
    for (; hi < maybe.size() && levels_.level[st.observation[maybe[hi]]] == lvl; ++hi) {
      uint32_t s = maybe[hi];
      if (levels_.cyclic[st.observation[s]])
        cyclic.push_back(s);
      else
        st.value[s] = step(s, st.value);
    }
    next.assign(cyclic.size(), 0.0);
    bool level_done = cyclic.empty();
    for (uint32_t it = 0; !level_done && it < opt_.max_iterations; ++it) {
      for (size_t k = 0; k < cyclic.size(); ++k) next[k] = step(cyclic[k], st.value);
      level_done = true;
      for (size_t k = 0; k < cyclic.size(); ++k)
        level_done = level_done && close_rel(next[k], st.value[cyclic[k]], opt_.epsilon);
      for (size_t k = 0; k < cyclic.size(); ++k) st.value[cyclic[k]] = next[k];
    }
    done = done && level_done;
    lo = hi;
  }
  if (!done) converged_ = false;
}

GridResult GridEngine::run(uint32_t initial_state) {
  auto start = std::chrono::steady_clock::now();
  GridResult res;
  for (uint32_t o = 0; o < m_.num_observations; ++o)
    if (kind_[o] == ObsKind::Unknown) {
      ++res.stats.observations;
      uint64_t k = num_grid_points(static_cast<uint32_t>(layout_.states(o).size()),
                                   opt_.resolution);
      res.stats.grid_points = res.stats.grid_points > UINT64_MAX - k ? UINT64_MAX
                                                                     : res.stats.grid_points + k;
    }
  res.stats.acyclic = levels_.acyclic;
  // Outer bound: the grid value of the initial (point) belief.
  uint32_t obs0 = m_.observation[initial_state];
  double outer;
  if (kind_[obs0] != ObsKind::Unknown) {
    outer = fixed_value(kind_[obs0]);
  } else {
    key_ = {obs0, layout_.local(initial_state), opt_.resolution};
    auto [id, added] = points_.intern(key_);
    value_.push_back(0.0);
    status_.push_back(1);
    solve_points({id});
    outer = value_[id];
  }
  report("grid: outer bound " + std::to_string(outer) + " from " +
         std::to_string(points_.size()) + " grid points");
  // Inner bound: the value of the extracted strategy.
  build_strategy(initial_state, res.strategy);
  solve_strategy(res.strategy);
  double inner = res.strategy.value[0];
  if (opt_.min) {
    res.lower = outer;
    res.upper = inner;
  } else {
    res.lower = inner;
    res.upper = outer;
  }
  res.stats.grid_points_solved = points_.size();
  res.stats.strategy_states = res.strategy.num_states();
  res.stats.iterations = iterations_;
  res.stats.converged = converged_;
  res.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace recur::solve::pomdp
