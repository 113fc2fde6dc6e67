// The POMDP cases of PRISM's test suite (/work/shared/prism-corpus, functionality/verify/
// pomdps), built by hand as PRISM builds them, against the RESULT values there.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pomdp_test_models.h"
#include "recur/base/error.h"
#include "recur/solve/pomdp/fixed_grid.h"

namespace recur::solve::pomdp {
namespace {

using V = std::vector<int>;
using test::GenChoice;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Built {
  model::Model m;
  std::vector<uint32_t> unobs;
  std::vector<V> states;
};

Built build(const V& init, const std::function<std::vector<GenChoice>(const V&)>& gen,
            const std::vector<bool>& observable) {
  Built b;
  b.m = test::generate_pomdp(init, gen, observable, b.unobs, b.states);
  return b;
}

Bitset where(const Built& b, const std::function<bool(const V&)>& pred) {
  Bitset out(b.m.num_states());
  for (uint32_t s = 0; s < b.m.num_states(); ++s)
    if (pred(b.states[s])) out.set(s);
  return out;
}

/// Choice rewards of 1 for the named actions.
model::RewardStructure action_rewards(const model::Model& m, const std::vector<std::string>& acts) {
  model::RewardStructure r{"", {}, std::vector<double>(m.num_choices(), 0.0)};
  for (uint32_t row = 0; row < m.num_choices(); ++row)
    for (const auto& a : acts)
      if (m.action_names[m.choice_action[row]] == a) r.choice[row] = 1;
  return r;
}

GridOptions options(const Built& b, bool min, uint32_t g = 10) {
  GridOptions o;
  o.min = min;
  o.resolution = g;
  o.unobservation = b.unobs;
  return o;
}

// nonobs-target.prism: s, o; observables o.
Built nonobs_target() {
  return build({0, 0},
               [](const V& v) {
                 int s = v[0], o = v[1];
                 std::vector<GenChoice> c;
                 if (s == 0) c.push_back({"", {{{1, 1}, 0.5}, {{2, 1}, 0.5}}});
                 if (o == 1) c.push_back({"g1", {{{s, s == 1 ? 2 : 3}, 1.0}}});
                 if (o == 1) c.push_back({"g2", {{{s, s == 2 ? 2 : 3}, 1.0}}});
                 if (o >= 2) c.push_back({"", {{v, 1.0}}});
                 return c;
               },
               {false, true});
}

TEST(PrismCorpus, NonObservableTarget) {
  Built b = nonobs_target();
  // Unlabelled and labelled choices at o = 1 states differ only for s = 0 (o = 0): fine.
  GridResult r = fixed_grid_reach(b.m, Bitset(), where(b, [](const V& v) { return v[1] == 2; }),
                                  options(b, false, 50));
  EXPECT_NEAR(r.lower, 0.5, 1e-9);
  EXPECT_NEAR(r.upper, 0.5, 1e-9);
  // RESULT: Error:observable
  try {
    fixed_grid_reach(b.m, Bitset(),
                     where(b, [](const V& v) { return v[1] >= 2 && v[0] == 2; }), options(b, false, 50));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("observable"), std::string::npos);
  }
}

// guess.prism / guess-multi.prism: s, h (, g); observables s (, g).
Built guess_multi(int n) {
  return build({0, 0, n},
               [](const V& v) {
                 int s = v[0], h = v[1], g = v[2];
                 std::vector<GenChoice> c;
                 if (s == 0)
                   c.push_back({"toss", {{{1, 1, g}, 0.1}, {{1, 2, g}, 0.3}, {{1, 3, g}, 0.6}}});
                 for (int k = 1; k <= 3; ++k)
                   if (s == 1 && g > 0)
                     c.push_back({"guess" + std::to_string(k), {{{h == k ? 2 : s, h, g - 1}, 1.0}}});
                 if (s == 1 && g == 0) c.push_back({"timeup", {{{3, h, g}, 1.0}}});
                 if (s == 2) c.push_back({"loop", {{v, 1.0}}});
                 return c;
               },
               {true, false, true});
}

TEST(PrismCorpus, Guess) {
  Built b = build({0, 0},
                  [](const V& v) {
                    int s = v[0], h = v[1];
                    std::vector<GenChoice> c;
                    if (s == 0) c.push_back({"toss", {{{1, 1}, 0.1}, {{1, 2}, 0.3}, {{1, 3}, 0.6}}});
                    for (int k = 1; k <= 3; ++k)
                      if (s == 1) c.push_back({"guess" + std::to_string(k), {{{h == k ? 2 : 3, h}, 1.0}}});
                    if (s == 2) c.push_back({"loop", {{v, 1.0}}});
                    return c;
                  },
                  {true, false});
  GridResult r = fixed_grid_reach(b.m, Bitset(), where(b, [](const V& v) { return v[0] == 2; }),
                                  options(b, false));
  EXPECT_NEAR(r.lower, 0.6, 1e-9);
  EXPECT_NEAR(r.upper, 0.6, 1e-9);
}

TEST(PrismCorpus, GuessMulti) {
  const double prob[] = {0.6, 0.9, 1.0, 1.0}, reward[] = {kInf, kInf, 1.5, 1.5};
  for (int n = 1; n <= 4; ++n) {
    Built b = guess_multi(n);
    Bitset correct = where(b, [](const V& v) { return v[0] == 2; });
    GridResult p = fixed_grid_reach(b.m, Bitset(), correct, options(b, false));
    EXPECT_NEAR(p.lower, prob[n - 1], 1e-6) << "N=" << n;
    EXPECT_NEAR(p.upper, prob[n - 1], 1e-6) << "N=" << n;
    auto rew = action_rewards(b.m, {"guess1", "guess2", "guess3"});
    GridResult r = fixed_grid_reward(b.m, rew, correct, options(b, true));
    if (std::isinf(reward[n - 1])) {
      EXPECT_EQ(r.lower, kInf) << "N=" << n;
      EXPECT_EQ(r.upper, kInf) << "N=" << n;
    } else {
      EXPECT_NEAR(r.lower, reward[n - 1], 1e-9) << "N=" << n;
      EXPECT_NEAR(r.upper, reward[n - 1], 1e-9) << "N=" << n;
    }
  }
}

// maze.prism: s in -1..10; observables are expressions of s (walls, target).
TEST(PrismCorpus, Maze) {
  // PRISM's choice order follows its action list: east, south, west, north, done.
  std::map<int, std::vector<std::pair<std::string, int>>> moves = {
      {0, {{"east", 1}, {"south", 5}}},  {1, {{"east", 2}, {"west", 0}}},
      {2, {{"east", 3}, {"south", 6}, {"west", 1}}},
      {3, {{"east", 4}, {"west", 2}}},   {4, {{"south", 7}, {"west", 3}}},
      {5, {{"south", 8}, {"north", 0}}}, {6, {{"south", 10}, {"north", 2}}},
      {7, {{"south", 9}, {"north", 4}}}, {8, {{"north", 5}}},
      {9, {{"north", 7}}},               {10, {{"done", 10}}}};
  auto gen = [&](const V& v) {
    int s = v[5];
    std::vector<GenChoice> c;
    auto obs = [](int t) {
      return V{t == 0 || (t >= 5 && t <= 10), t >= 4 && t <= 10, t >= 0 && t <= 4,
               t == 1 || t == 3 || t == 8 || t == 9 || t == 10, t == 10, t};
    };
    if (s == -1) {
      GenChoice init{"", {}};
      for (int t = 0; t <= 9; ++t) init.trans.push_back({obs(t), 0.1});
      c.push_back(init);
    } else {
      const std::vector<std::string> order{"east", "south", "west", "north", "done"};
      for (const auto& a : order)
        for (auto [name, t] : moves[s])
          if (name == a) c.push_back({a, {{obs(t), 1.0}}});
    }
    return c;
  };
  Built b = build({0, 0, 0, 0, 0, -1}, gen, {true, true, true, true, true, false});
  EXPECT_EQ(b.m.num_states(), 12u);
  auto rew = action_rewards(b.m, {"east", "west", "north", "south"});
  GridResult r = fixed_grid_reward(b.m, rew, where(b, [](const V& v) { return v[5] == 10; }),
                                   options(b, true));
  EXPECT_NEAR(r.lower, 4.3, 1e-4);
  EXPECT_NEAR(r.upper, 4.3, 1e-4);
}

// 3x3grid.prism: x, y, o; observables o. Its props file says
//   // RESULT: [2.8496094277343733,2.8750000000000004] (grid resolution 16)
// so the RESULT is PRISM's at g = 16 (PRISM's default is 10): recur reproduces both bounds
// there. (At g = 10 the lower bound is 2.763, a coarser grid, not a different semantics.)
TEST(PrismCorpus, Grid3x3) {
  auto gen = [](const V& v) {
    int x = v[0], y = v[1], o = v[2];
    std::vector<GenChoice> c;
    if (o == 0) {
      GenChoice init{"", {}};
      for (auto [a, bb] : std::vector<std::pair<int, int>>{
               {0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 1}, {2, 2}})
        init.trans.push_back({{a, bb, 1}, 1.0 / 8});
      c.push_back(init);
    }
    if (o == 1) {
      c.push_back({"east", {{{std::min(x + 1, 2), y, (x == 1 && y == 0) ? 2 : o}, 1.0}}});
      c.push_back({"west", {{{std::max(x - 1, 0), y, o}, 1.0}}});
      c.push_back({"north", {{{std::min(y + 1, 2), y, o}, 1.0}}});
      c.push_back({"south", {{{x, std::max(y - 1, 0), (x == 2 && y == 1) ? 2 : o}, 1.0}}});
    }
    if (o == 2) c.push_back({"done", {{v, 1.0}}});
    return c;
  };
  Built b = build({0, 0, 0}, gen, {false, false, true});
  auto rew = action_rewards(b.m, {"east", "west", "north", "south"});
  GridResult r = fixed_grid_reward(b.m, rew, where(b, [](const V& v) { return v[2] == 2; }),
                                   options(b, true, 16));
  EXPECT_NEAR(r.lower, 2.8496094277343733, 1e-9);
  EXPECT_NEAR(r.upper, 2.8750000000000004, 1e-9);
  EXPECT_FALSE(r.stats.acyclic);
}

}  // namespace
}  // namespace recur::solve::pomdp
