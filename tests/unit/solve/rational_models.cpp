// Random rational models and their conversion (see rational_models.h).
#include "unit/solve/rational_models.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "unit/solve/test_models.h"

namespace recur::test::exact {

namespace {

// mpq_class(num, den) does not canonicalize, and GMP's arithmetic requires canonical operands.
Q fraction(long num, long den) {
  Q q(num, den);
  q.canonicalize();
  return q;
}

Dist random_dist(std::mt19937& rng, uint32_t s, uint32_t n, bool progress) {
  std::uniform_int_distribution<uint32_t> den(1, 10), fan(1, 3), state(0, n - 1);
  std::bernoulli_distribution local(0.5);
  uint32_t d = den(rng);
  uint32_t k = std::min(fan(rng), d);
  // k positive parts of d: k - 1 distinct cut points in 1..d-1.
  std::vector<uint32_t> cuts;
  for (uint32_t c = 1; c < d; ++c) cuts.push_back(c);
  std::shuffle(cuts.begin(), cuts.end(), rng);
  cuts.resize(k - 1);
  cuts.push_back(0);
  cuts.push_back(d);
  std::sort(cuts.begin(), cuts.end());
  // Parts that land on the same successor merge, so the row still sums to 1.
  std::map<uint32_t, Q> mass;
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t t = local(rng) ? (s + i) % n : state(rng);
    if (progress && i == 0 && s + 1 < n)
      t = std::uniform_int_distribution<uint32_t>(s + 1, n - 1)(rng);
    mass[t] += fraction(cuts[i + 1] - cuts[i], d);
  }
  Dist dist;
  for (const auto& [t, p] : mass) dist.emplace_back(t, p);
  return dist;
}

Q random_reward(std::mt19937& rng) {
  std::bernoulli_distribution zero(0.5);
  std::uniform_int_distribution<int> halves(1, 4);
  return zero(rng) ? Q(0) : fraction(halves(rng), 2);
}

}  // namespace

Mdp random_rational_mdp(std::mt19937& rng, uint32_t n, const Shape& shape) {
  std::uniform_int_distribution<uint32_t> nchoices(1, shape.max_choices);
  Mdp m;
  m.choices.resize(n);
  m.state_reward.resize(n);
  for (uint32_t s = 0; s < n; ++s) {
    m.state_reward[s] = random_reward(rng);
    if (s + shape.absorbing >= n) {
      m.choices[s].push_back({Dist{{s, Q(1)}}, random_reward(rng)});
      continue;
    }
    uint32_t c = nchoices(rng);
    for (uint32_t j = 0; j < c; ++j) {
      Dist d = random_dist(rng, s, n, shape.progress);
      m.choices[s].push_back({std::move(d), random_reward(rng)});
    }
  }
  return m;
}

double nearest(const Q& q) { return q.get_num().get_d() / q.get_den().get_d(); }

model::Model to_model(const Mdp& m, model::ModelType type) {
  uint32_t n = m.num_states();
  std::vector<std::vector<Row>> states(n);
  for (uint32_t s = 0; s < n; ++s)
    for (const Choice& c : m.choices[s]) {
      Row row;
      for (const auto& [t, p] : c.dist) row.push_back({t, nearest(p)});
      states[s].push_back(std::move(row));
    }
  model::Model out;
  if (type == model::ModelType::Dtmc) {
    std::vector<Row> rows;
    for (auto& cs : states) {
      if (cs.size() != 1) throw std::logic_error("to_model: a DTMC state needs one choice");
      rows.push_back(std::move(cs[0]));
    }
    out = make_dtmc(rows);
  } else {
    out = make_mdp(states);
  }
  model::RewardStructure r{"r", std::vector<double>(n), {}};
  for (uint32_t s = 0; s < n; ++s) {
    r.state[s] = nearest(m.state_reward[s]);
    for (const Choice& c : m.choices[s]) r.choice.push_back(nearest(c.reward));
  }
  out.rewards.push_back(std::move(r));
  return out;
}

}  // namespace recur::test::exact
