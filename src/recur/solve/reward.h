#pragma once
// Expected rewards with PRISM's semantics: reachability R[F phi], cumulative R[C<=k],
// instantaneous R[I=k] and total R[C]. A step from state s by choice r earns
// state[s] + choice[r] (state reward while in s, transition reward when r is taken).
#include <cstdint>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// Min/max expected reward accumulated until reaching `target` (R[F target]). Target states
/// get 0 and collect nothing. +Infinity where the target is not reached with probability 1:
/// for DTMCs and Rmax outside prob1A (some strategy misses it), for Rmin outside prob1E (no
/// strategy reaches it surely). For Rmin, zero-reward end components are collapsed first,
/// so value iteration from 0 cannot stop at a too small value; the returned strategy then
/// walks each such component to its best exit.
Solution reach_reward(const model::Model& m, const model::RewardStructure& rew,
                      const Bitset& target, Direction dir, const SolveOptions& opts);

/// Min/max expected reward accumulated in the first k steps (R[C<=k]); k steps of value
/// iteration from 0. Choices (always filled) are those of the first step.
Solution cumulative_reward(const model::Model& m, const model::RewardStructure& rew, uint32_t k,
                           Direction dir);

/// Min/max expected state reward at step k (R[I=k]); choice rewards do not count, as in
/// PRISM. Choices (always filled) are those of the first step.
Solution instantaneous_reward(const model::Model& m, const model::RewardStructure& rew,
                              uint32_t k, Direction dir);

/// Expected total reward (R[C]). +Infinity where a cycle with positive reward is reached with
/// positive probability (DTMC: a BSCC with positive reward; MDP max: a positive end
/// component reachable under some strategy). Rmin on MDPs is unsupported, as in PRISM
/// (Error{Unsupported}).
Solution total_reward(const model::Model& m, const model::RewardStructure& rew, Direction dir,
                      const SolveOptions& opts);

}  // namespace recur::solve
