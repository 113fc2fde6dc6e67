#pragma once
// The few graph computations the grid method needs (kept here so solve/pomdp does not wait
// for recur_solve): PRISM's prob1 (exists) precomputation and the observation graph.
#include <cstdint>
#include <optional>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"

namespace recur::solve::pomdp {

/// States from which some strategy of the underlying MDP reaches `target` with probability 1
/// (PRISM's prob1(..., min = false), the greatest-fixpoint algorithm of de Alfaro).
Bitset prob1e(const model::Model& m, const Bitset& target);

/// Heights of the observations marked in `unknown` in the graph "o -> o' if a state of o has
/// a transition into o'", restricted to unknown observations: height 0 for an observation
/// with no unknown successor, else 1 + the largest successor height. std::nullopt if that
/// graph has a cycle (including a self-loop).
std::optional<std::vector<uint32_t>> observation_heights(const model::Model& m,
                                                         const std::vector<bool>& unknown);

}  // namespace recur::solve::pomdp
