// Tarjan's SCC algorithm (Tarjan 1972) with an explicit stack, so that models with millions
// of states cannot overflow the call stack; bottom SCCs as in PRISM's SCCComputer; and the
// classical MEC decomposition (de Alfaro 1997; Baier & Katoen, Algorithm 47): repeatedly
// split into SCCs and drop the rows that leave their SCC, until nothing changes.
#include "recur/solve/scc.h"

#include "recur/base/huge_vector.h"
#include "recur/solve/graph.h"

namespace recur::solve {

using model::SparseMatrix;

namespace {

struct Frame {
  uint32_t state;
  uint32_t row;
  uint64_t pos;
};

}  // namespace

Components strongly_connected(const SparseMatrix& m, const Bitset& states, const Bitset* rows) {
  constexpr uint32_t kUnset = kNoComponent;
  uint32_t n = m.num_states();
  Components result;
  assign_huge(result.of, n, kNoComponent);
  std::vector<uint32_t> index = huge_vector(n, kUnset), low = huge_vector<uint32_t>(n, 0);
  std::vector<char> on_stack = huge_vector<char>(n, 0);
  std::vector<uint32_t> stack;
  std::vector<Frame> frames;
  uint32_t counter = 0;

  auto open = [&](uint32_t s) {
    index[s] = low[s] = counter++;
    stack.push_back(s);
    on_stack[s] = 1;
    uint32_t r = m.first_row(s);
    frames.push_back({s, r, r < m.end_row(s) ? m.row_start[r] : 0});
  };
  // Next successor of the frame's state inside `states`, or kUnset when exhausted.
  auto advance = [&](Frame& f) -> uint32_t {
    uint32_t end = m.end_row(f.state);
    while (f.row < end) {
      if (rows && !rows->test(f.row)) {
        ++f.row;
        if (f.row < end) f.pos = m.row_start[f.row];
        continue;
      }
      if (f.pos < m.row_start[f.row + 1]) {
        uint32_t w = m.cols[f.pos++];
        if (states.test(w)) return w;
        continue;
      }
      ++f.row;
      if (f.row < end) f.pos = m.row_start[f.row];
    }
    return kUnset;
  };

  for (uint32_t root = states.first(); root < n; root = states.next(root + 1)) {
    if (index[root] != kUnset) continue;
    open(root);
    while (!frames.empty()) {
      Frame& f = frames.back();
      uint32_t v = f.state;
      uint32_t w = advance(f);
      if (w != kUnset) {
        if (index[w] == kUnset) {
          open(w);  // invalidates f
        } else if (on_stack[w] && index[w] < low[v]) {
          low[v] = index[w];
        }
        continue;
      }
      if (low[v] == index[v]) {
        uint32_t x;
        do {
          x = stack.back();
          stack.pop_back();
          on_stack[x] = 0;
          result.of[x] = result.count;
        } while (x != v);
        ++result.count;
      }
      frames.pop_back();
      if (!frames.empty()) {
        uint32_t u = frames.back().state;
        if (low[v] < low[u]) low[u] = low[v];
      }
    }
  }
  return result;
}

std::vector<std::vector<uint32_t>> bottom_sccs(const SparseMatrix& m) {
  uint32_t n = m.num_states();
  Components c = strongly_connected(m, Bitset(n, true));
  std::vector<char> bottom(c.count, 1);
  for (uint32_t s = 0; s < n; ++s)
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
      for (uint32_t t : m.row_cols(r))
        if (c.of[t] != c.of[s]) bottom[c.of[s]] = 0;
  std::vector<uint32_t> id(c.count, kNoComponent);
  std::vector<std::vector<uint32_t>> result;
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t k = c.of[s];
    if (!bottom[k]) continue;
    if (id[k] == kNoComponent) {
      id[k] = static_cast<uint32_t>(result.size());
      result.emplace_back();
    }
    result[id[k]].push_back(s);
  }
  return result;
}

Components maximal_end_components(const SparseMatrix& m, const Bitset& states,
                                  const Bitset* eligible, Bitset* internal) {
  uint32_t n = m.num_states();
  Bitset live = states;
  Bitset active(m.num_rows());
  std::vector<uint32_t> rows_left(n, 0);  // active rows per live state
  for (uint32_t s = live.first(); s < n; s = live.next(s + 1))
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
      if (!eligible || eligible->test(r)) {
        active.set(r);
        ++rows_left[s];
      }
  // A state without active rows is in no end component, nor is a row that may enter such a
  // state: removing them at once (the attractor of the removed states, over the backward
  // graph) does in one round what the plain loop does one layer per SCC decomposition
  // (consensus N=6 `Pmax`: 18 decompositions of up to 619k states, 1.1 s, before).
  Predecessors pre = predecessors(m);
  std::vector<uint32_t> removed;
  auto drop_row = [&](uint32_t r) {
    active.reset(r);
    uint32_t s = pre.owner(r);
    if (--rows_left[s] == 0) {
      live.reset(s);
      removed.push_back(s);
    }
  };
  auto propagate = [&] {
    while (!removed.empty()) {
      uint32_t t = removed.back();
      removed.pop_back();
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e)
        if (uint32_t r = pre.row[e]; active.test(r) && live.test(pre.owner(r))) drop_row(r);
    }
  };
  for (uint32_t s = live.first(); s < n; s = live.next(s + 1))
    if (rows_left[s] == 0) {
      live.reset(s);
      removed.push_back(s);
    }
  for (uint32_t s = 0; s < n; ++s)  // rows leaving the analysed set
    if (!states.test(s)) removed.push_back(s);
  propagate();
  Components c;
  while (true) {
    c = strongly_connected(m, live, &active);
    bool changed = false;
    for (uint32_t s = live.first(); s < n; s = live.next(s + 1))
      for (uint32_t r = m.first_row(s); r < m.end_row(s) && live.test(s); ++r) {
        if (!active.test(r)) continue;
        for (uint32_t t : m.row_cols(r))
          if (!live.test(t) || c.of[t] != c.of[s]) {
            drop_row(r);
            changed = true;
            break;
          }
      }
    propagate();
    if (!changed) break;
  }
  // Renumber the surviving SCCs densely.
  Components result;
  result.of.assign(n, kNoComponent);
  std::vector<uint32_t> id(c.count, kNoComponent);
  for (uint32_t s = live.first(); s < n; s = live.next(s + 1)) {
    uint32_t k = c.of[s];
    if (id[k] == kNoComponent) id[k] = result.count++;
    result.of[s] = id[k];
  }
  if (internal) *internal = active;
  return result;
}

}  // namespace recur::solve
