// Strategy tables for people: state, valuation, action, aligned in columns.
#include "recur/strategy/strategy_io.h"

#include <algorithm>
#include <vector>

#include "recur/base/error.h"

namespace recur::strategy {

std::string strategy_table(const model::Model& m, const MemorylessStrategy& strategy,
                           const Bitset* only) {
  uint32_t n = m.num_states();
  RECUR_REQUIRE(strategy.choice.size() == n, "strategy_table: strategy size mismatch");
  size_t nv = m.variable_names.size();
  bool with_vals = m.has_valuations();
  std::vector<std::string> c0{"state"}, c1{"valuation"}, c2{"action"};
  if (with_vals) {
    std::string h = "(";
    for (size_t v = 0; v < nv; ++v) h += (v ? "," : "") + m.variable_names[v];
    c1[0] = h + ")";
  }
  for (uint32_t s = 0; s < n; ++s) {
    int32_t c = strategy.choice[s];
    if (c < 0 || static_cast<uint32_t>(c) >= m.matrix.num_choices(s)) continue;
    if (only && !only->test(s)) continue;
    c0.push_back(std::to_string(s));
    if (with_vals) {
      std::string v = "(";
      for (size_t i = 0; i < nv; ++i)
        v += (i ? "," : "") + m.variable_names[i] + "=" +
             std::to_string(m.value(s, static_cast<uint32_t>(i)));
      c1.push_back(v + ")");
    }
    uint32_t row = m.matrix.first_row(s) + static_cast<uint32_t>(c);
    uint32_t a = m.choice_action.empty() ? 0 : m.choice_action[row];
    const std::string& name = a < m.action_names.size() ? m.action_names[a] : std::string();
    c2.push_back(name.empty() ? "#" + std::to_string(c) : name);
  }
  auto width = [](const std::vector<std::string>& col) {
    size_t w = 0;
    for (const auto& x : col) w = std::max(w, x.size());
    return w;
  };
  size_t w0 = width(c0), w1 = with_vals ? width(c1) : 0;
  std::string out;
  for (size_t i = 0; i < c0.size(); ++i) {
    out += c0[i] + std::string(w0 - c0[i].size() + 2, ' ');
    if (with_vals) out += c1[i] + std::string(w1 - c1[i].size() + 2, ' ');
    out += c2[i] + '\n';
  }
  return out;
}

}  // namespace recur::strategy
