// Inducing the DTMC of a memoryless strategy (PRISM's explicit "reduce" of an MDP by a
// strategy, here with optional restriction to the reachable part): one row per kept state,
// copied from the chosen choice with its columns renumbered; every per-state and per-row
// annotation of the model is carried over so that the induced model can be checked, exported
// and reported like any other.
#include "recur/strategy/strategy.h"

#include <string>

#include "recur/base/error.h"

namespace recur::strategy {

using model::Model;

MemorylessStrategy from_solution(const solve::Solution& sol) { return {sol.choices}; }

InducedModel induce_mapped(const Model& mdp, const MemorylessStrategy& strategy,
                           bool reachable_only) {
  const model::SparseMatrix& mx = mdp.matrix;
  uint32_t n = mdp.num_states();
  RECUR_REQUIRE(strategy.choice.size() == n,
                "strategy has " + std::to_string(strategy.choice.size()) + " entries for " +
                    std::to_string(n) + " states");
  auto chosen_row = [&](uint32_t s) -> uint32_t {
    if (mx.num_choices(s) == 0) return solve::kNoState;
    int32_t c = strategy.choice[s];
    if (c < 0 || static_cast<uint32_t>(c) >= mx.num_choices(s))
      throw Error::usage("strategy: no valid choice for state " + std::to_string(s) + " (" +
                         std::to_string(c) + " of " + std::to_string(mx.num_choices(s)) + ")");
    return mx.first_row(s) + static_cast<uint32_t>(c);
  };

  Bitset keep(n, !reachable_only);
  if (reachable_only) {
    std::vector<uint32_t> stack;
    for (uint32_t s : mdp.initial_states)
      if (!keep.test(s)) {
        keep.set(s);
        stack.push_back(s);
      }
    while (!stack.empty()) {
      uint32_t s = stack.back();
      stack.pop_back();
      uint32_t r = chosen_row(s);
      if (r == solve::kNoState) continue;
      for (uint32_t t : mx.row_cols(r))
        if (!keep.test(t)) {
          keep.set(t);
          stack.push_back(t);
        }
    }
  }

  InducedModel out;
  out.new_state.assign(n, solve::kNoState);
  for (uint32_t s = keep.first(); s < n; s = keep.next(s + 1)) {
    out.new_state[s] = static_cast<uint32_t>(out.original_state.size());
    out.original_state.push_back(s);
  }
  uint32_t k = static_cast<uint32_t>(out.original_state.size());

  Model& d = out.dtmc;
  d.type = model::ModelType::Dtmc;
  d.action_names = mdp.action_names;
  d.matrix.group_start.resize(size_t{k} + 1);
  d.matrix.row_start.assign(1, 0);
  std::vector<uint32_t> rows(k);
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t s = out.original_state[i];
    uint32_t r = chosen_row(s);
    rows[i] = r;
    d.matrix.group_start[i] = i;
    if (r == solve::kNoState) {
      d.matrix.cols.push_back(i);
      d.matrix.vals.push_back(1.0);
      d.choice_action.push_back(0);
    } else {
      auto cols = mx.row_cols(r);
      auto vals = mx.row_vals(r);
      for (size_t e = 0; e < cols.size(); ++e) {
        d.matrix.cols.push_back(out.new_state[cols[e]]);
        d.matrix.vals.push_back(vals[e]);
      }
      d.choice_action.push_back(mdp.choice_action.empty() ? 0 : mdp.choice_action[r]);
    }
    d.matrix.close_row();
  }
  d.matrix.group_start[k] = k;

  for (uint32_t s : mdp.initial_states)
    if (out.new_state[s] != solve::kNoState) d.initial_states.push_back(out.new_state[s]);
  for (const auto& [name, set] : mdp.labels) {
    Bitset b(k);
    for (uint32_t i = 0; i < k; ++i)
      if (set.size() == n && set.test(out.original_state[i])) b.set(i);
    d.labels[name] = b;
  }
  Bitset init(k);
  for (uint32_t s : d.initial_states) init.set(s);
  d.labels["init"] = init;
  if (!d.labels.count("deadlock")) d.labels["deadlock"] = Bitset(k);

  for (const auto& rs : mdp.rewards) {
    model::RewardStructure nr;
    nr.name = rs.name;
    if (rs.has_state()) {
      nr.state.resize(k);
      for (uint32_t i = 0; i < k; ++i) nr.state[i] = rs.state[out.original_state[i]];
    }
    if (rs.has_choice()) {
      nr.choice.resize(k);
      for (uint32_t i = 0; i < k; ++i)
        nr.choice[i] = rows[i] == solve::kNoState ? 0.0 : rs.choice[rows[i]];
    }
    d.rewards.push_back(std::move(nr));
  }

  d.variable_names = mdp.variable_names;
  d.variable_is_bool = mdp.variable_is_bool;
  if (mdp.has_valuations()) d.valuations = mdp.valuations.select(out.original_state);
  if (mdp.observation.size() == n) {
    d.observation.resize(k);
    for (uint32_t i = 0; i < k; ++i) d.observation[i] = mdp.observation[out.original_state[i]];
    d.num_observations = mdp.num_observations;
    d.observable_names = mdp.observable_names;
    d.observation_valuations = mdp.observation_valuations;
  }
  return out;
}

Model induce(const Model& mdp, const MemorylessStrategy& strategy, bool reachable_only) {
  return induce_mapped(mdp, strategy, reachable_only).dtmc;
}

}  // namespace recur::strategy
