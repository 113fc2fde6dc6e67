#include "recur/solve/reward.h"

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

model::RewardStructure state_rewards(std::vector<double> r) { return {"", std::move(r), {}}; }
model::RewardStructure choice_rewards(std::vector<double> r) { return {"", {}, std::move(r)}; }

TEST(ReachReward, DieExpectedFlips) {
  auto m = test::knuth_yao_die();
  std::vector<double> flips(13, 0.0);
  for (int s = 0; s < 7; ++s) flips[s] = 1;
  Bitset done = bits(13, {7, 8, 9, 10, 11, 12});
  Solution s = reach_reward(m, state_rewards(flips), done, Direction::Min, {});
  EXPECT_NEAR(s.values[0], value_of("11/3"), 1e-5);
  EXPECT_EQ(s.values[7], 0.0);
  // The same as transition rewards (one row per state in a DTMC).
  Solution t = reach_reward(m, choice_rewards(flips), done, Direction::Max, {});
  EXPECT_NEAR(t.values[0], value_of("11/3"), 1e-5);
  // Target states collect nothing even when they carry a reward.
  std::vector<double> all_ones(13, 1.0);
  Solution u = reach_reward(m, state_rewards(all_ones), done, Direction::Max, {});
  EXPECT_NEAR(u.values[0], value_of("11/3"), 1e-5);
}

TEST(ReachReward, SoundEnclosesExact) {
  auto m = test::knuth_yao_die();
  std::vector<double> flips(13, 0.0);
  for (int s = 0; s < 7; ++s) flips[s] = 1;
  SolveOptions opts;
  opts.sound = true;
  opts.epsilon = 1e-9;
  Solution s = reach_reward(m, state_rewards(flips), bits(13, {7, 8, 9, 10, 11, 12}),
                            Direction::Min, opts);
  EXPECT_TRUE(s.stats.converged);
  EXPECT_NEAR(s.values[0], 11.0 / 3, 11.0 / 3 * 1e-9 * 1.01);
}

TEST(ReachReward, InfiniteWhenTargetMissed) {
  // 0 -> 1 (1/2), 2 (1/2); 1 target; 2 sink.
  auto m = make_dtmc({{{1, 0.5}, {2, 0.5}}, {{1, 1}}, {{2, 1}}});
  Solution s = reach_reward(m, state_rewards({1, 1, 1}), bits(3, {1}), Direction::Min, {});
  EXPECT_EQ(s.values[0], kInfinity);
  EXPECT_EQ(s.values[2], kInfinity);
  EXPECT_EQ(s.values[1], 0.0);
  // Zero reward does not help: probability < 1 still means infinity (PRISM).
  Solution z = reach_reward(m, state_rewards({0, 0, 0}), bits(3, {1}), Direction::Min, {});
  EXPECT_EQ(z.values[0], kInfinity);
}

TEST(ReachReward, RmaxInfiniteIfSomeStrategyMisses) {
  // 0: a -> 1 (target) reward 1 | b -> 0 reward 0.
  auto m = make_mdp({{{{1, 1}}, {{0, 1}}}, {{{1, 1}}}});
  auto rew = choice_rewards({1, 0, 0});
  EXPECT_EQ(reach_reward(m, rew, bits(2, {1}), Direction::Max, {}).values[0], kInfinity);
  EXPECT_EQ(reach_reward(m, rew, bits(2, {1}), Direction::Min, {}).values[0], 1.0);
}

// 0: a -> 1 (0) | b -> goal (10); 1: a -> 0 (0) | b -> goal (5); goal = 2.
// {0, 1} with "a" is a zero-reward end component: from 0 value iteration would stay at 0.
model::Model zero_ec_mdp() {
  return make_mdp({{{{1, 1}}, {{2, 1}}}, {{{0, 1}}, {{2, 1}}}, {{{2, 1}}}});
}

TEST(ReachReward, RminZeroRewardEndComponent) {
  auto m = zero_ec_mdp();
  auto rew = choice_rewards({0, 10, 0, 5, 0});
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = reach_reward(m, rew, bits(3, {2}), Direction::Min, opts);
  EXPECT_DOUBLE_EQ(s.values[0], 5.0);
  EXPECT_DOUBLE_EQ(s.values[1], 5.0);
  EXPECT_EQ(s.choices[0], 0);  // a: walk to 1
  EXPECT_EQ(s.choices[1], 1);  // b: leave with 5
  Solution mx = reach_reward(m, rew, bits(3, {2}), Direction::Max, {});
  EXPECT_EQ(mx.values[0], kInfinity);  // looping on a forever misses the goal
  opts.sound = true;
  Solution sound = reach_reward(m, rew, bits(3, {2}), Direction::Min, opts);
  EXPECT_NEAR(sound.values[0], 5.0, 1e-5);
}

TEST(ReachReward, RminAvoidsInfiniteChoices) {
  // 0: a -> 1 (1/2) target, 2 (1/2) sink, reward 0 | b -> 1 reward 3.
  auto m = make_mdp({{{{1, 0.5}, {2, 0.5}}, {{1, 1}}}, {{{1, 1}}}, {{{2, 1}}}});
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = reach_reward(m, choice_rewards({0, 3, 0, 0}), bits(3, {1}), Direction::Min, opts);
  EXPECT_DOUBLE_EQ(s.values[0], 3.0);
  EXPECT_EQ(s.choices[0], 1);
}

TEST(CumulativeReward, Steps) {
  auto m = test::knuth_yao_die();
  std::vector<double> flips(13, 0.0);
  for (int s = 0; s < 7; ++s) flips[s] = 1;
  auto rew = state_rewards(flips);
  EXPECT_DOUBLE_EQ(cumulative_reward(m, rew, 0, Direction::Max).values[0], 0.0);
  EXPECT_DOUBLE_EQ(cumulative_reward(m, rew, 1, Direction::Max).values[0], 1.0);
  EXPECT_DOUBLE_EQ(cumulative_reward(m, rew, 2, Direction::Max).values[0], 2.0);
  EXPECT_DOUBLE_EQ(cumulative_reward(m, rew, 3, Direction::Max).values[0], 3.0);
  // After 3 flips half the runs are done: step 4 is taken with probability 1/4 (3 or 6).
  EXPECT_DOUBLE_EQ(cumulative_reward(m, rew, 4, Direction::Max).values[0], 3.25);
  auto mdp = zero_ec_mdp();
  auto crew = choice_rewards({0, 10, 0, 5, 0});
  EXPECT_DOUBLE_EQ(cumulative_reward(mdp, crew, 1, Direction::Max).values[0], 10.0);
  EXPECT_DOUBLE_EQ(cumulative_reward(mdp, crew, 2, Direction::Max).values[0], 10.0);
  EXPECT_DOUBLE_EQ(cumulative_reward(mdp, crew, 2, Direction::Min).values[0], 0.0);
}

TEST(InstantaneousReward, Steps) {
  auto m = test::knuth_yao_die();
  std::vector<double> face(13, 0.0);
  for (int d = 1; d <= 6; ++d) face[6 + d] = d;
  auto rew = state_rewards(face);
  EXPECT_DOUBLE_EQ(instantaneous_reward(m, rew, 0, Direction::Max).values[0], 0.0);
  // After 3 flips: each face reached with probability 1/8.
  EXPECT_DOUBLE_EQ(instantaneous_reward(m, rew, 3, Direction::Max).values[0], 21.0 / 8);
  EXPECT_NEAR(instantaneous_reward(m, rew, 200, Direction::Max).values[0], 3.5, 1e-9);
  // Choice rewards do not count.
  auto crew = choice_rewards(std::vector<double>(13, 1.0));
  EXPECT_DOUBLE_EQ(instantaneous_reward(m, crew, 5, Direction::Max).values[0], 0.0);
}

TEST(TotalReward, Dtmc) {
  // 0 -> 1 (1/2), 2 (1/2); 1 absorbing reward 0; 2 -> 3 -> 2 cycle with reward at 3; 4 -> 1.
  auto m = make_dtmc({{{1, 0.5}, {2, 0.5}}, {{1, 1}}, {{3, 1}}, {{2, 1}}, {{1, 1}}});
  Solution s = total_reward(m, state_rewards({1, 0, 0, 2, 7}), Direction::Max, {});
  EXPECT_EQ(s.values[0], kInfinity);
  EXPECT_EQ(s.values[2], kInfinity);
  EXPECT_EQ(s.values[1], 0.0);
  EXPECT_DOUBLE_EQ(s.values[4], 7.0);
  Solution f = total_reward(m, state_rewards({1, 0, 0, 0, 7}), Direction::Max, {});
  EXPECT_DOUBLE_EQ(f.values[0], 1.0);
}

TEST(TotalReward, MdpMax) {
  // Zero-reward EC {0, 1} via a; exits: 0 b -> 2 (reward 4), 1 b -> 3 (reward 6);
  // 2, 3 absorbing with 0 reward; 3: also c -> 4 positive loop? no: 4 is a positive EC
  // reachable only from 5.
  auto m = make_mdp({{{{1, 1}}, {{2, 1}}},
                     {{{0, 1}}, {{3, 1}}},
                     {{{2, 1}}},
                     {{{3, 1}}},
                     {{{4, 1}}},
                     {{{3, 1}}, {{4, 0.5}, {3, 0.5}}}});
  // rows: 0a 0b 1a 1b 2 3 4 5a 5b
  auto rew = choice_rewards({0, 4, 0, 6, 0, 0, 1, 2, 0});
  SolveOptions opts;
  opts.produce_choices = true;
  Solution s = total_reward(m, rew, Direction::Max, opts);
  EXPECT_DOUBLE_EQ(s.values[0], 6.0);
  EXPECT_DOUBLE_EQ(s.values[1], 6.0);
  EXPECT_EQ(s.values[4], kInfinity);
  EXPECT_EQ(s.values[5], kInfinity);
  EXPECT_EQ(s.choices[0], 0);  // walk to 1
  EXPECT_EQ(s.choices[1], 1);  // take the 6
  EXPECT_EQ(s.choices[5], 1);
  EXPECT_THROW(total_reward(m, rew, Direction::Min, {}), Error);
}

}  // namespace
}  // namespace recur::solve
