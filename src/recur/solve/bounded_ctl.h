#pragma once
// Step-bounded CTL until, E[phi1 U[lo,hi] phi2] and A[phi1 U[lo,hi] phi2], on the graph of an
// explicit model (some choice has a transition s -> t). PRISM itself refuses bounded CTL
// ("Model checking of bounded CTL operators is not supported"); recur gives them the path
// semantics of PRISM's bounded P operator: phi2 holds at some step j with lo <= j <= hi and
// phi1 at every step before j.
#include <cstdint>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// Some path (through any choices) satisfies phi1 U[lo,hi] phi2 (hi == kUnbounded: no upper
/// bound; needs lo <= hi).
Bitset exists_bounded_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
                            uint32_t lo, uint32_t hi);

/// Every path does (a state without successors only if it satisfies the formula at step 0).
Bitset forall_bounded_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
                            uint32_t lo, uint32_t hi);

}  // namespace recur::solve
