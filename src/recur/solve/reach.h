#pragma once
// Probabilistic reachability: next, until and step-bounded until, for DTMCs and MDPs
// (PRISM's computeNextProbs, computeUntilProbs, computeBoundedUntilProbs).
#include <cstdint>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// P(X phi) per state: the min/max over choices of the probability of moving into phi.
/// States without choices get 0.
Solution next(const model::Model& m, const Bitset& phi, Direction dir);

/// Min/max P(phi1 U phi2) per state. prob0/prob1 fix the values 0 and 1; the rest is solved
/// in one backward pass when acyclic, else by value iteration (PRISM's stopping rule) or by
/// interval iteration when opts.sound (Pmax then works on the MEC quotient). With
/// opts.produce_choices, the choices form an optimal memoryless strategy: for Pmax they make
/// progress towards phi2 (no circling in end components), for Pmin they keep prob0E states
/// at probability 0.
Solution until(const model::Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir,
               const SolveOptions& opts);

/// Min/max P(phi1 U[lo,hi] phi2): phi2 at some step in [lo,hi], phi1 at all earlier steps.
/// hi = kUnbounded means ">= lo"; lo = 0, hi = k is "<= k". As PRISM does, it first solves
/// the window phi1 U<=(hi-lo) phi2 (or the unbounded until), then takes lo steps restricted
/// to phi1. Choices (if asked for) are those of the first step. Requires lo <= hi.
Solution bounded_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
                       uint32_t lo, uint32_t hi, Direction dir, const SolveOptions& opts);

/// Choice 0 for every state with a choice, -1 for the others.
std::vector<int32_t> default_choices(const model::Model& m);

}  // namespace recur::solve
