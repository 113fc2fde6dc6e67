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

namespace {

// How far ahead (in queue positions) a breadth-first search fetches offsets and entries.
constexpr size_t kAhead = 16;

// In the breadth-first loops over the backward graph (pre's offsets `start`, entries `rows`):
// the offsets of the state kAhead on in the queue and the entries of the one half as far, so
// that both random reads have landed when the loop gets there.
void fetch_ahead(const std::vector<uint32_t>& queue, size_t head, const uint32_t* start,
                 const uint32_t* rows) {
  if (head + kAhead < queue.size()) __builtin_prefetch(start + queue[head + kAhead]);
  if (head + kAhead / 2 < queue.size()) __builtin_prefetch(rows + start[queue[head + kAhead / 2]]);
}

void set_rows(Bitset& rows, const SparseMatrix& m, uint32_t s) {
  for (uint32_t r = m.first_row(s), end = m.end_row(s); r < end; ++r) rows.set(r);
}

}  // namespace

Predecessors predecessors(const SparseMatrix& m) {
  Predecessors p;
  const uint32_t n = m.num_states();
  const uint32_t rows = m.num_rows();
  // Huge pages: rabin N=5's backward graph is 0.8 GB (recur/base/huge_pages.h). One thread:
  // split by target halves over two (each thread reading every entry, writing its half), or
  // with the counts fetched ahead, the build of rabin N=5's took as long (0.7 s).
  reserve_huge(p.start, size_t{n} + 1);
  p.start.assign(size_t{n} + 1, 0);
  for (uint32_t c : m.cols) ++p.start[c + 1];
  for (uint32_t s = 0; s < n; ++s) p.start[s + 1] += p.start[s];
  reserve_huge(p.row, m.cols.size());
  p.row.resize(m.cols.size());
  // start[c] serves as the fill cursor of c (no second array of a word per state): after the
  // pass it holds the end of c, which is the start of c + 1, so the array shifts back by one.
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t e = m.row_start[r], end = m.row_start[r + 1]; e < end; ++e)
      p.row[p.start[m.cols[e]]++] = r;
  for (uint32_t s = n; s > 0; --s) p.start[s] = p.start[s - 1];
  p.start[0] = 0;
  // A DTMC whose every state has its one row (row r is state r) needs no owner structure.
  bool empty_group = false;
  for (uint32_t s = 0; s < n; ++s) {
    p.identity = p.identity && m.group_start[s] == s;
    empty_group = empty_group || m.group_start[s] == m.group_start[s + 1];
  }
  p.identity = p.identity && rows == n;
  if (p.identity) return p;
  if (empty_group) {
    reserve_huge(p.row_state, rows);
    p.row_state.resize(rows);
    for (uint32_t s = 0; s < n; ++s)
      for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) p.row_state[r] = s;
    return p;
  }
  const size_t words = (size_t{rows} + 63) / 64;
  p.first.assign(words, 0);
  for (uint32_t s = 0; s < n; ++s) {
    const uint32_t r = m.group_start[s];
    p.first[r >> 6] |= uint64_t{1} << (r & 63);
  }
  p.before.resize(words);
  uint32_t count = 0;
  for (size_t w = 0; w < words; ++w) {
    p.before[w] = count;
    count += static_cast<uint32_t>(std::popcount(p.first[w]));
  }
  return p;
}

namespace {

// Backward closure: all states reaching `to` via states in `through` (to included), breadth
// first so that the next states' offsets and entries can be fetched ahead: each state of
// rabin N=5 (27M states, 178M entries) costs two cache misses, and a depth-first stack waits
// for each in turn (1.7 s; 0.x s with the look-ahead).
Bitset backward_closure(const SparseMatrix& m, const Predecessors& pre, const Bitset& through,
                        const Bitset& to) {
  Bitset result = to;
  // Room for every state up front, on huge pages: grown by doubling, the queue of rabin N=5
  // (110 MB) cost 0.4 s of copies and page faults.
  std::vector<uint32_t> queue;
  reserve_huge(queue, m.num_states());
  for (uint32_t s = to.first(); s < to.size(); s = to.next(s + 1)) queue.push_back(s);
  const uint32_t* start = pre.start.data();
  const uint32_t* rows = pre.row.data();
  const bool all = through.all();
  if (pre.identity) {
    for (size_t head = 0; head < queue.size(); ++head) {
      fetch_ahead(queue, head, start, rows);
      const uint32_t t = queue[head];
      for (uint32_t e = start[t], end = start[t + 1]; e < end; ++e) {
        const uint32_t s = rows[e];
        if (result.test(s) || (!all && !through.test(s))) continue;
        result.set(s);
        queue.push_back(s);
      }
    }
    return result;
  }
  Bitset done(m.num_rows());
  if (all) {
    for (uint32_t s : queue) set_rows(done, m, s);
  } else {
    for (uint32_t s = 0; s < m.num_states(); ++s)
      if (result.test(s) || !through.test(s)) set_rows(done, m, s);
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    fetch_ahead(queue, head, start, rows);
    const uint32_t t = queue[head];
    for (uint32_t e = start[t], end = start[t + 1]; e < end; ++e) {
      const uint32_t r = rows[e];
      if (done.test(r)) continue;
      const uint32_t s = pre.owner(r);
      result.set(s);
      set_rows(done, m, s);
      queue.push_back(s);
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
  Bitset hit(mx.num_rows());
  Bitset forced = phi2;
  std::vector<uint32_t> stack = phi2.indices();
  while (!stack.empty()) {
    uint32_t t = stack.back();
    stack.pop_back();
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t r = pre.row[e];
      if (hit.test(r)) continue;
      hit.set(r);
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
        if (!hit.test(r)) {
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
  // out: the rows no attractor may use any more: those of states that left u, and those with
  // an entry into such a state. Kept up to date as u shrinks (each removed state visits its
  // entries once), instead of rescanning every row per round: the rounds are many on large
  // models (consensus N=6 `Pmax`: 28). A bit per row rather than a count.
  Bitset out(mx.num_rows());
  // Marks what `gone` (left u, which no longer holds them) takes out; true when a row of a
  // state still in u is among them. If none is, the attractor of the last round (or, before
  // the first, the closure that made u, which used every row) is still valid: it never used
  // those rows, so u is the fixed point.
  auto leave = [&](const Bitset& gone) {
    bool shrinks = false;
    for (uint32_t t = gone.first(); t < n; t = gone.next(t + 1)) set_rows(out, mx, t);
    for (uint32_t t = gone.first(); t < n; t = gone.next(t + 1))
      for (uint32_t e = pre.start[t], end = pre.start[t + 1]; e < end; ++e) {
        const uint32_t r = pre.row[e];
        if (out.test(r)) continue;
        out.set(r);
        shrinks = shrinks || u.test(pre.owner(r));
      }
    return shrinks;
  };
  bool shrinks = leave(~u);
  // The layer choices need one attractor even when u is the fixed point already.
  std::vector<int32_t> layer_choice;
  if (choices) layer_choice = huge_vector<int32_t>(n, -1);
  bool layered = false;
  std::vector<uint32_t> queue;
  reserve_huge(queue, n);
  while (shrinks || (choices && !layered)) {
    // Attractor of phi2 within u over rows that stay in u, breadth first, so that choices
    // follow the layers. `skip` adds the rows of the states attracted already: an entry
    // costs one bit test, and the owner is looked up only for the state that joins.
    Bitset skip = out;
    for (uint32_t s = phi2.first(); s < n; s = phi2.next(s + 1)) set_rows(skip, mx, s);
    Bitset v = phi2;
    queue.clear();
    for (uint32_t s = phi2.first(); s < n; s = phi2.next(s + 1)) queue.push_back(s);
    for (size_t head = 0; head < queue.size(); ++head) {
      if (head + kAhead < queue.size()) __builtin_prefetch(pre.start.data() + queue[head + kAhead]);
      if (head + kAhead / 2 < queue.size())
        __builtin_prefetch(pre.row.data() + pre.start[queue[head + kAhead / 2]]);
      const uint32_t t = queue[head];
      for (uint32_t e = pre.start[t], end = pre.start[t + 1]; e < end; ++e) {
        const uint32_t r = pre.row[e];
        if (skip.test(r)) continue;
        const uint32_t s = pre.owner(r);
        v.set(s);
        set_rows(skip, mx, s);
        if (choices) layer_choice[s] = static_cast<int32_t>(r - mx.first_row(s));
        queue.push_back(s);
      }
    }
    layered = true;
    if (v == u) break;
    const Bitset gone = u - v;
    u = std::move(v);
    shrinks = leave(gone);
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
