#pragma once
// The exact one-state update of acyclic parts with certified bounds in the same pass: where a
// state's successors other than itself have final values (an acyclic unknown part in reverse
// topological order, or a trivial SCC after the blocks it reaches), its value is
// opt_r (reward + sum_{t != s} P(r,t) x(t)) / (1 - P(r,s)), and the same formula on the
// successors' lower and upper bounds, widened by the rounding error of its computation,
// encloses the exact value. One pass then gives the value and a certified interval, where a
// separate certification (a second solve and Bellman checks) cost four times the pass.
#include <cstdint>
#include <vector>

#include "recur/solve/equations.h"

namespace recur::solve {

/// Sets x[s] (exactly as the plain one-pass update computes it), lo[s] and hi[s] (certified
/// bounds) from the entries of its successors other than s, which must hold final values and
/// certified bounds. False, with nothing written, when this does not apply: a row that loops
/// on s with probability 1 (or within 1e-15 of it) or has two loop entries, a negative
/// reward, probability or successor bound, or a result that is not finite.
bool interval_update(const Equations& eq, uint32_t s, std::vector<double>& x,
                     std::vector<double>& lo, std::vector<double>& hi);

}  // namespace recur::solve
