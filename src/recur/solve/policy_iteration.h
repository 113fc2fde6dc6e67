#pragma once
// Policy iteration with direct (profile LU) policy evaluation: the exact solution, up to
// floating-point rounding, of Bellman equations whose unknown part has a unique fixed
// point (the callers' precomputations and quotients ensure it). The caller certifies the
// result (certify.h); this only has to be accurate, and fast on the banded chains that make
// value iteration slow (consensus protocols, random walks).
#include <cstdint>
#include <memory>
#include <vector>

#include "recur/solve/equations.h"
#include "recur/solve/graph.h"
#include "recur/solve/profile_lu.h"

namespace recur::solve {

/// Limits of one direct solve; beyond them policy_iteration gives up (returns false).
struct DirectLimits {
  size_t max_entries = size_t{8} << 20;  ///< numbers in the LU factors (64 MiB)
  double max_flops = 4e9;                ///< multiply-adds of one factorisation
  uint32_t max_policies = 200;           ///< policy improvement rounds
};

/// Solves `eq` on its unknown states by policy iteration, starting from a proper policy (an
/// attractor towards the known states over the allowed rows). On success `x` holds the
/// values, `rows[s]` the chosen row of every unknown state, and `lu` the factorisation of
/// I - P of that policy on the unknown states (in the order of eq.unknown). False when a
/// limit is hit, a state cannot reach the known states, or a value is not finite.
bool policy_iteration(const Equations& eq, std::vector<double>& x, std::vector<uint32_t>& rows,
                      ProfileLU& lu, const DirectLimits& limits, SolveStats& stats);

/// What block_policy_iteration shares across the blocks of one problem, so that a block
/// costs time in its own size: a state -> local index map (all kNoState between calls). A
/// copy, with its own map, serves a block solved on another thread. (No backward graph of
/// the whole matrix: each block builds its own from its rows, so that the solve does not
/// hold one beside the model.)
struct BlockWorkspace {
  explicit BlockWorkspace(const model::SparseMatrix& m);
  std::vector<uint32_t> local;
};

/// policy_iteration for one block of a problem solved block by block: eq.unknown is the
/// block (one SCC, say), every other state is fixed at its value in `x` (the blocks it
/// reaches are solved already). Same contract as policy_iteration, except that `rows` is the
/// block's own: rows[i] is the row of eq.unknown[i] (a vector per state would sit at the
/// check's peak, and a block's rows are not needed once it is solved); `lu` factors the
/// block's I - P (local order of eq.unknown).
bool block_policy_iteration(const Equations& eq, std::vector<double>& x,
                            std::vector<uint32_t>& rows, ProfileLU& lu, const DirectLimits& limits,
                            BlockWorkspace& ws, SolveStats& stats);

/// I - P restricted to the unknown states under `rows` (rows[i]: the row of eq.unknown[i]), in the
/// local indices of eq.unknown (`local` maps states to them).
LocalMatrix policy_matrix(const Equations& eq, const std::vector<uint32_t>& rows,
                          const std::vector<uint32_t>& local);

}  // namespace recur::solve
