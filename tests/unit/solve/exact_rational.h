#pragma once
// Exact rational model checking of tiny models, the reference that the random cross-checks
// (exact_test.cpp) hold recur's floating-point solvers against. Test-only: nothing in src/
// links it. Every number is a GMP rational (mpq_class) and every algorithm is the textbook
// one, deliberately independent of recur's code: qualitative reachability by a fixed point
// over the support, then Gaussian elimination; MDP optima by enumerating every memoryless
// deterministic policy and solving the DTMC it induces. That enumeration is exact for
// unbounded reachability probabilities and expected reachability rewards, where memoryless
// deterministic policies are optimal; it costs prod_s choices(s) solves, so keep it to
// a handful of states.
#include <gmpxx.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "recur/base/bitset.h"

namespace recur::test::exact {

using Q = mpq_class;

/// A distribution: distinct successors with positive probabilities summing to exactly 1.
using Dist = std::vector<std::pair<uint32_t, Q>>;

/// One choice of a state: its distribution and the reward earned when it is taken.
struct Choice {
  Dist dist;
  Q reward;
};

/// A rational MDP; a DTMC when every state has exactly one choice. A step from s by choice c
/// earns state_reward[s] + c.reward, as a step does in recur's RewardStructure.
struct Mdp {
  std::vector<std::vector<Choice>> choices;  ///< per state, at least one
  std::vector<Q> state_reward;               ///< per state
  uint32_t num_states() const { return static_cast<uint32_t>(choices.size()); }
};

/// An expected reward: a rational, or +infinity.
struct Reward {
  bool infinite = false;
  Q value;
};

/// The DTMC that `policy` (a local choice index per state) induces on `m`.
Mdp induced(const Mdp& m, const std::vector<uint32_t>& policy);

/// DTMC (each state's first choice): P(phi1 U target) per state.
std::vector<Q> until(const Mdp& dtmc, const Bitset& phi1, const Bitset& target);

/// DTMC: R[F target] per state with PRISM's rule: 0 on the target, +infinity where
/// P(F target) < 1, else the expected reward accumulated before reaching the target.
std::vector<Reward> reach_reward(const Mdp& dtmc, const Bitset& target);

/// max (or min) over strategies of P(phi1 U<=k target): k exact Bellman steps, which is
/// exact for any model since the step-bounded optimum is the finite-horizon recursion.
std::vector<Q> bounded_until(const Mdp& m, const Bitset& phi1, const Bitset& target, uint32_t k,
                             bool max);

/// The four unbounded optima of an MDP for target `target`, per state, over all memoryless
/// deterministic policies, with PRISM's conventions for rewards (recur's reward.h):
///   rmin: min over the policies that reach the target with probability 1 from the state,
///         +infinity if there is none;
///   rmax: +infinity if some policy misses the target with positive probability from the
///         state, else the max.
struct Optima {
  std::vector<Q> pmin, pmax;
  std::vector<Reward> rmin, rmax;
};
Optima optima(const Mdp& m, const Bitset& target);

/// DTMC: the long-run average of `f` from every state (PRISM's S=? / R[S]): the BSCCs by
/// reachability closure, each one's stationary distribution by Gaussian elimination of
/// pi (P - I) = 0 with sum pi = 1, weighted by the probability of reaching it.
std::vector<Q> steady_state(const Mdp& dtmc, const std::vector<Q>& f);

/// The number of memoryless deterministic policies of `m`, i.e. of solves optima() does.
uint64_t num_policies(const Mdp& m);

}  // namespace recur::test::exact
