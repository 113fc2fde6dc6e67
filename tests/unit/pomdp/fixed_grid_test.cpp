// Sandwich tests of the fixed-grid method on small hand-built POMDPs: lower <= exact <= upper,
// the gap closing as the resolution grows, the fully observable case equal to the MDP value,
// random POMDPs against an exact finite-horizon belief computation, and PRISM's reward
// semantics.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "pomdp_test_models.h"
#include "recur/base/error.h"
#include "recur/solve/pomdp/fixed_grid.h"

namespace recur::solve::pomdp {
namespace {

using test::make_pomdp;
using test::StateSpec;
using test::states_of;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Soundness holds up to PRISM's own cut-offs: belief mass and barycentric weights below 1e-6
// are dropped and partial sums rounded to 6 decimals, so bounds may miss by ~1e-7.
constexpr double kSound = 1e-6;

void expect_sandwich(const GridResult& r, double exact, double tight, const std::string& what) {
  EXPECT_LE(r.lower, exact + kSound) << what << ": lower bound " << r.lower << " above exact " << exact;
  EXPECT_GE(r.upper, exact - kSound) << what << ": upper bound " << r.upper << " below exact " << exact;
  EXPECT_LE(r.upper - r.lower, tight) << what << ": gap [" << r.lower << ", " << r.upper
                                      << "] wider than " << tight;
}

// A tiger-like POMDP: a hidden coin (state 1 or 2, observation 1) is heads with probability
// 0.3. "peek" costs a step and reveals it with probability 0.8 (else nothing is learned);
// "guessH"/"guessT" end in win (obs 2) or lose (obs 3). Horizon: peeking moves to a copy
// with one fewer peek left, so the model is acyclic.
model::Model tiger(int peeks) {
  // Layout: state 0 init; for level l = 0..peeks: unknown pair (H, T), then revealed H, T.
  std::vector<StateSpec> st;
  uint32_t win = 0, lose = 1;  // patched below
  auto level_base = [&](int l) { return 1 + 4 * static_cast<uint32_t>(l); };
  uint32_t n = 1 + 4 * static_cast<uint32_t>(peeks + 1);
  win = n;
  lose = n + 1;
  st.resize(n + 2);
  st[0] = {0, {{"toss", {{level_base(0), 0.3}, {level_base(0) + 1, 0.7}}}}};
  uint32_t obs = 1;
  for (int l = 0; l <= peeks; ++l) {
    uint32_t b = level_base(l);
    uint32_t o_unknown = obs++, o_h = obs++, o_t = obs++;
    // Peek comes first: PRISM's backup keeps the last choice within 1e-6 of the best, so a
    // useless peek listed last would win ties and loop (see TiesPickTheLastChoice).
    auto guesses = [&](uint32_t s, bool heads) {
      std::vector<std::pair<std::string, std::vector<std::pair<uint32_t, double>>>> ch;
      ch.push_back({"guessH", {{heads ? win : lose, 1.0}}});
      ch.push_back({"guessT", {{heads ? lose : win, 1.0}}});
      return ch;
    };
    for (int k = 0; k < 2; ++k) {
      bool heads = k == 0;
      auto ch = guesses(b + k, heads);
      if (l < peeks) {
        uint32_t nb = level_base(l + 1);
        ch.insert(ch.begin(), {"peek", {{nb + 2 + k, 0.8}, {nb + k, 0.2}}});
      } else {
        ch.insert(ch.begin(), {"peek", {{b + k, 1.0}}});  // no more information: a wasted step
      }
      st[b + k] = {o_unknown, ch};
      auto ch2 = guesses(b + 2 + k, heads);
      ch2.insert(ch2.begin(), {"peek", {{b + 2 + k, 1.0}}});
      st[b + 2 + k] = {heads ? o_h : o_t, ch2};
    }
  }
  st[win] = {obs, {{"done", {{win, 1.0}}}}};
  st[lose] = {obs + 1, {{"done", {{lose, 1.0}}}}};
  return make_pomdp(st);
}

TEST(FixedGrid, TigerProbabilitySandwich) {
  // Pmax(win): peek once -> 0.8 revealed (win), 0.2 unknown (guess T: 0.7): 0.8 + 0.2 * 0.7.
  model::Model m = tiger(1);
  Bitset target = states_of(m.num_states(), {m.num_states() - 2});
  double exact = 0.8 + 0.2 * 0.7;
  double prev_gap = 2;
  for (uint32_t g : {1u, 2u, 3u, 5u, 10u}) {
    GridOptions opt;
    opt.resolution = g;
    opt.min = false;
    GridResult r = fixed_grid_reach(m, Bitset(), target, opt);
    expect_sandwich(r, exact, 0.3, "g=" + std::to_string(g));
    EXPECT_LE(r.upper - r.lower, prev_gap + 1e-12);
    prev_gap = r.upper - r.lower;
  }
  GridOptions opt;
  opt.resolution = 10;
  opt.min = false;
  GridResult r = fixed_grid_reach(m, Bitset(), target, opt);
  EXPECT_NEAR(r.lower, exact, 1e-9);
  EXPECT_NEAR(r.upper, exact, 1e-9);
  EXPECT_EQ(r.strategy.action_name(0), "toss");
}

TEST(FixedGrid, TiesPickTheLastChoice) {
  // PRISM's tie rule: a later choice within 1e-6 of the best value found so far is chosen.
  // State 0 (observation 0): "stay" loops with grid value 1 (the fixpoint from 0 is reached
  // through "go"), "go" reaches the target. Listed [go, stay], the strategy picks "stay" and
  // never arrives: inner bound 0, outer bound 1.
  std::vector<StateSpec> st = {
      {0, {{"go", {{1, 1.0}}}, {"stay", {{0, 1.0}}}}},
      {1, {{"", {{1, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  GridOptions opt;
  opt.min = false;
  GridResult r = fixed_grid_reach(m, Bitset(), states_of(2, {1}), opt);
  EXPECT_EQ(r.upper, 1.0);
  EXPECT_EQ(r.lower, 0.0);
  EXPECT_EQ(r.strategy.action_name(0), "stay");
  std::swap(st[0].choices[0], st[0].choices[1]);
  m = make_pomdp(st);
  r = fixed_grid_reach(m, Bitset(), states_of(2, {1}), opt);
  EXPECT_EQ(r.lower, 1.0);
  EXPECT_EQ(r.strategy.action_name(0), "go");
}

TEST(FixedGrid, TigerMinProbability) {
  model::Model m = tiger(1);
  Bitset target = states_of(m.num_states(), {m.num_states() - 2});
  for (uint32_t g : {1u, 2u, 4u, 10u}) {
    GridOptions opt;
    opt.resolution = g;
    GridResult r = fixed_grid_reach(m, Bitset(), target, opt);
    expect_sandwich(r, 0.0, 0.5, "min g=" + std::to_string(g));
  }
}

TEST(FixedGrid, FullyObservableEqualsMdpValue) {
  // Each state its own observation: the grid is exact at any resolution. MDP: from 0,
  // "a" reaches goal w.p. 0.5 else back to 0; "b" reaches goal w.p. 0.9 else fail. Pmax = 1.
  std::vector<StateSpec> st = {
      {0, {{"a", {{1, 0.5}, {0, 0.5}}}, {"b", {{1, 0.9}, {2, 0.1}}}}},
      {1, {{"", {{1, 1.0}}}}},
      {2, {{"", {{2, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  Bitset target = states_of(3, {1});
  for (uint32_t g : {1u, 3u}) {
    GridOptions opt;
    opt.resolution = g;
    opt.min = false;
    GridResult r = fixed_grid_reach(m, Bitset(), target, opt);
    EXPECT_FALSE(r.stats.acyclic);
    EXPECT_NEAR(r.upper, 1.0, 1e-5);
    EXPECT_NEAR(r.lower, 1.0, 1e-5);
    opt.min = true;
    r = fixed_grid_reach(m, Bitset(), target, opt);
    EXPECT_NEAR(r.lower, 0.9, 1e-5);
    EXPECT_NEAR(r.upper, 0.9, 1e-5);
    EXPECT_EQ(r.strategy.action_name(0), "b");
  }
}

TEST(FixedGrid, UntilRespectsRemain) {
  // 0 -a-> 1 (0.5) or 2 (0.5); 1 -> goal 3; 2 -> goal 3. With remain = {0, 1, 3}: 0.5.
  std::vector<StateSpec> st = {
      {0, {{"a", {{1, 0.5}, {2, 0.5}}}}},
      {1, {{"", {{3, 1.0}}}}},
      {2, {{"", {{3, 1.0}}}}},
      {3, {{"", {{3, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  GridOptions opt;
  opt.min = false;
  GridResult r = fixed_grid_reach(m, states_of(4, {0, 1, 3}), states_of(4, {3}), opt);
  EXPECT_NEAR(r.lower, 0.5, 1e-12);
  EXPECT_NEAR(r.upper, 0.5, 1e-12);
}

TEST(FixedGrid, NonObservableTargetIsRejected) {
  model::Model m = tiger(1);
  Bitset target = states_of(m.num_states(), {1});  // one state of a two-state observation
  try {
    fixed_grid_reach(m, Bitset(), target, GridOptions{});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Unsupported);
    EXPECT_NE(std::string(e.what()).find("not observable"), std::string::npos);
  }
  model::RewardStructure rew{"r", std::vector<double>(m.num_states(), 1.0), {}};
  EXPECT_THROW(fixed_grid_reward(m, rew, target, GridOptions{}), Error);
}

TEST(FixedGrid, RewardTargetCollectsNothing) {
  // 0 -> 1 -> 2 (target, state reward 100, self-loop). State rewards 1, 2; choice reward 10
  // on leaving 1. R[F target] = 1 + 2 + 10 = 13: the target's own reward never counts.
  std::vector<StateSpec> st = {
      {0, {{"", {{1, 1.0}}}}},
      {1, {{"go", {{2, 1.0}}}}},
      {2, {{"", {{2, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  model::RewardStructure rew{"r", {1, 2, 100}, {0, 10, 1000}};
  GridResult r = fixed_grid_reward(m, rew, states_of(3, {2}), GridOptions{});
  EXPECT_DOUBLE_EQ(r.lower, 13.0);
  EXPECT_DOUBLE_EQ(r.upper, 13.0);
  EXPECT_DOUBLE_EQ(r.strategy.value[0], 13.0);
}

TEST(FixedGrid, RewardInfinityWhenTargetNotAlmostSure) {
  // "a": target w.p. 0.5, else a sink: no strategy reaches the target almost surely.
  std::vector<StateSpec> st = {
      {0, {{"a", {{1, 0.5}, {2, 0.5}}}}},
      {1, {{"", {{1, 1.0}}}}},
      {2, {{"", {{2, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  model::RewardStructure rew{"r", {1, 0, 0}, {}};
  GridResult r = fixed_grid_reward(m, rew, states_of(3, {1}), GridOptions{});
  EXPECT_EQ(r.lower, kInf);
  EXPECT_EQ(r.upper, kInf);
  // With an alternative "b" that reaches the target surely at cost 5, Rmin = 1 + ... = 1.
  st[0].choices.push_back({"b", {{1, 1.0}}});
  m = make_pomdp(st);
  r = fixed_grid_reward(m, rew, states_of(3, {1}), GridOptions{});
  EXPECT_DOUBLE_EQ(r.lower, 1.0);
  EXPECT_DOUBLE_EQ(r.upper, 1.0);
  EXPECT_EQ(r.strategy.action_name(0), "b");
}

TEST(FixedGrid, InconsistentObservationActionsAreReported) {
  std::vector<StateSpec> st = {
      {0, {{"a", {{1, 0.5}, {2, 0.5}}}}},
      {1, {{"x", {{1, 1.0}}}, {"y", {{1, 1.0}}}}},
      {1, {{"y", {{2, 1.0}}}, {"x", {{2, 1.0}}}}},
  };
  model::Model m = make_pomdp(st);
  auto problems = validate_pomdp(m);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("local choice 0"), std::string::npos) << problems[0];
  EXPECT_THROW(fixed_grid_reach(m, Bitset(), states_of(3, {0}), GridOptions{}), Error);
}

TEST(FixedGrid, MemoryLimitIsALimitError) {
  model::Model m = tiger(3);
  Bitset target = states_of(m.num_states(), {m.num_states() - 2});
  GridOptions opt;
  opt.resolution = 50;
  opt.max_grid_points = 3;
  try {
    fixed_grid_reach(m, Bitset(), target, opt);
    FAIL() << "expected a limit error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Limit);
  }
}

// Random acyclic POMDPs: layers 0..H-1 of `w` states each, observations grouping states of a
// layer, then goal / fail sinks. The exact optimum over observation-based strategies is
// computed by recursion over beliefs (finite horizon, so the belief tree is finite).
struct RandomPomdp {
  model::Model m;
  Bitset target;
};

RandomPomdp random_pomdp(std::mt19937& rng, int layers, int width, int actions) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  std::vector<StateSpec> st;
  const uint32_t n = static_cast<uint32_t>(layers * width), goal = n, fail = n + 1;
  uint32_t obs = 0;
  std::vector<uint32_t> obs_of(n);
  for (int l = 0; l < layers; ++l) {
    // Split the layer into 1 or 2 observations.
    int split = 1 + static_cast<int>(rng() % static_cast<unsigned>(width));
    for (int k = 0; k < width; ++k) obs_of[l * width + k] = obs + (k < split ? 0 : 1);
    obs += split < width ? 2 : 1;
  }
  for (uint32_t s = 0; s < n; ++s) {
    int l = static_cast<int>(s) / width;
    StateSpec spec{obs_of[s], {}};
    for (int a = 0; a < actions; ++a) {
      std::vector<std::pair<uint32_t, double>> dist;
      double total = 0;
      std::vector<uint32_t> targets;
      if (l + 1 < layers)
        for (int k = 0; k < width; ++k)
          if (rng() % 2) targets.push_back(static_cast<uint32_t>((l + 1) * width + k));
      targets.push_back(goal);
      targets.push_back(fail);
      for (uint32_t t : targets) {
        double p = u(rng);
        dist.push_back({t, p});
        total += p;
      }
      for (auto& e : dist) e.second /= total;
      spec.choices.push_back({"a" + std::to_string(a), dist});
    }
    st.push_back(spec);
  }
  st.push_back({obs, {{"", {{goal, 1.0}}}}});
  st.push_back({obs + 1, {{"", {{fail, 1.0}}}}});
  RandomPomdp r{make_pomdp(st), Bitset()};
  r.target = states_of(n + 2, {goal});
  return r;
}

// Exact optimal Pmax/Pmin over belief-based strategies (finite horizon).
double exact_value(const model::Model& m, const Bitset& target, std::map<uint32_t, double> b,
                   bool max) {
  uint32_t obs = m.observation[b.begin()->first];
  if (target.test(b.begin()->first)) return 1.0;
  uint32_t s0 = b.begin()->first;
  if (m.matrix.num_choices(s0) == 1 && m.matrix.row_cols(m.matrix.first_row(s0))[0] == s0)
    return 0.0;  // sink
  double best = max ? -1 : 2;
  for (uint32_t i = 0; i < m.matrix.num_choices(s0); ++i) {
    std::map<uint32_t, std::map<uint32_t, double>> next;  // obs -> unnormalised belief
    for (auto [s, p] : b) {
      uint32_t r = m.matrix.first_row(s) + i;
      auto cols = m.matrix.row_cols(r);
      auto vals = m.matrix.row_vals(r);
      for (size_t k = 0; k < cols.size(); ++k) next[m.observation[cols[k]]][cols[k]] += p * vals[k];
    }
    double v = 0;
    for (auto& [o, nb] : next) {
      double mass = 0;
      for (auto& [s, p] : nb) mass += p;
      for (auto& [s, p] : nb) p /= mass;
      v += mass * exact_value(m, target, nb, max);
    }
    best = max ? std::max(best, v) : std::min(best, v);
  }
  (void)obs;
  return best;
}

TEST(FixedGrid, RandomAcyclicPomdpsAgainstExactBeliefSearch) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 30; ++trial) {
    RandomPomdp rp = random_pomdp(rng, 3, 3, 2);
    for (bool max : {true, false}) {
      double exact = exact_value(rp.m, rp.target, {{0, 1.0}}, max);
      double prev_gap = 2;
      for (uint32_t g : {1u, 2u, 4u, 8u}) {
        GridOptions opt;
        opt.resolution = g;
        opt.min = !max;
        GridResult r = fixed_grid_reach(rp.m, Bitset(), rp.target, opt);
        std::string what = "trial " + std::to_string(trial) + (max ? " max" : " min") +
                           " g=" + std::to_string(g);
        expect_sandwich(r, exact, 1.0, what);
        if (g == 8) {
          EXPECT_LE(r.upper - r.lower, std::max(0.1, prev_gap)) << what;
        }
        prev_gap = r.upper - r.lower;
        EXPECT_FALSE(r.stats.acyclic);  // the fail sink is an unknown self-loop, as in PRISM
      }
    }
  }
}

TEST(FixedGrid, ThreadsDoNotChangeResults) {
  std::vector<uint32_t> unobs;
  std::mt19937 rng(99);
  RandomPomdp rp = random_pomdp(rng, 4, 4, 3);
  GridOptions a, b;
  a.resolution = b.resolution = 6;
  a.threads = 1;
  b.threads = 2;
  GridResult ra = fixed_grid_reach(rp.m, Bitset(), rp.target, a);
  GridResult rb = fixed_grid_reach(rp.m, Bitset(), rp.target, b);
  EXPECT_EQ(ra.lower, rb.lower);
  EXPECT_EQ(ra.upper, rb.upper);
}

}  // namespace
}  // namespace recur::solve::pomdp
