// Expected rewards after PRISM's explicit engine (MDPModelChecker / DTMCModelChecker:
// computeReachRewards, computeCumulativeRewards, computeInstantaneousRewards,
// computeTotalRewards).
//
// R[F target]: infinity states are those outside prob1 of the "other" player (prob1A for
// DTMCs and Rmax, prob1E for Rmin), then value iteration from 0 on the rest. For Rmin, a
// strategy could circle for ever in an end component that earns nothing, so the least
// fixed point would undercut the true value (which requires reaching the target); as in
// PRISM's ZeroRewardECQuotient, such components are collapsed into one state whose choices
// are the members' leaving choices. Rmin also ignores choices that can enter an infinity
// state.
//
// R[C]: DTMC, infinite where a BSCC with positive reward is reachable; MDP max, infinite
// where a positive end component is reachable (some strategy can stay there and earn for
// ever); then value iteration with an empty target, after collapsing zero-reward end
// components (whose bottom instances are worth 0) so that the extracted strategy leaves them.
#include "recur/solve/reward.h"

#include <chrono>

#include "recur/base/error.h"
#include "recur/solve/equations.h"
#include "recur/solve/graph.h"
#include "recur/solve/quotient.h"
#include "recur/solve/reach.h"
#include "recur/solve/scc.h"

namespace recur::solve {

using model::Model;
using model::RewardStructure;

namespace {

void require_rewards(const Model& m, const RewardStructure& rew) {
  RECUR_REQUIRE(rew.state.empty() || rew.state.size() == m.num_states(),
                "reward structure \"" + rew.name + "\" has " + std::to_string(rew.state.size()) +
                    " state rewards for " + std::to_string(m.num_states()) + " states");
  RECUR_REQUIRE(rew.choice.empty() || rew.choice.size() == m.num_choices(),
                "reward structure \"" + rew.name + "\" has " + std::to_string(rew.choice.size()) +
                    " choice rewards for " + std::to_string(m.num_choices()) + " choices");
}

inline double step_reward(const RewardStructure& rew, uint32_t s, uint32_t r) {
  double v = 0;
  if (!rew.state.empty()) v += rew.state[s];
  if (!rew.choice.empty()) v += rew.choice[r];
  return v;
}

double elapsed(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Solves x on `unknown` (optimising in `dir` over the rows in `allowed`, all if null),
// collapsing the end components of zero-reward allowed rows inside `unknown` first.
SolveStats solve_collapsing_zero_ecs(const Model& m, const RewardStructure& rew,
                                     const Bitset& unknown, const Bitset* allowed, Direction dir,
                                     std::vector<double>& x, const SolveOptions& opts,
                                     std::vector<int32_t>* choices, Enclosure& bounds) {
  const model::SparseMatrix& mx = m.matrix;
  uint32_t n = m.num_states();
  Bitset eligible(mx.num_rows());
  for (uint32_t s = unknown.first(); s < n; s = unknown.next(s + 1))
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      if ((!allowed || allowed->test(r)) && step_reward(rew, s, r) == 0) eligible.set(r);
  Bitset internal;
  Components ecs = eligible.any() ? maximal_end_components(mx, unknown, &eligible, &internal)
                                  : Components{std::vector<uint32_t>(n, kNoComponent), 0};
  Equations eq;
  eq.dir = dir;
  if (ecs.count == 0) {
    eq.matrix = &mx;
    eq.unknown = unknown.indices();
    eq.state_reward = &rew.state;
    eq.choice_reward = &rew.choice;
    eq.allowed = allowed;
    SolveStats stats = solve_equations(eq, x, opts, std::nullopt, &bounds);
    if (choices) choose(eq, x, 2 * opts.epsilon, opts.relative, nullptr, *choices);
    return stats;
  }
  Quotient q = collapse(mx, ecs, internal, unknown, &rew.state, &rew.choice);
  uint32_t qn = q.matrix.num_states();
  Bitset allowed_q(q.matrix.num_rows(), true);
  if (allowed)
    for (uint32_t r = 0; r < q.matrix.num_rows(); ++r)
      if (!allowed->test(q.row_origin[r])) allowed_q.reset(r);
  std::vector<double> xq(qn, 0.0);
  Bitset unknown_q(qn);
  for (uint32_t s = 0; s < n; ++s) {
    if (unknown.test(s))
      unknown_q.set(q.state_of[s]);
    else
      xq[q.state_of[s]] = x[s];
  }
  eq.matrix = &q.matrix;
  eq.unknown = unknown_q.indices();
  eq.choice_reward = &q.row_reward;
  eq.allowed = &allowed_q;
  Enclosure bq;
  SolveStats stats = solve_equations(eq, xq, opts, std::nullopt, &bq);
  bounds = {x, x};
  for (uint32_t s = unknown.first(); s < n; s = unknown.next(s + 1)) {
    x[s] = xq[q.state_of[s]];
    if (!bq.lower.empty()) {
      bounds.lower[s] = bq.lower[q.state_of[s]];
      bounds.upper[s] = bq.upper[q.state_of[s]];
    }
  }
  if (choices) {
    std::vector<int32_t> qchoices(qn, -1);
    choose(eq, xq, 2 * opts.epsilon, opts.relative, nullptr, qchoices);
    expand_choices(mx, q, qchoices, unknown, *choices);
  }
  return stats;
}

// Sound mode: the certified bounds go with the solution.
void keep_bounds(const SolveOptions& opts, Enclosure& bounds, Solution& sol) {
  if (!opts.sound || bounds.lower.empty()) return;
  sol.lower = std::move(bounds.lower);
  sol.upper = std::move(bounds.upper);
}

// Rmax: choices for the infinity states (outside prob1A) that really miss the target with
// positive probability: prob0E states keep the probability of reaching it at 0, and the
// other infinity states move towards them (a breadth-first walk backwards from prob0E).
// PRISM picks any choice with a successor in "inf", which need not miss the target.
void infinite_max_choices(const Model& m, const Bitset& target, const Bitset& inf,
                          std::vector<int32_t>& choices) {
  Bitset avoid = prob0e(m, Bitset(m.num_states(), true), target, &choices);
  attractor_choices(m, avoid, inf, nullptr, choices);
}

// Finite-horizon iteration: `k` Bellman steps over all states, recording the last step's
// choices (the first step of the horizon).
Solution finite_horizon(const Model& m, std::vector<double> x, uint32_t k, Direction dir,
                        const std::vector<double>* state_reward,
                        const std::vector<double>* choice_reward) {
  auto t0 = std::chrono::steady_clock::now();
  uint32_t n = m.num_states();
  Equations eq;
  eq.matrix = &m.matrix;
  eq.dir = m.is_nondeterministic() ? dir : Direction::Max;
  eq.state_reward = state_reward;
  eq.choice_reward = choice_reward;
  Solution sol;
  sol.choices = default_choices(m);
  std::vector<double> y(n);
  for (uint32_t i = 0; i < k; ++i) {
    for (uint32_t s = 0; s < n; ++s) {
      uint32_t r = kNoState;
      y[s] = bellman(eq, s, x.data(), &r);
      if (r != kNoState) sol.choices[s] = static_cast<int32_t>(r - m.matrix.first_row(s));
    }
    x.swap(y);
  }
  sol.values = std::move(x);
  sol.stats.iterations = k;
  sol.stats.seconds = elapsed(t0);
  return sol;
}

}  // namespace

Solution reach_reward(const Model& m, const RewardStructure& rew, const Bitset& target,
                      Direction dir, const SolveOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  require_rewards(m, rew);
  RECUR_REQUIRE(target.size() == m.num_states(), "reach_reward: target size mismatch");
  uint32_t n = m.num_states();
  const model::SparseMatrix& mx = m.matrix;
  bool nondet = m.is_nondeterministic();
  bool min = nondet && dir == Direction::Min;
  Bitset all(n, true);
  Bitset inf = ~(min ? prob1e(m, all, target) : prob1a(m, all, target));
  Bitset unknown = ~(target | inf);
  Solution sol;
  sol.values.assign(n, 0.0);
  for (uint32_t s = inf.first(); s < n; s = inf.next(s + 1)) sol.values[s] = kInfinity;
  std::vector<int32_t> choices = default_choices(m);
  if (opts.produce_choices && nondet && !min) infinite_max_choices(m, target, inf, choices);
  Enclosure bounds{sol.values, sol.values};
  if (unknown.any()) {
    Bitset allowed;
    if (min) {
      // Rmin never takes a choice that may enter an infinity state.
      allowed = Bitset(mx.num_rows());
      for (uint32_t s = unknown.first(); s < n; s = unknown.next(s + 1))
        for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
          bool ok = true;
          for (uint32_t t : mx.row_cols(r)) ok = ok && !inf.test(t);
          if (ok) allowed.set(r);
        }
      sol.stats = solve_collapsing_zero_ecs(m, rew, unknown, &allowed, Direction::Min,
                                            sol.values, opts,
                                            opts.produce_choices ? &choices : nullptr, bounds);
    } else {
      Equations eq;
      eq.matrix = &mx;
      eq.unknown = unknown.indices();
      eq.state_reward = &rew.state;
      eq.choice_reward = &rew.choice;
      eq.dir = nondet ? dir : Direction::Max;
      sol.stats = solve_equations(eq, sol.values, opts, std::nullopt, &bounds);
      if (opts.produce_choices && nondet)
        choose(eq, sol.values, 2 * opts.epsilon, opts.relative, nullptr, choices);
    }
  }
  keep_bounds(opts, bounds, sol);
  if (opts.produce_choices) sol.choices = std::move(choices);
  sol.stats.seconds = elapsed(t0);
  return sol;
}

Solution cumulative_reward(const Model& m, const RewardStructure& rew, uint32_t k,
                           Direction dir) {
  require_rewards(m, rew);
  return finite_horizon(m, std::vector<double>(m.num_states(), 0.0), k, dir, &rew.state,
                        &rew.choice);
}

Solution instantaneous_reward(const Model& m, const RewardStructure& rew, uint32_t k,
                              Direction dir) {
  require_rewards(m, rew);
  std::vector<double> x = rew.state.empty() ? std::vector<double>(m.num_states(), 0.0) : rew.state;
  return finite_horizon(m, std::move(x), k, dir, nullptr, nullptr);
}

Solution total_reward(const Model& m, const RewardStructure& rew, Direction dir,
                      const SolveOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  require_rewards(m, rew);
  const model::SparseMatrix& mx = m.matrix;
  uint32_t n = m.num_states();
  bool nondet = m.is_nondeterministic();
  if (nondet && dir == Direction::Min)
    throw Error::unsupported(
        "minimum expected total reward R[C] on an MDP (Rmin=? [ C ], and R>=r or R>r [ C ], "
        "which are decided by it), as in PRISM (\"not yet supported\" in every engine)");
  Bitset all(n, true);
  Solution sol;
  sol.values.assign(n, 0.0);
  std::vector<int32_t> choices = default_choices(m);
  Bitset positive(n), settled(n);  // settled: known value 0 (zero-reward BSCC)
  if (!nondet) {
    for (const auto& bscc : bottom_sccs(mx)) {
      bool pos = false;
      for (uint32_t s : bscc)
        for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) pos = pos || step_reward(rew, s, r) > 0;
      for (uint32_t s : bscc) (pos ? positive : settled).set(s);
    }
  } else {
    Bitset internal;
    Components mecs = maximal_end_components(mx, all, nullptr, &internal);
    std::vector<char> pos(mecs.count, 0);
    for (uint32_t s = 0; s < n; ++s) {
      uint32_t k = mecs.of[s];
      if (k == kNoComponent) continue;
      if (!rew.state.empty() && rew.state[s] > 0) pos[k] = 1;
      for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
        if (internal.test(r) && step_reward(rew, s, r) > 0) pos[k] = 1;
    }
    for (uint32_t s = 0; s < n; ++s)
      if (mecs.of[s] != kNoComponent && pos[mecs.of[s]]) positive.set(s);
  }
  Bitset inf = backward_reachable(m, all, positive);
  for (uint32_t s = inf.first(); s < n; s = inf.next(s + 1)) sol.values[s] = kInfinity;
  if (opts.produce_choices && nondet) {
    // Inside a positive MEC, walk (on its rows) to one positive reward and collect it again
    // and again; elsewhere in "inf", move towards the positive MECs.
    Bitset internal;
    Components pecs = maximal_end_components(mx, positive, nullptr, &internal);
    std::vector<char> anchored(pecs.count, 0);
    Bitset anchors(n);
    for (uint32_t s = positive.first(); s < n; s = positive.next(s + 1)) {
      uint32_t k = pecs.of[s];
      if (anchored[k]) continue;
      for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
        if (!internal.test(r)) continue;
        if (step_reward(rew, s, r) > 0 || (!rew.state.empty() && rew.state[s] > 0)) {
          choices[s] = static_cast<int32_t>(r - mx.first_row(s));
          anchored[k] = 1;
          anchors.set(s);
          break;
        }
      }
    }
    attractor_choices(m, anchors, positive, &internal, choices);
    attractor_choices(m, positive, inf, nullptr, choices);
  }
  Bitset unknown = ~(inf | settled);
  Enclosure bounds{sol.values, sol.values};
  if (unknown.any()) {
    if (!nondet) {
      Equations eq;
      eq.matrix = &mx;
      eq.unknown = unknown.indices();
      eq.state_reward = &rew.state;
      eq.choice_reward = &rew.choice;
      sol.stats = solve_equations(eq, sol.values, opts, std::nullopt, &bounds);
    } else {
      sol.stats = solve_collapsing_zero_ecs(m, rew, unknown, nullptr, Direction::Max,
                                            sol.values, opts,
                                            opts.produce_choices ? &choices : nullptr, bounds);
    }
  }
  keep_bounds(opts, bounds, sol);
  if (opts.produce_choices) sol.choices = std::move(choices);
  sol.stats.seconds = elapsed(t0);
  return sol;
}

}  // namespace recur::solve
