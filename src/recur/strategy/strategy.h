#pragma once
// Memoryless strategies of MDPs and the DTMCs they induce (PRISM's "reduce"; Storm's
// applyScheduler).
#include <cstdint>
#include <vector>

#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::strategy {

/// A memoryless deterministic strategy: per state the local choice index, -1 = undefined.
struct MemorylessStrategy {
  std::vector<int32_t> choice;
};

/// The strategy recorded in a solution (SolveOptions::produce_choices).
MemorylessStrategy from_solution(const solve::Solution& sol);

/// An induced DTMC with the correspondence between its states and the original ones.
struct InducedModel {
  model::Model dtmc;
  std::vector<uint32_t> original_state;  ///< new state -> original state
  std::vector<uint32_t> new_state;       ///< original state -> new state, or solve::kNoState
};

/// The DTMC obtained by always taking the strategy's choice. With `reachable_only` it keeps
/// only the states reachable from the initial states under the strategy, renumbered in
/// increasing original order. Labels, initial states, rewards (a state's choice reward is
/// the chosen row's), valuations and observations follow the states; the action of each row
/// is that of the chosen choice. States without choices get a self-loop (action 0, reward 0).
/// Requires a defined choice (0 <= c < num_choices) for every kept state that has choices;
/// Error{Usage} otherwise.
InducedModel induce_mapped(const model::Model& mdp, const MemorylessStrategy& strategy,
                           bool reachable_only = true);

/// induce_mapped(...).dtmc.
model::Model induce(const model::Model& mdp, const MemorylessStrategy& strategy,
                    bool reachable_only = true);

}  // namespace recur::strategy
