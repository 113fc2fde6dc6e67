// Random cross-checks: value iteration against an exact dense linear solve (Gaussian
// elimination with partial pivoting) on small random DTMCs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "recur/solve/graph.h"
#include "recur/solve/reach.h"
#include "recur/solve/reward.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

// Solves A x = b in place (A is n x n row-major).
std::vector<double> gauss(std::vector<double> a, std::vector<double> b) {
  size_t n = b.size();
  for (size_t c = 0; c < n; ++c) {
    size_t piv = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::fabs(a[r * n + c]) > std::fabs(a[piv * n + c])) piv = r;
    for (size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
    std::swap(b[c], b[piv]);
    for (size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      double f = a[r * n + c] / a[c * n + c];
      if (f == 0) continue;
      for (size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (size_t i = 0; i < n; ++i) b[i] /= a[i * n + i];
  return b;
}

model::Model random_dtmc(std::mt19937& rng, uint32_t n) {
  std::uniform_int_distribution<uint32_t> state(0, n - 1), fan(1, 3);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::vector<test::Row> rows(n);
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t k = fan(rng);
    double total = 0;
    for (uint32_t i = 0; i < k; ++i) {
      double w = weight(rng);
      rows[s].push_back({state(rng), w});
      total += w;
    }
    for (auto& e : rows[s]) e.second /= total;
  }
  return test::make_dtmc(rows);
}

TEST(Random, DtmcUntilMatchesLinearSolve) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 60; ++round) {
    uint32_t n = 4 + round % 9;
    auto m = random_dtmc(rng, n);
    Bitset target(n), phi1(n, true);
    target.set(n - 1);
    if (round % 3 == 0) phi1.reset(0);
    SolveOptions opts;
    opts.epsilon = 1e-12;
    Solution s = until(m, phi1, target, Direction::Max, opts);
    ASSERT_TRUE(s.stats.converged);
    // Exact: x = 0 on prob0, 1 on target, x = P x elsewhere.
    Bitset no = prob0(m, phi1, target, Direction::Max);
    std::vector<double> a(size_t{n} * n, 0.0), b(n, 0.0);
    for (uint32_t i = 0; i < n; ++i) {
      a[i * n + i] = 1;
      if (target.test(i)) {
        b[i] = 1;
        continue;
      }
      if (no.test(i)) continue;
      uint32_t r = m.matrix.first_row(i);
      auto cols = m.matrix.row_cols(r);
      auto vals = m.matrix.row_vals(r);
      for (size_t e = 0; e < cols.size(); ++e) a[i * n + cols[e]] -= vals[e];
    }
    std::vector<double> exact = gauss(a, b);
    for (uint32_t i = 0; i < n; ++i)
      EXPECT_NEAR(s.values[i], exact[i], 1e-8) << "round " << round << " state " << i;
    // Interval iteration brackets the exact value too.
    opts.sound = true;
    opts.epsilon = 1e-7;
    opts.relative = false;
    Solution ii = until(m, phi1, target, Direction::Max, opts);
    for (uint32_t i = 0; i < n; ++i)
      EXPECT_NEAR(ii.values[i], exact[i], 1e-7 + 1e-12) << "round " << round << " state " << i;
  }
}

TEST(Random, DtmcRewardMatchesLinearSolve) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> rew(0.0, 5.0);
  for (int round = 0; round < 60; ++round) {
    uint32_t n = 4 + round % 9;
    auto m = random_dtmc(rng, n);
    Bitset target(n);
    target.set(n - 1);
    model::RewardStructure r{"r", std::vector<double>(n), std::vector<double>(n)};
    for (uint32_t i = 0; i < n; ++i) {
      r.state[i] = rew(rng);
      r.choice[i] = round % 2 ? rew(rng) : 0.0;
    }
    SolveOptions opts;
    opts.epsilon = 1e-12;
    Solution s = reach_reward(m, r, target, Direction::Min, opts);
    Bitset fin = prob1(m, Bitset(n, true), target, Direction::Min);
    std::vector<double> a(size_t{n} * n, 0.0), b(n, 0.0);
    for (uint32_t i = 0; i < n; ++i) {
      a[i * n + i] = 1;
      if (target.test(i) || !fin.test(i)) continue;
      b[i] = r.state[i] + r.choice[i];
      uint32_t row = m.matrix.first_row(i);
      auto cols = m.matrix.row_cols(row);
      auto vals = m.matrix.row_vals(row);
      for (size_t e = 0; e < cols.size(); ++e) a[i * n + cols[e]] -= vals[e];
    }
    std::vector<double> exact = gauss(a, b);
    for (uint32_t i = 0; i < n; ++i) {
      if (!fin.test(i)) {
        EXPECT_EQ(s.values[i], kInfinity);
        continue;
      }
      EXPECT_NEAR(s.values[i], exact[i], 1e-7 * std::max(1.0, exact[i]))
          << "round " << round << " state " << i;
    }
    opts.sound = true;
    opts.epsilon = 1e-8;
    Solution ii = reach_reward(m, r, target, Direction::Min, opts);
    for (uint32_t i = 0; i < n; ++i)
      if (fin.test(i)) {
        EXPECT_TRUE(ii.stats.converged);
        EXPECT_NEAR(ii.values[i], exact[i], 1.01e-8 * std::max(1e-3, exact[i]))
            << "sound, round " << round << " state " << i;
      }
  }
}

TEST(Random, MdpIntervalIterationEnclosesTightValueIteration) {
  std::mt19937 rng(99);
  for (int round = 0; round < 100; ++round) {
    uint32_t n = 3 + round % 10;
    auto m = test::random_mdp(rng, n);
    Bitset goal(n), all(n, true);
    goal.set(n - 1);
    for (Direction dir : {Direction::Max, Direction::Min}) {
      SolveOptions tight;
      tight.epsilon = 1e-13;
      SolveOptions sound;
      sound.sound = true;
      sound.epsilon = 1e-6;
      Solution p = until(m, all, goal, dir, tight);
      Solution ps = until(m, all, goal, dir, sound);
      EXPECT_TRUE(ps.stats.converged) << "round " << round;
      Solution r = reach_reward(m, m.rewards[0], goal, dir, tight);
      Solution rs = reach_reward(m, m.rewards[0], goal, dir, sound);
      EXPECT_TRUE(rs.stats.converged)
          << "round " << round << (dir == Direction::Max ? " max" : " min") << ", "
          << rs.stats.iterations << " iterations, residual " << rs.stats.residual;
      for (uint32_t s = 0; s < n; ++s) {
        EXPECT_NEAR(ps.values[s], p.values[s], 1.0001e-6 * p.values[s] + 1e-12)
            << "P round " << round << " state " << s;
        if (std::isinf(r.values[s])) {
          EXPECT_EQ(rs.values[s], r.values[s]);
        } else {
          EXPECT_NEAR(rs.values[s], r.values[s], 1.0001e-6 * r.values[s] + 1e-12)
              << "R round " << round << " state " << s;
        }
      }
    }
  }
}

}  // namespace
}  // namespace recur::solve
