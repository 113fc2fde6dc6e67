// Random cross-checks of the graph precomputations (graph.h) against their definitions as
// naive fixed points, on small random MDPs and DTMCs: with states without choices (the
// backward graph then keeps an owner table), with enough rows that the owner ranks span
// several words, and with several prob1E rounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "recur/solve/graph.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

struct Random {
  model::Model m;
  Bitset phi1, phi2;
};

Random random_mdp(std::mt19937& rng, uint32_t n, bool dtmc, bool deadlocks) {
  std::uniform_int_distribution<uint32_t> state(0, n - 1), fan(1, 3), choices(1, 3);
  std::uniform_real_distribution<double> coin(0, 1);
  std::vector<std::vector<test::Row>> states(n);
  std::vector<test::Row> rows(n);
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t k = deadlocks && coin(rng) < 0.1 ? 0 : choices(rng);
    for (uint32_t c = 0; c < k; ++c) {
      test::Row row;
      uint32_t f = fan(rng);
      // Mostly local successors, so that prob1E needs several rounds.
      for (uint32_t i = 0; i < f; ++i)
        row.push_back({coin(rng) < 0.7 ? (s + 1 + state(rng) % 5) % n : state(rng), 1.0 / f});
      states[s].push_back(row);
    }
    if (dtmc) rows[s] = states[s].empty() ? test::Row{{s, 1.0}} : states[s][0];
  }
  Random r{dtmc ? test::make_dtmc(rows) : test::make_mdp(states), Bitset(n), Bitset(n)};
  for (uint32_t s = 0; s < n; ++s) {
    if (coin(rng) < 0.85) r.phi1.set(s);
    if (coin(rng) < 0.08) r.phi2.set(s);
  }
  return r;
}

const model::SparseMatrix& mx(const Random& r) { return r.m.matrix; }

bool row_hits(const Random& r, uint32_t row, const Bitset& set) {
  for (uint32_t t : mx(r).row_cols(row))
    if (set.test(t)) return true;
  return false;
}

bool row_inside(const Random& r, uint32_t row, const Bitset& set) {
  for (uint32_t t : mx(r).row_cols(row))
    if (!set.test(t)) return false;
  return true;
}

// Least fixed point of R = phi2 | (phi1 & step(R)).
template <class Step>
Bitset least(const Random& r, Step step) {
  Bitset x = r.phi2;
  for (bool grew = true; grew;) {
    grew = false;
    for (uint32_t s = 0; s < x.size(); ++s)
      if (!x.test(s) && r.phi1.test(s) && step(s, x)) {
        x.set(s);
        grew = true;
      }
  }
  return x;
}

Bitset ref_prob0a(const Random& r) {
  return ~least(r, [&](uint32_t s, const Bitset& x) {
    for (uint32_t row = mx(r).first_row(s); row < mx(r).end_row(s); ++row)
      if (row_hits(r, row, x)) return true;
    return false;
  });
}

Bitset ref_prob0e(const Random& r) {
  return ~least(r, [&](uint32_t s, const Bitset& x) {
    if (mx(r).num_choices(s) == 0) return false;
    for (uint32_t row = mx(r).first_row(s); row < mx(r).end_row(s); ++row)
      if (!row_hits(r, row, x)) return false;
    return true;
  });
}

// nu U. mu R. phi2 | (phi1 & Q a: post(a) in U and post(a) meets R), Q = exists or forall.
Bitset ref_prob1(const Random& r, bool exists) {
  Bitset u(r.m.num_states(), true);
  while (true) {
    Bitset v = least(r, [&](uint32_t s, const Bitset& x) {
      if (!u.test(s) || mx(r).num_choices(s) == 0) return false;
      for (uint32_t row = mx(r).first_row(s); row < mx(r).end_row(s); ++row) {
        bool ok = row_inside(r, row, u) && row_hits(r, row, x);
        if (exists && ok) return true;
        if (!exists && !ok) return false;
      }
      return !exists;
    });
    v &= u;
    if (v == u) return u;
    u = v;
  }
}

TEST(GraphRandom, PredecessorsListEveryEntryAndItsOwner) {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    Random r =
        random_mdp(rng, 20 + 13 * static_cast<uint32_t>(round), round % 4 == 0, round % 3 == 0);
    const auto& m = mx(r);
    Predecessors pre = predecessors(m);
    uint64_t listed = 0;
    for (uint32_t t = 0; t < m.num_states(); ++t)
      for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
        uint32_t row = pre.row[e];
        auto cols = m.row_cols(row);
        EXPECT_NE(std::find(cols.begin(), cols.end(), t), cols.end());
        ++listed;
      }
    EXPECT_EQ(listed, m.num_entries());
    for (uint32_t s = 0; s < m.num_states(); ++s)
      for (uint32_t row = m.first_row(s); row < m.end_row(s); ++row) EXPECT_EQ(pre.owner(row), s);
  }
}

TEST(GraphRandom, PrecomputationsMatchTheirFixedPoints) {
  std::mt19937 rng(2024);
  for (int round = 0; round < 300; ++round) {
    uint32_t n = 5 + static_cast<uint32_t>(round) % 150;
    Random r = random_mdp(rng, n, round % 5 == 0, round % 2 == 0);
    Predecessors pre = predecessors(mx(r));
    EXPECT_EQ(prob0a(r.m, r.phi1, r.phi2, &pre), ref_prob0a(r)) << "round " << round;
    EXPECT_EQ(backward_reachable(r.m, r.phi1, r.phi2), ~ref_prob0a(r)) << "round " << round;
    EXPECT_EQ(prob0e(r.m, r.phi1, r.phi2, nullptr, &pre), ref_prob0e(r)) << "round " << round;
    EXPECT_EQ(prob1a(r.m, r.phi1, r.phi2, &pre), ref_prob1(r, false)) << "round " << round;
    Bitset can_reach = ~prob0a(r.m, r.phi1, r.phi2, &pre);
    Bitset want = ref_prob1(r, true);
    EXPECT_EQ(prob1e(r.m, r.phi1, r.phi2, nullptr, &pre, &can_reach), want) << "round " << round;
    // With choices: they stay in the set and every state of it reaches phi2 by them.
    std::vector<int32_t> choices(n, -1);
    Bitset yes = prob1e(r.m, r.phi1, r.phi2, &choices);
    ASSERT_EQ(yes, want) << "round " << round;
    Bitset reach = r.phi2;
    for (bool grew = true; grew;) {
      grew = false;
      for (uint32_t s = yes.first(); s < n; s = yes.next(s + 1)) {
        if (reach.test(s)) continue;
        ASSERT_GE(choices[s], 0) << "round " << round << " state " << s;
        uint32_t row = mx(r).first_row(s) + static_cast<uint32_t>(choices[s]);
        ASSERT_TRUE(row_inside(r, row, yes)) << "round " << round << " state " << s;
        if (row_hits(r, row, reach)) {
          reach.set(s);
          grew = true;
        }
      }
    }
    EXPECT_TRUE(yes.subset_of(reach)) << "round " << round;
  }
}

}  // namespace
}  // namespace recur::solve
