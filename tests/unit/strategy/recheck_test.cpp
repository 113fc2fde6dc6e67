// Strategy extraction then re-check: the value of the extracted strategy on its induced DTMC
// equals the optimum reported by the solver (hand-made end-component cases and random MDPs).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "recur/solve/graph.h"
#include "recur/solve/reach.h"
#include "recur/solve/reward.h"
#include "recur/strategy/strategy.h"
#include "unit/solve/test_models.h"

namespace recur::strategy {
namespace {

using solve::Direction;
using solve::Solution;
using solve::SolveOptions;
using test::bits;
using test::make_mdp;

Bitset mapped(const Bitset& b, const InducedModel& im) {
  Bitset r(im.dtmc.num_states());
  for (uint32_t i = 0; i < r.size(); ++i)
    if (b.test(im.original_state[i])) r.set(i);
  return r;
}

void expect_same(double a, double b, const std::string& what) {
  if (std::isinf(a) || std::isinf(b)) {
    EXPECT_EQ(a, b) << what;
  } else {
    EXPECT_NEAR(a, b, 1e-5 * std::max(1.0, std::fabs(a))) << what;
  }
}

TEST(Recheck, PmaxEndComponent) {
  auto m = make_mdp({{{{1, 1}}, {{2, 0.5}, {3, 0.5}}},
                     {{{0, 1}}, {{2, 0.25}, {3, 0.75}}},
                     {{{2, 1}}},
                     {{{3, 1}}}});
  SolveOptions opts;
  opts.produce_choices = true;
  Bitset goal = bits(4, {2});
  Solution s = solve::until(m, Bitset(4, true), goal, Direction::Max, opts);
  InducedModel im = induce_mapped(m, from_solution(s));
  Solution d = solve::until(im.dtmc, Bitset(im.dtmc.num_states(), true), mapped(goal, im),
                            Direction::Max, {});
  expect_same(d.values[0], s.values[0], "Pmax");
  EXPECT_NEAR(d.values[0], 0.5, 1e-6);
}

TEST(Recheck, RminZeroRewardEndComponent) {
  auto m = make_mdp({{{{1, 1}}, {{2, 1}}}, {{{0, 1}}, {{2, 1}}}, {{{2, 1}}}});
  m.rewards.push_back({"r", {}, {0, 10, 0, 5, 0}});
  SolveOptions opts;
  opts.produce_choices = true;
  Bitset goal = bits(3, {2});
  Solution s = solve::reach_reward(m, m.rewards[0], goal, Direction::Min, opts);
  InducedModel im = induce_mapped(m, from_solution(s));
  Solution d = solve::reach_reward(im.dtmc, im.dtmc.rewards[0], mapped(goal, im),
                                   Direction::Min, {});
  EXPECT_DOUBLE_EQ(d.values[0], 5.0);
}

TEST(Recheck, RandomMdps) {
  std::mt19937 rng(2024);
  SolveOptions opts;
  opts.produce_choices = true;
  opts.epsilon = 1e-10;
  SolveOptions tight;
  tight.epsilon = 1e-12;
  int checked = 0;
  for (int round = 0; round < 150; ++round) {
    uint32_t n = 3 + round % 10;
    auto m = test::random_mdp(rng, n);
    Bitset goal(n);
    goal.set(n - 1);
    if (round % 4 == 0) goal.set(n / 2);
    Bitset all(n, true);
    for (Direction dir : {Direction::Max, Direction::Min}) {
      std::string tag = "round " + std::to_string(round) + (dir == Direction::Max ? " max" : " min");
      Solution p = solve::until(m, all, goal, dir, opts);
      InducedModel ip = induce_mapped(m, from_solution(p), false);
      Solution pd = solve::until(ip.dtmc, all, goal, Direction::Max, tight);
      for (uint32_t s = 0; s < n; ++s) expect_same(pd.values[s], p.values[s], tag + " P s" + std::to_string(s));
      Solution r = solve::reach_reward(m, m.rewards[0], goal, dir, opts);
      InducedModel ir = induce_mapped(m, from_solution(r), false);
      Solution rd = solve::reach_reward(ir.dtmc, ir.dtmc.rewards[0], goal, Direction::Max, tight);
      for (uint32_t s = 0; s < n; ++s) {
        // Rmax's infinite states only need to stay infinite; finite values must match.
        if (dir == Direction::Max && std::isinf(r.values[s])) {
          EXPECT_TRUE(std::isinf(rd.values[s])) << tag;
          continue;
        }
        expect_same(rd.values[s], r.values[s], tag + " R s" + std::to_string(s));
      }
      if (dir == Direction::Max) {
        Solution t = solve::total_reward(m, m.rewards[0], dir, opts);
        InducedModel it = induce_mapped(m, from_solution(t), false);
        Solution td = solve::total_reward(it.dtmc, it.dtmc.rewards[0], Direction::Max, tight);
        for (uint32_t s = 0; s < n; ++s)
          expect_same(td.values[s], t.values[s], tag + " C s" + std::to_string(s));
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 300);
}

}  // namespace
}  // namespace recur::strategy
