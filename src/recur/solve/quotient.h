#pragma once
// End-component quotients: each end component of a given decomposition becomes one state
// whose choices are the choices of its members that leave it. Used where end components
// break value iteration: zero-reward ECs for Rmin and R[C] max, and all ECs for interval
// iteration of Pmax.
#include <cstdint>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/scc.h"

namespace recur::solve {

struct Quotient {
  model::SparseMatrix matrix;         ///< the quotient; rows only for collapsed and `with_rows` states
  std::vector<uint32_t> state_of;     ///< original state -> quotient state
  std::vector<uint32_t> row_origin;   ///< quotient row -> original row
  std::vector<double> row_reward;     ///< per quotient row: owner's state reward + choice reward
  Components ecs;                     ///< the collapsed components (original state ids)
  Bitset internal;                    ///< rows inside the components (dropped)
};

/// Collapses the components `ecs` (whose rows inside are `internal`, as returned by
/// maximal_end_components). States outside components keep their rows if in `with_rows`, and
/// get no rows otherwise (they are meant to have fixed values). `state_reward` and
/// `choice_reward` may be null.
Quotient collapse(const model::SparseMatrix& m, const Components& ecs, const Bitset& internal,
                  const Bitset& with_rows, const std::vector<double>* state_reward,
                  const std::vector<double>* choice_reward);

/// Turns choices of the quotient (per quotient state, local index or -1) into choices of the
/// original model for the original states in `states`: a collapsed component's members walk
/// inside it (over internal rows) to the member owning the chosen leaving row, so that the
/// component is left with probability 1; with no chosen row they stay inside.
void expand_choices(const model::SparseMatrix& m, const Quotient& q,
                    const std::vector<int32_t>& quotient_choices, const Bitset& states,
                    std::vector<int32_t>& choices);

}  // namespace recur::solve
