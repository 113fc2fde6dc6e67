// interval_update on small hand-solved rows: the bounds must contain the exact value (known
// in closed form), be tight where the state is well conditioned and wide where a self-loop
// makes it ill-conditioned, and the update must refuse rows it cannot bound.
#include "recur/solve/interval_update.h"

#include <gtest/gtest.h>

#include "recur/model/model.h"

namespace recur::solve {
namespace {

// State 0: with probability `loop` back to itself, else to 1 (value 1) or 2 (value 0) in the
// ratio 1 : 2. Its value is 1/3 whatever the loop; rewards: `reward` per visit.
model::Model looping(double loop) {
  model::ModelBuilder b(model::ModelType::Dtmc);
  b.begin_state();
  b.begin_choice();
  b.add(0, loop);
  b.add(1, (1 - loop) / 3);
  b.add(2, 2 * (1 - loop) / 3);
  for (int s = 1; s <= 2; ++s) {
    b.begin_state();
    b.begin_choice();
    b.add(static_cast<uint32_t>(s), 1.0);
  }
  return b.finish({0});
}

Equations state0(const model::Model& m) {
  Equations eq;
  eq.matrix = &m.matrix;
  eq.unknown = {0};
  return eq;
}

TEST(IntervalUpdate, EnclosesTheValueTightlyWhenWellConditioned) {
  for (double loop : {0.0, 0.25, 0.5}) {
    model::Model m = looping(loop);
    Equations eq = state0(m);
    std::vector<double> x{0, 1, 0}, lo = x, hi = x;
    ASSERT_TRUE(interval_update(eq, 0, x, lo, hi)) << loop;
    EXPECT_LE(lo[0], 1.0 / 3) << loop;
    EXPECT_GE(hi[0], 1.0 / 3) << loop;
    EXPECT_LE(lo[0], x[0]);
    EXPECT_GE(hi[0], x[0]);
    EXPECT_LT(hi[0] - lo[0], 1e-11) << loop;
    EXPECT_NEAR(x[0], 1.0 / 3, 1e-15) << loop;
  }
}

TEST(IntervalUpdate, SuccessorBoundsAndRewardsCarryOver) {
  model::Model m = looping(0.5);
  Equations eq = state0(m);
  std::vector<double> reward{2, 0, 0};
  eq.state_reward = &reward;
  // Successor 1 known only within [0.9, 1.1]: 2 / (1/2) + (1/3) [0.9, 1.1] encloses the value.
  std::vector<double> x{0, 1, 0}, lo{0, 0.9, 0}, hi{0, 1.1, 0};
  ASSERT_TRUE(interval_update(eq, 0, x, lo, hi));
  EXPECT_LE(lo[0], 4 + 0.9 / 3);
  EXPECT_GE(lo[0], 4 + 0.9 / 3 - 1e-9);
  EXPECT_GE(hi[0], 4 + 1.1 / 3);
  EXPECT_LE(hi[0], 4 + 1.1 / 3 + 1e-9);
}

TEST(IntervalUpdate, IllConditionedLoopGivesAWideInterval) {
  // 1 - loop = 1e-13: the rounded probabilities leave the value of the rounded model far from
  // the intended 1/3 in relative terms, and the slack must show it.
  model::Model m = looping(1 - 1e-13);
  Equations eq = state0(m);
  std::vector<double> x{0, 1, 0}, lo = x, hi = x;
  ASSERT_TRUE(interval_update(eq, 0, x, lo, hi));
  EXPECT_GT(hi[0] - lo[0], 0.1);
}

TEST(IntervalUpdate, RefusesPureLoopsAndNegativeBounds) {
  model::Model m = looping(1.0);
  Equations eq = state0(m);
  std::vector<double> x{0, 1, 0}, lo = x, hi = x;
  EXPECT_FALSE(interval_update(eq, 0, x, lo, hi));
  EXPECT_EQ(x[0], 0.0);  // nothing written

  model::Model m2 = looping(0.5);
  Equations eq2 = state0(m2);
  std::vector<double> x2{0, 1, 0}, lo2{0, -1, 0}, hi2{0, 1, 0};
  EXPECT_FALSE(interval_update(eq2, 0, x2, lo2, hi2));
}

}  // namespace
}  // namespace recur::solve
