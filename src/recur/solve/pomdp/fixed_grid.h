#pragma once
// PRISM's fixed-resolution grid method for POMDPs (Lovejoy 1991): bounds on the optimal
// reachability probability and expected reachability reward from the initial state.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"

namespace recur::solve::pomdp {

enum class Objective { ReachProb, ReachReward };

/// Options of the fixed-grid method; the defaults are PRISM's.
struct GridOptions {
  /// Grid resolution g (PRISM's -gridresolution); every grid point has coordinates in 1/g.
  uint32_t resolution = 10;
  /// Convergence threshold of value iteration. As in PRISM (whose default "relative"
  /// criterion reaches the grid loop as an absolute one), the grid iteration stops when no
  /// grid value changes by epsilon or more; the strategy's DTMC iterates to relative epsilon.
  double epsilon = 1e-6;
  uint32_t max_iterations = 100000;
  /// Grid points we may create; beyond it Error{Limit}.
  size_t max_grid_points = SIZE_MAX;
  /// Estimated working memory we may use, in bytes (0 = no limit); beyond it Error{Limit}.
  size_t memory_limit_bytes = 0;
  /// Optional progress sink for long runs (called from the calling thread).
  std::function<void(const std::string&)> progress;
  bool min = true;
  /// PRISM's unobservation index per state: the order in which PRISM's breadth-first
  /// construction first met each valuation of the unobservable variables. The states of one
  /// observation are the coordinates of its belief simplex in increasing order of this key
  /// (ties by state id), and the Freudenthal triangulation depends on that order for g >= 2.
  /// Empty: state id order. See prism_unobservations().
  std::vector<uint32_t> unobservation;
  /// Worker threads for the grid sweeps (1 = sequential; results do not depend on it).
  unsigned threads = 2;
  /// The state whose point belief the values are computed from (PRISM's single "state of
  /// interest", e.g. the state a filter selects); UINT32_MAX: the first initial state.
  uint32_t start_state = std::numeric_limits<uint32_t>::max();
};

/// Sizes and effort of one run.
struct GridStats {
  uint32_t observations = 0;     // observations needing computation (not target, not known)
  uint64_t grid_points = 0;      // PRISM's grid: every grid point of those observations
  uint64_t grid_points_solved = 0;  // the ones recur evaluated (those the result depends on)
  uint32_t strategy_states = 0;  // belief states of the strategy's unfolding
  uint32_t iterations = 0;       // grid value-iteration sweeps (layers, when acyclic)
  bool acyclic = false;          // observation graph acyclic: one backward pass, exact
  bool converged = true;         // false: max_iterations reached, bounds are estimates
  double seconds = 0;
};

/// The strategy extracted from the grid values, unfolded from the initial belief: a Markov
/// chain over belief states (state 0 is the initial belief), stored in CSR form.
struct BeliefStrategy {
  std::vector<std::string> action_names;  // the model's action names
  std::vector<uint32_t> observation;      // per belief state
  std::vector<uint64_t> belief_start{0};  // belief of state i: entries [belief_start[i], [i+1])
  std::vector<uint32_t> belief_state;     // model state of an entry
  std::vector<double> belief_prob;        // its probability
  std::vector<int32_t> action;            // index into action_names, -1: no decision (target/known)
  std::vector<uint32_t> local_choice;     // local choice index chosen (0 when action == -1)
  std::vector<uint64_t> succ_start{0};    // successors of state i: [succ_start[i], [i+1])
  std::vector<uint32_t> succ;             // successor belief state
  std::vector<double> succ_prob;          // with its probability
  std::vector<double> reward;             // expected reward of the chosen action (0 if none)
  std::vector<double> value;              // the strategy's value from each belief state
  std::vector<bool> target;               // belief state lies in the target observations

  uint32_t num_states() const { return static_cast<uint32_t>(observation.size()); }
  std::span<const uint32_t> belief_states(uint32_t i) const {
    return {belief_state.data() + belief_start[i], belief_state.data() + belief_start[i + 1]};
  }
  std::span<const double> belief_probs(uint32_t i) const {
    return {belief_prob.data() + belief_start[i], belief_prob.data() + belief_start[i + 1]};
  }
  std::span<const uint32_t> successors(uint32_t i) const {
    return {succ.data() + succ_start[i], succ.data() + succ_start[i + 1]};
  }
  std::span<const double> successor_probs(uint32_t i) const {
    return {succ_prob.data() + succ_start[i], succ_prob.data() + succ_start[i + 1]};
  }
  /// The chosen action's name, or "" when state i makes no decision.
  const std::string& action_name(uint32_t i) const;
};

/// Bounds from one run: for min, lower = grid value and upper = strategy value; for max,
/// lower = strategy value and upper = grid value (PRISM's "outer" and "inner" bounds).
struct GridResult {
  double lower = 0, upper = 0;
  GridStats stats;
  BeliefStrategy strategy;
};

/// P(remain U target), min or max, from the model's first initial state (or
/// options.start_state). `remain` may be
/// empty (size 0) for F target. Requires: pomdp.type == Pomdp and validate_pomdp() clean
/// (else Error{Input}); target and remain unions of observations (else Error{Unsupported},
/// PRISM's "Target for reachability is not observable").
GridResult fixed_grid_reach(const model::Model& pomdp, const Bitset& remain, const Bitset& target,
                            const GridOptions& options);

/// R[F target], min or max, from the model's first initial state (or options.start_state),
/// with PRISM's semantics:
/// the reward of a step is the state reward plus the choice reward of the state it leaves,
/// target states collect nothing, and observations all of whose states cannot reach the
/// target with probability 1 under any strategy have value Infinity.
GridResult fixed_grid_reward(const model::Model& pomdp, const model::RewardStructure& rewards,
                             const Bitset& target, const GridOptions& options);

/// Problems that make `pomdp` unusable for belief methods: wrong type or sizes, states
/// without choices, and states of one observation whose local choice i differs in action
/// or whose choice counts differ (PRISM requires identical action lists). Empty if none.
std::vector<std::string> validate_pomdp(const model::Model& pomdp);

/// PRISM's unobservation index per state (for GridOptions::unobservation): states are taken
/// in `discovery_order` (the order PRISM's construction met them; empty = breadth-first over
/// the model's rows from its initial states) and their values of the variables not named in
/// `observable_names` are numbered by first appearance. Requires valuations.
std::vector<uint32_t> prism_unobservations(const model::Model& pomdp,
                                           std::span<const uint32_t> discovery_order = {});

}  // namespace recur::solve::pomdp
