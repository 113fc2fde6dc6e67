#pragma once
// Qualitative (graph-based) algorithms over explicit models: the prob0/prob1 precomputations
// of PRISM (and Storm's utility/graph.h), CTL's existential and universal operators, and
// forward reachability. All work on the graph "some choice has a transition s -> t".
#include <bit>
#include <cstdint>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// The backward graph of a matrix: for each state the rows (choices) with a transition into
/// it, and for each row the state it belongs to. 32-bit offsets: a matrix holds at most
/// SparseMatrix::kMaxEntries entries. The owner of a row is its rank among the rows that start
/// a state's group (a bit per row and a count per 64 rows, rather than 4 bytes per row: rabin
/// N=5 has 49.6M rows); a matrix with a state without rows, where ranks cannot tell the owner,
/// keeps a table instead.
struct Predecessors {
  std::vector<uint32_t> start;      // per state + 1, into `row`
  std::vector<uint32_t> row;        // rows entering the state (once per matrix entry)
  bool identity = true;             // row r is state r (a DTMC): no owner structure
  std::vector<uint64_t> first;      // per row, a bit: the row is its state's first
  std::vector<uint32_t> before;     // per word of `first`: the first rows in earlier words
  std::vector<uint32_t> row_state;  // per row its state, only when some state has no rows
  uint32_t owner(uint32_t r) const {
    if (identity) return r;
    if (!row_state.empty()) return row_state[r];
    const uint64_t upto = first[r >> 6] & (~uint64_t{0} >> (63 - (r & 63)));
    return before[r >> 6] + static_cast<uint32_t>(std::popcount(upto)) - 1;
  }
};

/// Builds the backward graph in O(states + entries).
Predecessors predecessors(const model::SparseMatrix& m);

/// States where P(phi1 U phi2) = 0: for Max, under every strategy (prob0A); for Min, under
/// some strategy (prob0E). For a DTMC the direction is irrelevant.
Bitset prob0(const model::Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir);

/// States where the min (Min: prob1A) or max (Max: prob1E) probability of phi1 U phi2 is 1.
Bitset prob1(const model::Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir);

/// prob0A: P(phi1 U phi2) = 0 under all strategies (no path reaches phi2 through phi1).
/// Each of prob0a/prob0e/prob1a/prob1e takes the backward graph `pre` of m.matrix if the
/// caller has it (a model of 178M transitions has a 1 GB one), else builds its own.
Bitset prob0a(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
              const Predecessors* pre = nullptr);
/// prob0E: some strategy gives probability 0. If `choices` is given (size num_states), it
/// receives, for the result states, a local choice keeping the probability at 0.
Bitset prob0e(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
              std::vector<int32_t>* choices = nullptr, const Predecessors* pre = nullptr);
/// prob1A: every strategy gives probability 1.
Bitset prob1a(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
              const Predecessors* pre = nullptr);
/// prob1E: some strategy gives probability 1. If `choices` is given (size num_states), it
/// receives, for the result states outside phi2, a local choice that stays inside the result
/// and moves one attractor layer closer to phi2: following these choices reaches phi2 with
/// probability 1 (a plain argmax could loop in an end component forever).
/// `can_reach`, if given, is E[phi1 U phi2] (the complement of prob0a), which prob1e starts from.
Bitset prob1e(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
              std::vector<int32_t>* choices = nullptr, const Predecessors* pre = nullptr,
              const Bitset* can_reach = nullptr);

/// Breadth-first backward attractor of `from` inside `within`: each state of `within`
/// outside `from` that can reach `from` (using rows in `rows`, all if null) gets in
/// `choices` a row with a successor one layer closer. Returns `from` plus the attracted
/// states. Following the choices from an attracted state reaches `from` with positive
/// probability (with probability 1 if the rows stay inside the attracted set).
Bitset attractor_choices(const model::Model& m, const Bitset& from, const Bitset& within,
                         const Bitset* rows, std::vector<int32_t>& choices);

/// States reachable from `from` (included) in any number of steps.
Bitset reachable(const model::Model& m, const Bitset& from);
/// States that can reach `to` (included) through states of `through`.
Bitset backward_reachable(const model::Model& m, const Bitset& through, const Bitset& to,
                          const Predecessors* pre = nullptr);

/// CTL E[phi1 U phi2]: some path (through any choices) stays in phi1 until phi2.
Bitset exists_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2);
/// CTL A[phi1 U phi2]: every path does. States without successors satisfy it only in phi2.
Bitset forall_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2);
/// CTL E[G phi]: some infinite path stays in phi forever.
Bitset exists_globally(const model::Model& m, const Bitset& phi);
/// CTL EX phi: some successor (of any choice) is in phi.
Bitset exists_next(const model::Model& m, const Bitset& phi);
/// CTL AX phi: the state has successors, and all successors of all choices are in phi.
Bitset forall_next(const model::Model& m, const Bitset& phi);

}  // namespace recur::solve
