// interval_block on slowly mixing random walks (gambler's ruin), whose values are known in
// closed form: the bounds must contain them and be within the requested precision, for
// probabilities (upper bound 1 given) and expected steps (upper bound guessed and verified).
#include "recur/solve/block_iteration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "recur/model/model.h"

namespace recur::solve {
namespace {

// States 0..n; 0 and n absorbing, from 0 < i < n a fair step left or right and, with `lazy`,
// a second choice that stays with probability 1/2 and otherwise steps.
model::Model walk(uint32_t n, bool lazy) {
  model::ModelBuilder b(lazy ? model::ModelType::Mdp : model::ModelType::Dtmc);
  for (uint32_t i = 0; i <= n; ++i) {
    b.begin_state();
    b.begin_choice();
    if (i == 0 || i == n) {
      b.add(i, 1.0);
      continue;
    }
    b.add(i - 1, 0.5);
    b.add(i + 1, 0.5);
    if (lazy) {
      b.begin_choice();
      b.add(i - 1, 0.25);
      b.add(i, 0.5);
      b.add(i + 1, 0.25);
    }
  }
  return b.finish({n / 2});
}

Equations interior(const model::Model& m, uint32_t n, Direction dir) {
  Equations eq;
  eq.matrix = &m.matrix;
  for (uint32_t i = 1; i < n; ++i) eq.unknown.push_back(i);
  eq.dir = dir;
  return eq;
}

TEST(IntervalBlock, RuinProbabilityEnclosed) {
  const uint32_t n = 80;
  for (bool lazy : {false, true})
    for (Direction dir : {Direction::Min, Direction::Max}) {
      model::Model m = walk(n, lazy);
      Equations eq = interior(m, n, dir);
      std::vector<double> lo(n + 1, 0.0), hi(n + 1, 0.0);
      lo[n] = hi[n] = 1.0;  // reaching n is the target
      SolveOptions opts;
      opts.epsilon = 1e-8;
      SolveStats stats;
      ASSERT_EQ(interval_block(eq, lo, hi, 1.0, opts, stats), BlockOutcome::Precise);
      for (uint32_t i = 1; i < n; ++i) {
        double exact = static_cast<double>(i) / n;
        EXPECT_LE(lo[i], exact) << i;
        EXPECT_GE(hi[i], exact) << i;
        EXPECT_LE(hi[i] - lo[i], 2 * opts.epsilon * exact) << i;
      }
    }
}

TEST(IntervalBlock, ExpectedStepsGuessedAndEnclosed) {
  const uint32_t n = 60;
  for (bool lazy : {false, true})
    for (Direction dir : {Direction::Min, Direction::Max}) {
      model::Model m = walk(n, lazy);
      Equations eq = interior(m, n, dir);
      std::vector<double> reward(n + 1, 1.0);
      reward[0] = reward[n] = 0;
      eq.state_reward = &reward;
      std::vector<double> lo(n + 1, 0.0), hi(n + 1, 0.0);
      SolveOptions opts;
      opts.epsilon = 1e-7;
      SolveStats stats;
      ASSERT_EQ(interval_block(eq, lo, hi, std::nullopt, opts, stats), BlockOutcome::Precise);
      // i (n - i) steps of the fair walk; the lazy choice doubles them (Max takes it).
      double factor = lazy && dir == Direction::Max ? 2.0 : 1.0;
      for (uint32_t i = 1; i < n; ++i) {
        double exact = factor * i * (n - i);
        EXPECT_LE(lo[i], exact * (1 + 1e-13)) << i;
        EXPECT_GE(hi[i], exact * (1 - 1e-13)) << i;
        EXPECT_LE(hi[i] - lo[i], 2 * opts.epsilon * exact) << i;
      }
    }
}

TEST(IntervalBlock, BudgetExhaustedFails) {
  const uint32_t n = 200;
  model::Model m = walk(n, false);
  Equations eq = interior(m, n, Direction::Max);
  std::vector<double> lo(n + 1, 0.0), hi(n + 1, 0.0);
  lo[n] = hi[n] = 1.0;
  SolveOptions opts;
  opts.epsilon = 1e-10;
  opts.max_iterations = 5;
  SolveStats stats;
  EXPECT_EQ(interval_block(eq, lo, hi, 1.0, opts, stats), BlockOutcome::Failed);
}

}  // namespace
}  // namespace recur::solve
