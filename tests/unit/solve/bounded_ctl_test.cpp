#include "recur/solve/bounded_ctl.h"

#include <gtest/gtest.h>

#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

using test::bits;

// 0: a -> 0 | b -> 1/2 goal(1), 1/2 fail(2).  3: a -> 0 | b -> 3.  1, 2 absorbing.
model::Model choice_mdp() {
  return test::make_mdp({
      {{{0, 1}}, {{1, 0.5}, {2, 0.5}}},
      {{{1, 1}}},
      {{{2, 1}}},
      {{{0, 1}}, {{3, 1}}},
  });
}

TEST(BoundedCtl, ExistsWithUpperBounds) {
  auto m = choice_mdp();
  Bitset all(4, true), goal = bits(4, {1});
  EXPECT_EQ(exists_bounded_until(m, all, goal, 0, 0), bits(4, {1}));
  EXPECT_EQ(exists_bounded_until(m, all, goal, 0, 1), bits(4, {0, 1}));     // 0 takes b
  EXPECT_EQ(exists_bounded_until(m, all, goal, 0, 2), bits(4, {0, 1, 3}));  // 3: a, then b
  EXPECT_EQ(exists_bounded_until(m, all, goal, 0, 100), bits(4, {0, 1, 3}));
}

TEST(BoundedCtl, LowerBoundsNeedPhi1BeforeThem) {
  auto m = choice_mdp();
  Bitset all(4, true), goal = bits(4, {1}), phi1 = bits(4, {0, 3});
  EXPECT_EQ(exists_bounded_until(m, all, goal, 1, 1), bits(4, {0, 1}));  // at goal at step 1
  EXPECT_EQ(exists_bounded_until(m, all, goal, 2, 2), bits(4, {0, 1, 3}));
  EXPECT_EQ(exists_bounded_until(m, phi1, goal, 1, 1), bits(4, {0}));  // 1 is not in phi1
  EXPECT_EQ(exists_bounded_until(m, phi1, goal, 1, kUnbounded), bits(4, {0, 3}));
}

TEST(BoundedCtl, ForallCoversEveryChoiceAndSuccessor) {
  auto m = choice_mdp();
  Bitset all(4, true), goal = bits(4, {1});
  EXPECT_EQ(forall_bounded_until(m, all, goal, 0, 5), bits(4, {1}));  // 0 may loop on a
  EXPECT_EQ(forall_bounded_until(m, all, bits(4, {1, 2}), 0, 1), bits(4, {1, 2}));
  // A DTMC: 0 -> 0 or 1 (1/2 each), 1 absorbing. A[0 U[1,1] {0,1}] holds in 0 only.
  auto d = test::make_dtmc({{{0, 0.5}, {1, 0.5}}, {{1, 1}}});
  EXPECT_EQ(forall_bounded_until(d, bits(2, {0}), Bitset(2, true), 1, 1), bits(2, {0}));
  EXPECT_EQ(forall_bounded_until(d, Bitset(2, true), bits(2, {1}), 0, 3), bits(2, {1}));
  EXPECT_EQ(forall_bounded_until(d, Bitset(2, true), bits(2, {1}), 2, kUnbounded), bits(2, {1}));
}

}  // namespace
}  // namespace recur::solve
