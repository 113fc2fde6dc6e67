#pragma once
// Small hand-built models for the solve and strategy tests.
#include <cstdint>
#include <initializer_list>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"

namespace recur::test {

using Row = std::vector<std::pair<uint32_t, double>>;

/// A DTMC with one row per state.
inline model::Model make_dtmc(const std::vector<Row>& rows, std::vector<uint32_t> init = {0}) {
  model::ModelBuilder b(model::ModelType::Dtmc);
  for (const Row& row : rows) {
    b.begin_state();
    b.begin_choice();
    for (auto [t, p] : row) b.add(t, p);
  }
  return b.finish(std::move(init));
}

/// An MDP: per state, its choices; choice j of a state gets action j + 1 (names "a1", ...).
inline model::Model make_mdp(const std::vector<std::vector<Row>>& states,
                             std::vector<uint32_t> init = {0}) {
  model::ModelBuilder b(model::ModelType::Mdp);
  size_t max_choices = 0;
  for (const auto& choices : states) {
    b.begin_state();
    max_choices = std::max(max_choices, choices.size());
    for (size_t j = 0; j < choices.size(); ++j) {
      b.begin_choice(static_cast<uint32_t>(j + 1));
      for (auto [t, p] : choices[j]) b.add(t, p);
    }
  }
  model::Model m = b.finish(std::move(init));
  for (size_t j = 0; j < max_choices; ++j) m.action_names.push_back("a" + std::to_string(j + 1));
  return m;
}

inline Bitset bits(uint32_t n, std::initializer_list<uint32_t> set) {
  Bitset b(n);
  for (uint32_t i : set) b.set(i);
  return b;
}

/// Knuth-Yao's die from a fair coin: states 0..6 flip coins, 7..12 are the outcomes 1..6.
inline model::Model knuth_yao_die() {
  return make_dtmc({
      {{1, 0.5}, {2, 0.5}},  // 0
      {{3, 0.5}, {4, 0.5}},  // 1
      {{5, 0.5}, {6, 0.5}},  // 2
      {{1, 0.5}, {7, 0.5}},  // 3
      {{8, 0.5}, {9, 0.5}},  // 4
      {{10, 0.5}, {11, 0.5}},  // 5
      {{2, 0.5}, {12, 0.5}},  // 6
      {{7, 1}}, {{8, 1}}, {{9, 1}}, {{10, 1}}, {{11, 1}}, {{12, 1}},
  });
}

/// A random MDP with 1-3 choices per state, biased towards end components, with one
/// reward structure (state and choice rewards, many zeros).
inline model::Model random_mdp(std::mt19937& rng, uint32_t n) {
  std::uniform_int_distribution<uint32_t> state(0, n - 1), fan(1, 3), nchoices(1, 3);
  std::uniform_real_distribution<double> weight(0.1, 1.0), rew(0.0, 3.0);
  std::bernoulli_distribution zero(0.4);
  std::vector<std::vector<test::Row>> states(n);
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t c = nchoices(rng);
    for (uint32_t j = 0; j < c; ++j) {
      test::Row row;
      uint32_t k = fan(rng);
      double total = 0;
      for (uint32_t i = 0; i < k; ++i) {
        double w = weight(rng);
        // Bias towards self and neighbours to create end components.
        uint32_t t = zero(rng) ? (s + i) % n : state(rng);
        row.push_back({t, w});
        total += w;
      }
      for (auto& e : row) e.second /= total;
      states[s].push_back(row);
    }
  }
  auto m = make_mdp(states);
  model::RewardStructure r{"r", std::vector<double>(n), std::vector<double>(m.num_choices())};
  for (uint32_t s = 0; s < n; ++s) r.state[s] = zero(rng) ? 0.0 : rew(rng);
  for (auto& v : r.choice) v = zero(rng) ? 0.0 : rew(rng);
  m.rewards.push_back(r);
  return m;
}

}  // namespace recur::test
