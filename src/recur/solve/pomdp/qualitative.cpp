// Qualitative precomputation for the grid method. prob1e is the standard nested fixpoint
// (Baier & Katoen, "Principles of Model Checking", Alg. 45; PRISM's MDPModelChecker.prob1E):
// the outer greatest fixpoint shrinks a candidate set U, the inner least fixpoint collects
// the states that can reach the target using only choices that stay in U.
#include "recur/solve/pomdp/qualitative.h"

#include <algorithm>

namespace recur::solve::pomdp {

Bitset prob1e(const model::Model& m, const Bitset& target) {
  const auto& mx = m.matrix;
  const uint32_t n = m.num_states(), rows = mx.num_rows();
  // Predecessor choices per state (CSR) and the state of each row.
  std::vector<uint32_t> row_state(rows);
  for (uint32_t s = 0; s < n; ++s)
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) row_state[r] = s;
  std::vector<uint64_t> pstart(n + 1, 0);
  for (uint32_t c : mx.cols) ++pstart[c + 1];
  for (uint32_t s = 0; s < n; ++s) pstart[s + 1] += pstart[s];
  std::vector<uint32_t> pred(mx.cols.size());
  {
    std::vector<uint64_t> fill(pstart.begin(), pstart.end() - 1);
    for (uint32_t r = 0; r < rows; ++r)
      for (uint32_t c : mx.row_cols(r)) pred[fill[c]++] = r;
  }
  std::vector<uint8_t> in_u(n, 1), in_r(n, 0), ok(rows, 0);
  std::vector<uint32_t> queue;
  while (true) {
    for (uint32_t r = 0; r < rows; ++r) {
      bool all = true;
      for (uint32_t c : mx.row_cols(r)) all = all && in_u[c];
      ok[r] = all && in_u[row_state[r]];
    }
    std::fill(in_r.begin(), in_r.end(), 0);
    queue.clear();
    for (uint32_t s = 0; s < n; ++s)
      if (target.test(s) && in_u[s]) {
        in_r[s] = 1;
        queue.push_back(s);
      }
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      uint32_t t = queue[qi];
      for (uint64_t k = pstart[t]; k < pstart[t + 1]; ++k) {
        uint32_t r = pred[k];
        uint32_t s = row_state[r];
        if (ok[r] && !in_r[s]) {
          in_r[s] = 1;
          queue.push_back(s);
        }
      }
    }
    if (in_r == in_u) break;
    in_u = in_r;
  }
  Bitset result(n);
  for (uint32_t s = 0; s < n; ++s)
    if (in_u[s]) result.set(s);
  return result;
}

ObservationLevels observation_levels(const model::Model& m, const std::vector<bool>& unknown) {
  const auto& mx = m.matrix;
  const uint32_t nobs = m.num_observations;
  // Successor observations per observation, deduplicated.
  std::vector<std::vector<uint32_t>> succ(nobs);
  ObservationLevels out;
  out.level.assign(nobs, 0);
  out.cyclic.assign(nobs, 0);
  for (uint32_t s = 0; s < m.num_states(); ++s) {
    uint32_t o = m.observation[s];
    if (!unknown[o]) continue;
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      for (uint32_t t : mx.row_cols(r)) {
        uint32_t o2 = m.observation[t];
        if (!unknown[o2]) continue;
        succ[o].push_back(o2);
        if (o2 == o) out.cyclic[o] = 1;
      }
  }
  for (auto& v : succ) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  // Tarjan's algorithm, iterative. Components complete in reverse topological order, so
  // every successor component of a finished component already has its level.
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> index(nobs, kNone), low(nobs, 0), comp(nobs, kNone);
  std::vector<uint32_t> comp_level;
  std::vector<uint32_t> stack;
  std::vector<std::pair<uint32_t, uint32_t>> dfs;
  uint32_t counter = 0;
  for (uint32_t root = 0; root < nobs; ++root) {
    if (!unknown[root] || index[root] != kNone) continue;
    dfs.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    while (!dfs.empty()) {
      uint32_t o = dfs.back().first;
      uint32_t& i = dfs.back().second;
      if (i < succ[o].size()) {
        uint32_t o2 = succ[o][i++];
        if (index[o2] == kNone) {
          index[o2] = low[o2] = counter++;
          stack.push_back(o2);
          dfs.push_back({o2, 0});
        } else if (comp[o2] == kNone) {
          low[o] = std::min(low[o], index[o2]);
        }
        continue;
      }
      dfs.pop_back();
      if (!dfs.empty()) low[dfs.back().first] = std::min(low[dfs.back().first], low[o]);
      if (low[o] != index[o]) continue;
      // o roots a component: pop it, then give it a level above all its successors.
      uint32_t c = static_cast<uint32_t>(comp_level.size());
      std::vector<uint32_t> members;
      while (true) {
        uint32_t x = stack.back();
        stack.pop_back();
        comp[x] = c;
        members.push_back(x);
        if (x == o) break;
      }
      uint32_t lvl = 0;
      for (uint32_t x : members)
        for (uint32_t y : succ[x])
          if (comp[y] != c) lvl = std::max(lvl, comp_level[comp[y]] + 1);
      comp_level.push_back(lvl);
      bool cyc = members.size() > 1;
      for (uint32_t x : members) {
        out.level[x] = lvl;
        if (cyc) out.cyclic[x] = 1;
        if (out.cyclic[x]) out.acyclic = false;
      }
    }
  }
  return out;
}

}  // namespace recur::solve::pomdp
