#pragma once
// Exploration on several threads at once (BuildOptions::threads > 1), after the sequential
// explorer has found its first states (a small model never starts threads). The state ids it gives
// are not PRISM's discovery order: they serve a build that sorts its states (sort_states), after
// which the model is the same as the sequential explorer's. The first deadlock in discovery
// order (the warning names it) is found afterwards by a breadth-first pass over the rows.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "recur/base/timer.h"
#include "recur/lang/program.h"
#include "recur/model/build/blocks.h"
#include "recur/model/build/builder.h"
#include "recur/model/build/probabilities.h"
#include "recur/model/build/state_store.h"
#include "recur/model/state_encoding.h"

namespace recur::model::build {

/// What exploration hands to the final assembly (builder.cpp): the states and their rows in
/// one id order, each row's entries with their probabilities (duplicates summed, in no
/// particular column order), and per row its action and transition rewards.
struct Exploration {
  std::unique_ptr<StateStore> store;  // keys only: its table is empty
  Blocks<uint32_t> group_start{0};    // per state: its first row, then the end
  Blocks<uint64_t> row_start{0};      // per row: its first entry, then the end
  Blocks<uint32_t> cols;
  ProbabilityColumn vals;
  Blocks<uint32_t> actions;
  std::vector<std::vector<double>> trans_rewards;  // per reward structure with any, per row
  std::vector<uint32_t> initial;                   // in the order the init block gave them
  std::vector<uint32_t> deadlocks;                 // the first in discovery order first
};

/// Explores `prog` on `threads` threads (not for exact mode or POMDPs), going on from the
/// sequential explorer's `start`: its states (ids 0 .. n-1), of which [0, explored) have
/// their rows in `start` (explored a multiple of ConcurrentStore::kPage), and its initial states
/// and deadlocks. Returns nothing when the sequential explorer must build the model instead
/// (from the start): on any modelling error (so that the error reported is the one it meets
/// first), --max-states, or ids running out. Throws Error{Limit} for --memory-limit and
/// --timeout.
std::optional<Exploration> explore_parallel(const lang::CheckedProgram& prog,
                                            const BuildOptions& opts, const StateEncoding& enc,
                                            unsigned threads, const Timer& timer, Exploration start,
                                            uint32_t explored);

}  // namespace recur::model::build
