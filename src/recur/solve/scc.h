#pragma once
// Strongly connected components, bottom SCCs and maximal end components of explicit models.
#include <cstdint>
#include <limits>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"

namespace recur::solve {

/// Marks states outside the analysed set in component vectors.
inline constexpr uint32_t kNoComponent = std::numeric_limits<uint32_t>::max();

/// A partition of (some) states into components.
struct Components {
  std::vector<uint32_t> of;  ///< per state: component index, or kNoComponent
  uint32_t count = 0;
};

/// SCCs of the graph on `states` whose edges are the transitions of the rows in `rows`
/// (all rows if null); edges leaving `states` are ignored. Components are numbered in the
/// order Tarjan's algorithm closes them (successor components first). Iterative.
Components strongly_connected(const model::SparseMatrix& m, const Bitset& states,
                              const Bitset* rows = nullptr);

/// The bottom SCCs of the whole graph (all rows): the SCCs no transition leaves. Each
/// vector holds the states of one BSCC in increasing order.
std::vector<std::vector<uint32_t>> bottom_sccs(const model::SparseMatrix& m);

/// Maximal end components inside `states` using only rows in `eligible` (all if null):
/// sets C with a set of rows, each owned by a state of C with all successors in C, whose
/// graph is strongly connected. `internal` (if given) receives the rows of the MECs.
Components maximal_end_components(const model::SparseMatrix& m, const Bitset& states,
                                  const Bitset* eligible = nullptr, Bitset* internal = nullptr);

}  // namespace recur::solve
