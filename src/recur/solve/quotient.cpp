// End-component quotient construction (de Alfaro 1997; the "MEC quotient" of Baier et al.,
// CAV 2017, and PRISM's ZeroRewardECQuotient / maxQuotient), building a flat CSR matrix.
// Strategies are mapped back by a breadth-first walk inside each component towards the
// member whose leaving choice the quotient picked.
#include "recur/solve/quotient.h"

#include <deque>

#include "recur/solve/graph.h"
#include "recur/solve/solution.h"

namespace recur::solve {

using model::SparseMatrix;

namespace {

// Members of each component as CSR: members[start[k] .. start[k+1]).
void component_members(const Components& ecs, std::vector<uint32_t>& start,
                       std::vector<uint32_t>& members) {
  uint32_t n = static_cast<uint32_t>(ecs.of.size());
  start.assign(size_t{ecs.count} + 1, 0);
  for (uint32_t s = 0; s < n; ++s)
    if (ecs.of[s] != kNoComponent) ++start[ecs.of[s] + 1];
  for (uint32_t k = 0; k < ecs.count; ++k) start[k + 1] += start[k];
  members.resize(start.back());
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t s = 0; s < n; ++s)
    if (ecs.of[s] != kNoComponent) members[fill[ecs.of[s]]++] = s;
}

}  // namespace

Quotient collapse(const SparseMatrix& m, const Components& ecs, const Bitset& internal,
                  const Bitset& with_rows, const std::vector<double>* state_reward,
                  const std::vector<double>* choice_reward) {
  uint32_t n = m.num_states();
  Quotient q;
  q.ecs = ecs;
  q.internal = internal;
  std::vector<uint32_t> ec_start, members;
  component_members(ecs, ec_start, members);
  // Number the quotient states in order of first appearance.
  q.state_of.assign(n, kNoState);
  std::vector<uint32_t> ec_state(ecs.count, kNoState);
  std::vector<int64_t> origin;  // quotient state -> original state (>=0) or -(ec+1)
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t k = ecs.of[s];
    if (k == kNoComponent) {
      q.state_of[s] = static_cast<uint32_t>(origin.size());
      origin.push_back(s);
    } else {
      if (ec_state[k] == kNoState) {
        ec_state[k] = static_cast<uint32_t>(origin.size());
        origin.push_back(-static_cast<int64_t>(k) - 1);
      }
      q.state_of[s] = ec_state[k];
    }
  }
  bool rewards = (state_reward && !state_reward->empty()) || (choice_reward && !choice_reward->empty());
  auto add_row = [&](uint32_t s, uint32_t r) {
    for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) {
      q.matrix.cols.push_back(q.state_of[m.cols[e]]);
      q.matrix.vals.push_back(m.vals[e]);
    }
    q.matrix.close_row();
    q.row_origin.push_back(r);
    if (rewards) {
      double v = 0;
      if (state_reward && !state_reward->empty()) v += (*state_reward)[s];
      if (choice_reward && !choice_reward->empty()) v += (*choice_reward)[r];
      q.row_reward.push_back(v);
    }
  };
  q.matrix.group_start.assign(1, 0);
  q.matrix.row_start.assign(1, 0);
  for (int64_t o : origin) {
    if (o >= 0) {
      uint32_t s = static_cast<uint32_t>(o);
      if (with_rows.test(s))
        for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) add_row(s, r);
    } else {
      uint32_t k = static_cast<uint32_t>(-o - 1);
      for (uint32_t i = ec_start[k]; i < ec_start[k + 1]; ++i) {
        uint32_t s = members[i];
        for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
          if (!internal.test(r)) add_row(s, r);
      }
    }
    q.matrix.group_start.push_back(static_cast<uint32_t>(q.row_origin.size()));
  }
  return q;
}

void expand_choices(const SparseMatrix& m, const Quotient& q,
                    const std::vector<int32_t>& quotient_choices, const Bitset& states,
                    std::vector<int32_t>& choices) {
  uint32_t n = m.num_states();
  Bitset placed(n);
  std::vector<uint32_t> ec_start, members;
  Predecessors pre;
  bool have_pre = false;
  std::deque<uint32_t> queue;
  for (uint32_t s = states.first(); s < n; s = states.next(s + 1)) {
    uint32_t qs = q.state_of[s];
    int32_t qc = quotient_choices[qs];
    uint32_t k = q.ecs.of[s];
    if (k == kNoComponent) {
      choices[s] = qc < 0 ? -1
                          : static_cast<int32_t>(
                                q.row_origin[q.matrix.first_row(qs) + static_cast<uint32_t>(qc)] -
                                m.first_row(s));
      continue;
    }
    if (placed.test(s)) continue;
    if (qc < 0) {
      // No leaving row: every member stays inside on its first internal row.
      if (ec_start.empty()) component_members(q.ecs, ec_start, members);
      for (uint32_t i = ec_start[k]; i < ec_start[k + 1]; ++i) {
        uint32_t t = members[i];
        placed.set(t);
        for (uint32_t r = m.first_row(t); r < m.end_row(t); ++r)
          if (q.internal.test(r)) {
            choices[t] = static_cast<int32_t>(r - m.first_row(t));
            break;
          }
      }
      continue;
    }
    if (!have_pre) {
      pre = predecessors(m);
      have_pre = true;
    }
    uint32_t exit_row = q.row_origin[q.matrix.first_row(qs) + static_cast<uint32_t>(qc)];
    uint32_t exit_state = pre.owner(exit_row);
    choices[exit_state] = static_cast<int32_t>(exit_row - m.first_row(exit_state));
    placed.set(exit_state);
    queue.assign(1, exit_state);
    while (!queue.empty()) {
      uint32_t t = queue.front();
      queue.pop_front();
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
        uint32_t r = pre.row[e];
        uint32_t u = pre.owner(r);
        if (placed.test(u) || q.ecs.of[u] != k || !q.internal.test(r)) continue;
        choices[u] = static_cast<int32_t>(r - m.first_row(u));
        placed.set(u);
        queue.push_back(u);
      }
    }
  }
}

}  // namespace recur::solve
