// Graph precomputations for probabilistic model checking, after PRISM's explicit engine
// (prob0/prob1 in explicit.MDPModelChecker) and Storm's utility/graph.h, with our own
// formulation: every fixed point is a worklist over the backward graph, so each inner pass
// is O(states + transitions) and nothing recurses.
//
//  - prob0A = complement of backward reachability of phi2 through phi1.
//  - prob0E = complement of the "forced" attractor: s joins when every choice has a successor
//    already in it.
//  - prob1A = complement of the states that can reach prob0E through phi1 \ phi2 (an
//    adversary that reaches a Pmin=0 state with positive probability spoils probability 1).
//  - prob1E = greatest fixed point over U of the attractor of phi2 using choices that stay in
//    U (de Alfaro's algorithm); the attractor layers give the progress choices.
#include "recur/solve/graph.h"

#include <deque>

#include "recur/base/huge_pages.h"
#include "recur/base/huge_vector.h"

namespace recur::solve {

using model::Model;
using model::SparseMatrix;

Predecessors predecessors(const SparseMatrix& m) {
  Predecessors p;
  uint32_t n = m.num_states();
  // Huge pages: rabin N=5's backward graph is 1.1 GB (recur/base/huge_pages.h).
  reserve_huge(p.start, size_t{n} + 1);
  p.start.assign(size_t{n} + 1, 0);
  for (uint32_t c : m.cols) ++p.start[c + 1];
  for (uint32_t s = 0; s < n; ++s) p.start[s + 1] += p.start[s];
  reserve_huge(p.row, m.cols.size());
  p.row.resize(m.cols.size());
  // A DTMC whose every state has its one row (row r is state r) needs no owner table: 4 bytes
  // per state less, and one indirection less per visited entry.
  bool identity = m.num_rows() == n;
  for (uint32_t s = 0; s < n && identity; ++s) identity = m.group_start[s] == s;
  if (!identity) {
    reserve_huge(p.row_state, m.num_rows());
    p.row_state.resize(m.num_rows());
    for (uint32_t s = 0; s < n; ++s)
      for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) p.row_state[r] = s;
  }
  // start[c] serves as the fill cursor of c (no second array of a word per state): after the
  // pass it holds the end of c, which is the start of c + 1, so the array shifts back by one.
  const uint32_t rows = m.num_rows();
  for (uint32_t r = 0; r < rows; ++r)
    for (uint64_t e = m.row_start[r], end = m.row_start[r + 1]; e < end; ++e)
      p.row[p.start[m.cols[e]]++] = r;
  for (uint32_t s = n; s > 0; --s) p.start[s] = p.start[s - 1];
  p.start[0] = 0;
  return p;
}

namespace {

// Backward closure: all states reaching `to` via states in `through` (to included).
Bitset backward_closure(const SparseMatrix& m, const Predecessors& pre, const Bitset& through,
                        const Bitset& to) {
  Bitset result = to;
  std::vector<uint32_t> stack = to.indices();
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t s = pre.owner(pre.row[e]);
      if (!result.test(s) && through.test(s)) {
        result.set(s);
        stack.push_back(s);
      }
    }
  }
  return result;
}

}  // namespace

Bitset prob0(const Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir) {
  if (!m.is_nondeterministic() || dir == Direction::Max) return prob0a(m, phi1, phi2);
  return prob0e(m, phi1, phi2);
}

Bitset prob1(const Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir) {
  if (!m.is_nondeterministic() || dir == Direction::Min) return prob1a(m, phi1, phi2);
  return prob1e(m, phi1, phi2);
}

Bitset prob0a(const Model& m, const Bitset& phi1, const Bitset& phi2, const Predecessors* given) {
  Predecessors own;
  const Predecessors& pre = given ? *given : (own = predecessors(m.matrix));
  return ~backward_closure(m.matrix, pre, phi1, phi2);
}

Bitset prob0e(const Model& m, const Bitset& phi1, const Bitset& phi2, std::vector<int32_t>* choices,
              const Predecessors* given) {
  const SparseMatrix& mx = m.matrix;
  Predecessors own;
  const Predecessors& pre = given ? *given : (own = predecessors(mx));
  uint32_t n = mx.num_states();
  // unhit[s]: choices of s without a successor in the forced set yet.
  std::vector<uint32_t> unhit = huge_vector<uint32_t>(n, 0);
  for (uint32_t s = 0; s < n; ++s) unhit[s] = mx.num_choices(s);
  std::vector<char> hit = huge_vector<char>(mx.num_rows(), 0);
  Bitset forced = phi2;
  std::vector<uint32_t> stack = phi2.indices();
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t r = pre.row[e];
      if (hit[r]) continue;
      hit[r] = 1;
      uint32_t s = pre.owner(r);
      if (--unhit[s] == 0 && !forced.test(s) && phi1.test(s)) {
        forced.set(s);
        stack.push_back(s);
      }
    }
  }
  Bitset result = ~forced;
  if (choices) {
    for (uint32_t s = result.first(); s < n; s = result.next(s + 1)) {
      int32_t c = mx.num_choices(s) > 0 ? 0 : -1;
      for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
        if (!hit[r]) {
          c = static_cast<int32_t>(r - mx.first_row(s));
          break;
        }
      (*choices)[s] = c;
    }
  }
  return result;
}

Bitset prob1a(const Model& m, const Bitset& phi1, const Bitset& phi2, const Predecessors* given) {
  Predecessors own;
  const Predecessors& pre = given ? *given : (own = predecessors(m.matrix));
  Bitset no = prob0e(m, phi1, phi2, nullptr, &pre);
  return ~backward_closure(m.matrix, pre, phi1 - phi2, no);
}

Bitset prob1e(const Model& m, const Bitset& phi1, const Bitset& phi2, std::vector<int32_t>* choices,
              const Predecessors* given, const Bitset* can_reach) {
  const SparseMatrix& mx = m.matrix;
  uint32_t n = mx.num_states();
  Predecessors own;
  const Predecessors& pre = given ? *given : (own = predecessors(mx));
  // Only states that can reach phi2 at all are candidates.
  Bitset u = can_reach ? *can_reach : backward_closure(mx, pre, phi1, phi2);
  // outside[r]: entries of row r into states not in u. Kept up to date as u shrinks (each
  // removed state counts once per entry into it), instead of rescanning every row per round:
  // the rounds are many on large models (consensus N=6 `Pmax`: 28).
  std::vector<uint32_t> outside = huge_vector<uint32_t>(mx.num_rows(), 0);
  for (uint32_t s = u.first(); s < n; s = u.next(s + 1))
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      for (uint32_t c : mx.row_cols(r))
        if (!u.test(c)) ++outside[r];
  std::vector<int32_t> layer_choice = huge_vector<int32_t>(n, -1);
  const std::vector<uint32_t> targets = phi2.indices();
  std::vector<uint32_t> queue;
  while (true) {
    // Attractor of phi2 within u over rows that stay in u, breadth first, so that choices
    // follow the layers.
    Bitset v = phi2;
    queue = targets;
    for (size_t head = 0; head < queue.size(); ++head) {
      uint32_t t = queue[head];
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
        uint32_t r = pre.row[e];
        uint32_t s = pre.owner(r);
        if (v.test(s) || !u.test(s) || outside[r] != 0) continue;
        v.set(s);
        layer_choice[s] = static_cast<int32_t>(r - mx.first_row(s));
        queue.push_back(s);
      }
    }
    if (v == u) break;
    Bitset gone = u - v;
    for (uint32_t t = gone.first(); t < n; t = gone.next(t + 1))
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) ++outside[pre.row[e]];
    u = v;
  }
  if (choices) {
    Bitset set = u - phi2;
    for (uint32_t s = set.first(); s < n; s = set.next(s + 1)) (*choices)[s] = layer_choice[s];
  }
  return u;
}

Bitset attractor_choices(const Model& m, const Bitset& from, const Bitset& within,
                         const Bitset* rows, std::vector<int32_t>& choices) {
  const SparseMatrix& mx = m.matrix;
  Predecessors pre = predecessors(mx);
  Bitset done = from;
  std::vector<uint32_t> queue = from.indices();
  for (size_t head = 0; head < queue.size(); ++head) {
    uint32_t t = queue[head];
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t r = pre.row[e];
      uint32_t s = pre.owner(r);
      if (done.test(s) || !within.test(s) || (rows && !rows->test(r))) continue;
      choices[s] = static_cast<int32_t>(r - mx.first_row(s));
      done.set(s);
      queue.push_back(s);
    }
  }
  return done;
}

Bitset reachable(const Model& m, const Bitset& from) {
  const SparseMatrix& mx = m.matrix;
  Bitset seen = from;
  std::vector<uint32_t> stack = from.indices();
  while (!stack.empty()) {
    uint32_t s = stack.back();
    stack.pop_back();
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      for (uint32_t t : mx.row_cols(r))
        if (!seen.test(t)) {
          seen.set(t);
          stack.push_back(t);
        }
  }
  return seen;
}

Bitset backward_reachable(const Model& m, const Bitset& through, const Bitset& to,
                          const Predecessors* given) {
  Predecessors own;
  const Predecessors& pre = given ? *given : (own = predecessors(m.matrix));
  return backward_closure(m.matrix, pre, through, to);
}

Bitset exists_until(const Model& m, const Bitset& phi1, const Bitset& phi2) {
  return backward_reachable(m, phi1, phi2);
}

Bitset forall_until(const Model& m, const Bitset& phi1, const Bitset& phi2) {
  const SparseMatrix& mx = m.matrix;
  uint32_t n = mx.num_states();
  Predecessors pre = predecessors(mx);
  // pending[s]: transitions of s (over all choices) not yet known to enter the result.
  std::vector<uint64_t> pending(n);
  for (uint32_t s = 0; s < n; ++s)
    pending[s] = mx.row_start[mx.end_row(s)] - mx.row_start[mx.first_row(s)];
  Bitset result = phi2;
  std::vector<uint32_t> stack = phi2.indices();
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t s = pre.owner(pre.row[e]);
      if (result.test(s)) continue;
      if (--pending[s] == 0 && phi1.test(s)) {
        result.set(s);
        stack.push_back(s);
      }
    }
  }
  return result;
}

Bitset exists_globally(const Model& m, const Bitset& phi) {
  return ~forall_until(m, Bitset(m.num_states(), true), ~phi);
}

Bitset exists_next(const Model& m, const Bitset& phi) {
  const SparseMatrix& mx = m.matrix;
  Bitset result(mx.num_states());
  for (uint32_t s = 0; s < mx.num_states(); ++s) {
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s) && !result.test(s); ++r)
      for (uint32_t t : mx.row_cols(r))
        if (phi.test(t)) {
          result.set(s);
          break;
        }
  }
  return result;
}

Bitset forall_next(const Model& m, const Bitset& phi) {
  const SparseMatrix& mx = m.matrix;
  Bitset result(mx.num_states());
  for (uint32_t s = 0; s < mx.num_states(); ++s) {
    bool any = false, all = true;
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s) && all; ++r)
      for (uint32_t t : mx.row_cols(r)) {
        any = true;
        if (!phi.test(t)) {
          all = false;
          break;
        }
      }
    if (any && all) result.set(s);
  }
  return result;
}

}  // namespace recur::solve
