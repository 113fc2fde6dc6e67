#pragma once
// A posteriori error bounds for an approximate solution of Bellman equations whose unknown
// part has a unique fixed point x* (ensured by the callers: prob0/prob1, end-component
// quotients). For a monotone Bellman operator F with a unique fixed point, F(u) <= u implies
// u >= x* and F(l) >= l implies l <= x*; both are checked state by state, in floating point
// with a margin that covers the rounding of the check itself.
#include <cstdint>
#include <functional>
#include <vector>

#include "recur/solve/equations.h"

namespace recur::solve {

/// Solves (I - P_rows) y = w on the unknown states for the policy `rows` (w and y in the
/// order of eq.unknown), in place.
using PolicySolve = std::function<void(std::vector<double>&)>;

/// Bounds lower <= x* <= upper (full-size vectors; equal to x outside eq.unknown) around the
/// candidate `x` of the policy `rows`: x -/+ 4y, where y solves y = w + P_rows y for w the
/// residual of x plus 1e-13 |x| (so the policy's own step has slack at every state), then
/// raised/lowered where another row or rounding breaks the check, for at most 50 rounds.
/// False when either bound fails to verify.
bool certify(const Equations& eq, const std::vector<double>& x, const std::vector<uint32_t>& rows,
             const PolicySolve& solve_policy, std::vector<double>& lower,
             std::vector<double>& upper, SolveStats& stats);

/// Checks F(upper) <= upper (`above`) or F(lower) >= lower (!above) on eq.unknown, moving
/// the offending states to the checked value for at most `rounds` rounds; true once a full
/// round changes nothing.
bool verify_bound(const Equations& eq, std::vector<double>& bound, bool above, uint32_t rounds,
                  SolveStats& stats);

}  // namespace recur::solve
