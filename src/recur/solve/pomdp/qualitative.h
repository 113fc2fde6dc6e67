#pragma once
// The few graph computations the grid method needs (kept here so solve/pomdp does not wait
// for recur_solve): PRISM's prob1 (exists) precomputation and the observation graph.
#include <cstdint>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"

namespace recur::solve::pomdp {

/// States from which some strategy of the underlying MDP reaches `target` with probability 1
/// (PRISM's prob1(..., min = false), the greatest-fixpoint algorithm of de Alfaro).
Bitset prob1e(const model::Model& m, const Bitset& target);

/// The strongly connected components of the graph "o -> o' if a state of o has a
/// transition into o'", restricted to the observations marked in `unknown`, ordered for a
/// backward pass: level 0 holds components without unknown successors, and every edge
/// between components goes to a lower level. `cyclic[o]`: o's component has a cycle (two or
/// more observations, or a self-loop), so its values need iterating.
struct ObservationLevels {
  std::vector<uint32_t> level;  // per observation (0 for observations not unknown)
  std::vector<uint8_t> cyclic;  // per observation
  bool acyclic = true;          // no unknown observation is cyclic
};
ObservationLevels observation_levels(const model::Model& m, const std::vector<bool>& unknown);

}  // namespace recur::solve::pomdp
