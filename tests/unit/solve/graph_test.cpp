#include "recur/solve/graph.h"

#include <gtest/gtest.h>

#include "recur/solve/scc.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

using test::bits;
using test::make_mdp;

// 0: a -> 0 (stay) | b -> 1/2 goal(1), 1/2 fail(2).  3: a -> 0 | b -> 3.  1, 2 absorbing.
model::Model choice_mdp() {
  return make_mdp({
      {{{0, 1}}, {{1, 0.5}, {2, 0.5}}},
      {{{1, 1}}},
      {{{2, 1}}},
      {{{0, 1}}, {{3, 1}}},
  });
}

TEST(Graph, Prob0Prob1) {
  auto m = choice_mdp();
  Bitset all(4, true), goal = bits(4, {1});
  EXPECT_EQ(prob0(m, all, goal, Direction::Max), bits(4, {2}));
  EXPECT_EQ(prob0(m, all, goal, Direction::Min), bits(4, {0, 2, 3}));
  EXPECT_EQ(prob1(m, all, goal, Direction::Max), bits(4, {1}));
  EXPECT_EQ(prob1(m, all, goal, Direction::Min), bits(4, {1}));
  Bitset not_fail = ~bits(4, {2});
  // Reach {1, 2} for sure from 0 via b (max), but 3 can loop (min).
  Bitset sink = bits(4, {1, 2});
  EXPECT_EQ(prob1(m, all, sink, Direction::Max), Bitset(4, true));
  EXPECT_EQ(prob1(m, all, sink, Direction::Min), bits(4, {1, 2}));
  // Until with a constraint: through state 0 only.
  EXPECT_EQ(prob0(m, bits(4, {0}), goal, Direction::Max), bits(4, {2, 3}));
  (void)not_fail;
}

TEST(Graph, Prob1EChoicesMakeProgress) {
  // 0: a -> 0 | b -> 1; 1: a -> 0 | b -> 2 (goal). Both a's form an end component.
  auto m = make_mdp({{{{0, 1}}, {{1, 1}}}, {{{0, 1}}, {{2, 1}}}, {{{2, 1}}}});
  std::vector<int32_t> choices(3, -1);
  Bitset all(3, true);
  EXPECT_EQ(prob1e(m, all, bits(3, {2}), &choices), all);
  EXPECT_EQ(choices[0], 1);
  EXPECT_EQ(choices[1], 1);
}

TEST(Graph, Prob0EChoicesAvoid) {
  auto m = choice_mdp();
  std::vector<int32_t> choices(4, -1);
  Bitset r = prob0e(m, Bitset(4, true), bits(4, {1}), &choices);
  EXPECT_TRUE(r.test(0));
  EXPECT_EQ(choices[0], 0);  // staying keeps the probability 0
}

TEST(Graph, Ctl) {
  auto m = choice_mdp();
  Bitset all(4, true), goal = bits(4, {1});
  EXPECT_EQ(exists_until(m, all, goal), bits(4, {0, 1, 3}));
  EXPECT_EQ(forall_until(m, all, goal), bits(4, {1}));
  EXPECT_EQ(forall_until(m, all, bits(4, {1, 2})), bits(4, {1, 2}));
  EXPECT_EQ(exists_globally(m, bits(4, {0, 3})), bits(4, {0, 3}));
  EXPECT_EQ(exists_globally(m, bits(4, {3})), bits(4, {3}));
  EXPECT_EQ(exists_next(m, goal), bits(4, {0, 1}));
  EXPECT_EQ(forall_next(m, bits(4, {0, 3})), bits(4, {3}));
  EXPECT_EQ(reachable(m, bits(4, {3})), Bitset(4, true));
  EXPECT_EQ(reachable(m, bits(4, {0})), bits(4, {0, 1, 2}));
}

TEST(Scc, TarjanBottomAndMecs) {
  auto m = choice_mdp();
  auto bsccs = bottom_sccs(m.matrix);
  ASSERT_EQ(bsccs.size(), 2u);
  EXPECT_EQ(bsccs[0], std::vector<uint32_t>{1});
  EXPECT_EQ(bsccs[1], std::vector<uint32_t>{2});
  Bitset internal;
  Components mecs = maximal_end_components(m.matrix, Bitset(4, true), nullptr, &internal);
  EXPECT_EQ(mecs.count, 4u);  // {0}, {1}, {2}, {3}: each has a self-loop
  Components two = maximal_end_components(m.matrix, bits(4, {0, 3}), nullptr, &internal);
  EXPECT_EQ(two.count, 2u);
  EXPECT_NE(two.of[0], two.of[3]);
  EXPECT_FALSE(internal.test(1));  // 0's choice b leaves
}

TEST(Scc, LongChainDoesNotRecurse) {
  // A 200000-state cycle: recursion would overflow the stack.
  model::ModelBuilder b(model::ModelType::Dtmc);
  const uint32_t n = 200000;
  for (uint32_t s = 0; s < n; ++s) {
    b.begin_state();
    b.begin_choice();
    b.add((s + 1) % n, 1.0);
  }
  auto m = b.finish({0});
  Components c = strongly_connected(m.matrix, Bitset(n, true));
  EXPECT_EQ(c.count, 1u);
  EXPECT_EQ(bottom_sccs(m.matrix).size(), 1u);
}

}  // namespace
}  // namespace recur::solve
