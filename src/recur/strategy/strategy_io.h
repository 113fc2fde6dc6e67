#pragma once
// Readable output of strategies.
#include <string>

#include "recur/model/model.h"
#include "recur/strategy/strategy.h"

namespace recur::strategy {

/// A table with one line per state that has a defined choice: the state index, its
/// valuation "(x=1,y=0)" if the model has valuations, and the action name (or "#k", the
/// local choice index, for an unlabelled choice). Columns are padded; a header line comes
/// first; every line ends with '\n'. With `only` (size num_states), only those states.
std::string strategy_table(const model::Model& m, const MemorylessStrategy& strategy,
                           const Bitset* only = nullptr);

}  // namespace recur::strategy
