#pragma once
// The order in which block_solve (equations.cpp) solves the SCCs of an unknown part: by
// levels of the SCC graph, so that the blocks of one level, which do not reach each other,
// can be solved at the same time on several cores.
#include <cstdint>
#include <functional>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/scc.h"

namespace recur::solve {

/// The components of `comp` grouped into levels: a component's level is one more than the
/// highest level of the components its rows (those in `rows`, all if null) lead to, 0 when
/// they lead to none. Components of one level do not reach each other; every component a
/// component reaches has a lower level. `comp` must number successor components first (as
/// strongly_connected does); members[start[k] .. start[k+1]) are the states of component k.
std::vector<std::vector<uint32_t>> component_levels(const model::SparseMatrix& m,
                                                    const Components& comp,
                                                    const std::vector<uint32_t>& start,
                                                    const std::vector<uint32_t>& members,
                                                    const Bitset* rows);

/// Runs task(i, worker) for every i in [0, count), on `workers` threads (worker 0 is the
/// calling thread; fewer when count is smaller), each taking the next i when it is done.
/// An exception thrown by a task is rethrown here once every thread has ended.
void run_parallel(uint32_t count, uint32_t workers,
                  const std::function<void(uint32_t, uint32_t)>& task);

}  // namespace recur::solve
