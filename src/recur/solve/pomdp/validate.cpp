// Checks that a model is a POMDP the belief methods can use, and PRISM's unobservation
// numbering (which orders the coordinates of each observation's belief simplex).
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "recur/base/error.h"
#include "recur/solve/pomdp/fixed_grid.h"

namespace recur::solve::pomdp {

const std::string& BeliefStrategy::action_name(uint32_t i) const {
  static const std::string none;
  return action[i] < 0 ? none : action_names[static_cast<size_t>(action[i])];
}

std::vector<std::string> validate_pomdp(const model::Model& m) {
  std::vector<std::string> problems;
  const uint32_t n = m.num_states();
  if (m.type != model::ModelType::Pomdp) problems.push_back("model is not a POMDP");
  if (m.observation.size() != n) {
    problems.push_back("observation has " + std::to_string(m.observation.size()) +
                       " entries for " + std::to_string(n) + " states");
    return problems;
  }
  if (m.choice_action.size() != m.num_choices())
    problems.push_back("choice_action has " + std::to_string(m.choice_action.size()) +
                       " entries for " + std::to_string(m.num_choices()) + " choices");
  if (m.initial_states.empty()) problems.push_back("model has no initial state");
  std::vector<int64_t> first(m.num_observations, -1);  // first state of each observation
  for (uint32_t s = 0; s < n && problems.size() < 20; ++s) {
    uint32_t o = m.observation[s];
    if (o >= m.num_observations) {
      problems.push_back("state " + std::to_string(s) + " has observation " + std::to_string(o) +
                         " >= num_observations " + std::to_string(m.num_observations));
      continue;
    }
    if (m.matrix.num_choices(s) == 0) {
      problems.push_back("state " + std::to_string(s) + " has no choice (deadlock)");
      continue;
    }
    if (first[o] < 0) {
      first[o] = s;
      continue;
    }
    uint32_t f = static_cast<uint32_t>(first[o]);
    uint32_t k = m.matrix.num_choices(s);
    if (k != m.matrix.num_choices(f)) {
      problems.push_back("states " + std::to_string(f) + " and " + std::to_string(s) +
                         " have observation " + std::to_string(o) + " but " +
                         std::to_string(m.matrix.num_choices(f)) + " and " + std::to_string(k) +
                         " choices");
      continue;
    }
    if (m.choice_action.size() != m.num_choices()) continue;
    for (uint32_t i = 0; i < k; ++i) {
      uint32_t a = m.choice_action[m.matrix.first_row(f) + i];
      uint32_t b = m.choice_action[m.matrix.first_row(s) + i];
      if (a != b) {
        auto name = [&](uint32_t x) {
          return x < m.action_names.size() ? "\"" + m.action_names[x] + "\"" : std::to_string(x);
        };
        problems.push_back("states " + std::to_string(f) + " and " + std::to_string(s) +
                           " have observation " + std::to_string(o) + " but local choice " +
                           std::to_string(i) + " has action " + name(a) + " and " + name(b));
        break;
      }
    }
  }
  return problems;
}

std::vector<uint32_t> prism_unobservations(const model::Model& m,
                                           std::span<const uint32_t> discovery_order) {
  const uint32_t n = m.num_states();
  const auto nv = static_cast<uint32_t>(m.variable_names.size());
  if (!m.has_valuations())
    throw Error::usage("prism_unobservations needs the model's state valuations");
  std::vector<uint32_t> order(discovery_order.begin(), discovery_order.end());
  if (order.empty()) {
    // Breadth-first over the rows, as PRISM's construction explores.
    std::vector<uint8_t> seen(n, 0);
    for (uint32_t s : m.initial_states)
      if (!seen[s]) {
        seen[s] = 1;
        order.push_back(s);
      }
    for (size_t i = 0; i < order.size(); ++i) {
      uint32_t s = order[i];
      for (uint32_t r = m.matrix.first_row(s); r < m.matrix.end_row(s); ++r)
        for (uint32_t t : m.matrix.row_cols(r))
          if (!seen[t]) {
            seen[t] = 1;
            order.push_back(t);
          }
    }
    for (uint32_t s = 0; s < n; ++s)
      if (!seen[s]) order.push_back(s);
  }
  std::vector<uint32_t> hidden;
  for (uint32_t v = 0; v < nv; ++v)
    if (std::find(m.observable_names.begin(), m.observable_names.end(), m.variable_names[v]) ==
        m.observable_names.end())
      hidden.push_back(v);
  std::map<std::vector<int32_t>, uint32_t> index;  // once per state, not on a hot path
  std::vector<uint32_t> result(n, 0);
  std::vector<int32_t> key(hidden.size());
  for (uint32_t s : order) {
    for (size_t i = 0; i < hidden.size(); ++i) key[i] = m.value(s, hidden[i]);
    auto [it, added] = index.emplace(key, static_cast<uint32_t>(index.size()));
    result[s] = it->second;
  }
  return result;
}

}  // namespace recur::solve::pomdp
