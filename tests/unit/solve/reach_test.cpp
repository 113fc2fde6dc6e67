#include "recur/solve/reach.h"

#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "support/recur_test.h"
#include "unit/solve/test_models.h"

namespace recur::solve {
namespace {

using test::bits;
using test::make_dtmc;
using test::make_mdp;
using test::value_of;

constexpr double kTol = 1e-5;

TEST(Until, KnuthYaoDie) {
  auto m = test::knuth_yao_die();
  Bitset all(13, true);
  for (uint32_t d = 7; d <= 12; ++d) {
    Solution s = until(m, all, bits(13, {d}), Direction::Max, {});
    EXPECT_NEAR(s.values[0], value_of("1/6"), kTol) << "outcome " << d - 6;
    EXPECT_TRUE(s.stats.converged);
    EXPECT_GT(s.stats.iterations, 1u);  // cyclic: value iteration
  }
  Solution two = until(m, all, bits(13, {8, 9}), Direction::Min, {});
  EXPECT_NEAR(two.values[0], value_of("1/3"), kTol);
  EXPECT_NEAR(two.values[1], value_of("2/3"), kTol);
}

TEST(Until, SoundEnclosesExact) {
  auto m = test::knuth_yao_die();
  SolveOptions opts;
  opts.sound = true;
  opts.epsilon = 1e-8;
  opts.relative = false;
  Solution s = until(m, Bitset(13, true), bits(13, {7}), Direction::Max, opts);
  EXPECT_TRUE(s.stats.converged);
  EXPECT_NEAR(s.values[0], 1.0 / 6, 1e-8);
  EXPECT_NEAR(s.values[3], 2.0 / 3, 1e-8);
  EXPECT_LE(s.stats.residual, 1e-8);
}

TEST(Until, NonConvergenceIsFlagged) {
  auto m = test::knuth_yao_die();
  SolveOptions opts;
  opts.sound = false;  // plain value iteration; the sound default solves the die directly
  opts.max_iterations = 3;
  Solution s = until(m, Bitset(13, true), bits(13, {7}), Direction::Max, opts);
  EXPECT_FALSE(s.stats.converged);
  EXPECT_EQ(s.stats.iterations, 3u);
  EXPECT_GT(s.stats.residual, opts.epsilon);
}

TEST(Until, AcyclicOnePass) {
  // A tree with a self-loop at 1: 0 -> 1 (1/4), 2 (3/4); 1 -> 1 (1/2), 3 (1/2); 2 -> 3 (1/3), 4.
  auto m = make_dtmc({{{1, 0.25}, {2, 0.75}}, {{1, 0.5}, {3, 0.5}}, {{3, 1.0 / 3}, {4, 2.0 / 3}},
                      {{3, 1}}, {{4, 1}}});
  Solution s = until(m, Bitset(5, true), bits(5, {3}), Direction::Max, {});
  EXPECT_EQ(s.stats.iterations, 1u);
  EXPECT_TRUE(s.stats.converged);
  EXPECT_DOUBLE_EQ(s.values[0], 0.25 * 1 + 0.75 / 3);
  EXPECT_DOUBLE_EQ(s.values[2], 1.0 / 3);
}

TEST(Until, AcyclicMdpOnePass) {
  // 0: a -> 1 | b -> 2; 1 -> goal 0.3 / fail; 2 -> goal 0.6 / fail.  goal 3, fail 4.
  auto m = make_mdp({{{{1, 1}}, {{2, 1}}}, {{{3, 0.3}, {4, 0.7}}}, {{{3, 0.6}, {4, 0.4}}},
                     {{{3, 1}}}, {{{4, 1}}}});
  SolveOptions opts;
  opts.produce_choices = true;
  Solution mx = until(m, Bitset(5, true), bits(5, {3}), Direction::Max, opts);
  Solution mn = until(m, Bitset(5, true), bits(5, {3}), Direction::Min, opts);
  EXPECT_EQ(mx.stats.iterations, 1u);
  EXPECT_DOUBLE_EQ(mx.values[0], 0.6);
  EXPECT_DOUBLE_EQ(mn.values[0], 0.3);
  EXPECT_EQ(mx.choices[0], 1);
  EXPECT_EQ(mn.choices[0], 0);
}

// The end component test (written first): in {0, 1}, "a" moves between the two states and
// keeps the value, so a plain argmax may choose it for ever and never reach the goal.
// 0: a -> 1 | b -> 2 (goal 1/2) / 3 (fail); 1: a -> 0 | b -> 2 (goal 1/4) / 3 (fail) 3/4
// Pmax = 1/2 everywhere in {0,1}; the strategy must leave by b at 0.
model::Model ec_mdp() {
  return make_mdp({
      {{{1, 1}}, {{2, 0.5}, {3, 0.5}}},
      {{{0, 1}}, {{2, 0.25}, {3, 0.75}}},
      {{{2, 1}}},
      {{{3, 1}}},
  });
}

TEST(Until, PmaxChoicesLeaveEndComponents) {
  auto m = ec_mdp();
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = until(m, Bitset(4, true), bits(4, {2}), Direction::Max, opts);
  EXPECT_NEAR(s.values[0], 0.5, kTol);
  EXPECT_NEAR(s.values[1], 0.5, kTol);
  ASSERT_EQ(s.choices.size(), 4u);
  EXPECT_EQ(s.choices[0], 1);  // b: the exit
  EXPECT_EQ(s.choices[1], 0);  // a: towards 0 (b would only give 1/4)
}

TEST(Until, PmaxOneNeedsAttractorChoices) {
  // 0: a -> 0 | b -> 1; 1: a -> 0 | b -> 2 (goal). Pmax = 1, "a" loops.
  auto m = make_mdp({{{{0, 1}}, {{1, 1}}}, {{{0, 1}}, {{2, 1}}}, {{{2, 1}}}});
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = until(m, Bitset(3, true), bits(3, {2}), Direction::Max, opts);
  EXPECT_EQ(s.values[0], 1.0);
  EXPECT_EQ(s.choices[0], 1);
  EXPECT_EQ(s.choices[1], 1);
}

TEST(Until, PminStaysInEndComponent) {
  auto m = ec_mdp();
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = until(m, Bitset(4, true), bits(4, {2}), Direction::Min, opts);
  EXPECT_EQ(s.values[0], 0.0);
  EXPECT_EQ(s.values[1], 0.0);
  EXPECT_EQ(s.choices[0], 0);
  EXPECT_EQ(s.choices[1], 0);
}

TEST(Until, SoundPmaxWithEndComponent) {
  auto m = ec_mdp();
  SolveOptions opts;
  opts.sound = true;
  opts.epsilon = 1e-9;
  opts.max_iterations = 1000;
  Solution s = until(m, Bitset(4, true), bits(4, {2}), Direction::Max, opts);
  EXPECT_TRUE(s.stats.converged);
  EXPECT_NEAR(s.values[0], 0.5, 1e-9);
  EXPECT_NEAR(s.values[1], 0.5, 1e-9);
}

TEST(Until, SoundPmaxCyclicEnclosure) {
  // 0: a -> 0 1/2, goal 1/4, fail 1/4 | b -> 1; 1: a -> 0 1/2, 1 1/4, goal 1/4
  // Pmax(1): all of 1's mass eventually... 1 -> 0 (1/2), 1 (1/4), goal (1/4).
  auto m = make_mdp({{{{0, 0.5}, {2, 0.25}, {3, 0.25}}, {{1, 1}}},
                     {{{0, 0.5}, {1, 0.25}, {2, 0.25}}},
                     {{{2, 1}}},
                     {{{3, 1}}}});
  // x0 = max(1/2 x0 + 1/4, x1) ; x1 = 1/2 x0 + 1/4 x1 + 1/4
  // With b at 0: x0 = x1, x1 = 3/4 x1 + 1/4 => 1. So Pmax = 1 (prob1E), both sure.
  SolveOptions opts;
  opts.sound = true;
  Solution s = until(m, Bitset(4, true), bits(4, {2}), Direction::Max, opts);
  EXPECT_EQ(s.values[0], 1.0);
  // Pmin: x0 = 1/2 x0 + 1/4 => 1/2, x1 = (1/2 * 1/2 + 1/4) / (3/4) = 2/3.
  Solution mn = until(m, Bitset(4, true), bits(4, {2}), Direction::Min, opts);
  EXPECT_NEAR(mn.values[0], 0.5, 1e-6);
  EXPECT_NEAR(mn.values[1], 2.0 / 3, 1e-6);
}

TEST(Until, GaussSeidelAgrees) {
  auto m = test::knuth_yao_die();
  SolveOptions opts;
  opts.gauss_seidel = true;
  opts.epsilon = 1e-10;
  Solution s = until(m, Bitset(13, true), bits(13, {12}), Direction::Max, opts);
  EXPECT_NEAR(s.values[0], 1.0 / 6, 1e-8);
}

TEST(Next, MinMax) {
  auto m = ec_mdp();
  Solution mx = next(m, bits(4, {2}), Direction::Max);
  Solution mn = next(m, bits(4, {2}), Direction::Min);
  EXPECT_DOUBLE_EQ(mx.values[0], 0.5);
  EXPECT_DOUBLE_EQ(mn.values[0], 0.0);
  EXPECT_DOUBLE_EQ(mx.values[1], 0.25);
  EXPECT_DOUBLE_EQ(mx.values[2], 1.0);
  EXPECT_EQ(mx.choices[0], 1);
}

// 0 -> 0 (1/2), 1 (1/2); 1 -> 2; 2 absorbing. Target {1} is visited exactly once, at step j
// with probability 2^-j (j >= 1).
model::Model visit_once() { return make_dtmc({{{0, 0.5}, {1, 0.5}}, {{2, 1}}, {{2, 1}}}); }

TEST(BoundedUntil, StepBounds) {
  auto m = visit_once();
  Bitset all(3, true), target = bits(3, {1});
  auto at = [&](uint32_t lo, uint32_t hi) {
    return bounded_until(m, all, target, lo, hi, Direction::Max, {}).values[0];
  };
  EXPECT_DOUBLE_EQ(at(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(at(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(at(0, 2), 0.75);
  EXPECT_DOUBLE_EQ(at(2, 3), value_of("3/8"));
  EXPECT_DOUBLE_EQ(at(3, 3), value_of("1/8"));
  EXPECT_NEAR(at(2, kUnbounded), 0.5, kTol);
  EXPECT_NEAR(at(0, kUnbounded), 1.0, kTol);
  // phi1 = {0}: before the target the walk is always in 0, so nothing changes.
  EXPECT_DOUBLE_EQ(bounded_until(m, bits(3, {0}), target, 2, 3, Direction::Max, {}).values[0],
                   value_of("3/8"));
  // Target {2} from 1 at steps >= 3 through anything: 1 (stays in 2 for ever).
  EXPECT_DOUBLE_EQ(bounded_until(m, all, bits(3, {2}), 3, 3, Direction::Max, {}).values[1], 1.0);
  EXPECT_THROW(bounded_until(m, all, target, 3, 2, Direction::Max, {}), Error);
}

TEST(BoundedUntil, MdpMinMax) {
  // 0: a -> goal 1/2, 0 1/2 | b -> 1; 1 -> goal. So Pmax(F<=1) = 1/2, Pmax(F<=2) = 1 (b).
  auto m = make_mdp({{{{2, 0.5}, {0, 0.5}}, {{1, 1}}}, {{{2, 1}}}, {{{2, 1}}}});
  Bitset all(3, true), goal = bits(3, {2});
  SolveOptions opts;
  opts.produce_choices = true;
  EXPECT_DOUBLE_EQ(bounded_until(m, all, goal, 0, 1, Direction::Max, opts).values[0], 0.5);
  Solution two = bounded_until(m, all, goal, 0, 2, Direction::Max, opts);
  EXPECT_DOUBLE_EQ(two.values[0], 1.0);
  EXPECT_EQ(two.choices[0], 1);
  EXPECT_DOUBLE_EQ(bounded_until(m, all, goal, 0, 1, Direction::Min, opts).values[0], 0.0);
  EXPECT_DOUBLE_EQ(bounded_until(m, all, goal, 0, 2, Direction::Min, opts).values[0], 0.5);
  // Exactly at step 2 (window [2,2]); goal is absorbing so it is "by step 2".
  EXPECT_DOUBLE_EQ(bounded_until(m, all, goal, 2, 2, Direction::Max, opts).values[0], 1.0);
  EXPECT_DOUBLE_EQ(bounded_until(m, all, goal, 2, 2, Direction::Min, opts).values[0], 0.5);
}

}  // namespace
}  // namespace recur::solve
