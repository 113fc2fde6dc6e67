#pragma once
// Interval iteration on one block of Bellman equations (an SCC of the unknown part, or the
// whole unknown part), over a compact copy of the block: the states it reaches are folded
// into one constant per row and bound (their certified lower and upper values), the sweeps
// are Gauss-Seidel in a breadth-first order from the block's exits, and every few sweeps the
// geometric decay of the bounds is extrapolated to a candidate pair of bounds that is kept
// only when one checked Bellman step proves it (F(u) <= u, F(l) >= l). See docs/numerics.md.
#include <optional>

#include "recur/solve/equations.h"

namespace recur::solve {

/// How interval_block ended.
enum class BlockOutcome {
  Precise,  ///< every half-width within opts.epsilon / 4 (relative when opts.relative)
  Stalled,  ///< the bounds stopped moving before that (the block is as tight as its inputs)
  Failed,   ///< no upper bound verified, or the iteration budget ran out
};

/// Interval iteration on `block.unknown`, every other state fixed at its bounds in `lo` and
/// `hi` (full-size vectors). On entry lo holds valid lower bounds of the block's states; their
/// entries of hi are set here: to `upper` (a bound of every state of the block) when given
/// (probabilities), else to a guessed upper
/// bound that verifies (optimistic value iteration). On exit lo and hi hold certified bounds
/// of the block unless the outcome is Failed. The fixed point of the block must be unique
/// (the callers' precomputations and quotients ensure it). `stats.iterations` counts sweeps;
/// the block has opts.max_iterations of them. `index_map` (may be null) is scratch for
/// looking up the block's states: size num_states, all kNoState on entry and again on exit.
BlockOutcome interval_block(const Equations& block, std::vector<double>& lo,
                            std::vector<double>& hi, std::optional<double> upper,
                            const SolveOptions& opts, SolveStats& stats,
                            std::vector<uint32_t>* index_map = nullptr);

}  // namespace recur::solve
