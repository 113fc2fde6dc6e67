#pragma once
// The numeric kernel shared by all unbounded solvers: Bellman equations on a CSR matrix
//   x(s) = opt_{r allowed in s} ( state_reward(s) + choice_reward(r) + sum_t P(r,t) x(t) )
// for the `unknown` states, with x fixed elsewhere. Solved exactly in one backward pass when
// the unknown part is acyclic (self-loops allowed), else by value iteration or, with
// SolveOptions::sound (the default), policy iteration with direct solves or interval
// iteration, with certified bounds.
#include <cstdint>
#include <optional>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// One fixed-point problem. Pointers are borrowed and may be null (zero rewards, all rows).
struct Equations {
  const model::SparseMatrix* matrix = nullptr;
  std::vector<uint32_t> unknown;                       ///< increasing state ids
  const std::vector<double>* state_reward = nullptr;   ///< per state
  const std::vector<double>* choice_reward = nullptr;  ///< per row
  const Bitset* allowed = nullptr;                     ///< rows that may be chosen
  Direction dir = Direction::Max;
  /// The caller's precomputation proved every unknown state's value positive (prob0 took
  /// the zeros out), so sound mode need not look for states whose value is exactly 0.
  bool known_positive = false;
};

/// Solves `eq`. On entry `x` (size num_states) holds the fixed values of the known states and
/// the start values of the unknown ones, which must be below the least fixed point (0 is
/// fine for non-negative problems); on exit it holds the solution. In sound mode, `upper`
/// is a valid upper bound of every unknown state's value to start from (1 for probabilities
/// in a model whose unknown part has no end component); without it an upper bound is guessed
/// from the lower iteration and verified (optimistic value iteration, Hartmanns & Kaminski
/// 2020).
/// Sound mode first tries policy iteration with direct solves (policy_iteration.h), whose
/// result is certified by certify.h; if that is too large or fails, interval iteration.
/// `bounds` (if given) receives the certified bounds (for interval iteration, the final
/// interval, whose midpoint is returned in x; if it did not converge, the last interval,
/// with upper = +Infinity where no upper bound verified).
SolveStats solve_equations(const Equations& eq, std::vector<double>& x, const SolveOptions& opts,
                           std::optional<double> upper = std::nullopt, Enclosure* bounds = nullptr);

/// Optimal local choices for the unknown states of `eq` under values `x` (choices[s] for
/// other states are left alone). Without `progress`, the first row with the optimal value.
/// With `progress` (the states where the objective is already achieved, e.g. prob1 states
/// for Pmax), among the rows within `tolerance` (relative when `relative`) of the optimum, a
/// row that moves towards `progress` (an attractor over near-optimal rows), so that the
/// strategy cannot circle in an end component; states it cannot reach use the plain argopt.
void choose(const Equations& eq, const std::vector<double>& x, double tolerance, bool relative,
            const Bitset* progress, std::vector<int32_t>& choices);

/// One Bellman update of state s from `x`; `best_row` (may be null) gets the optimal row or
/// stays untouched when the state has no allowed row (the value is then the state reward).
double bellman(const Equations& eq, uint32_t s, const double* x, uint32_t* best_row);

}  // namespace recur::solve
