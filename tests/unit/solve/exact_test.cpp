// Random cross-checks against exact rational arithmetic (issue 5): tiny random DTMCs and MDPs
// whose probabilities are rationals with denominators <= 10 are solved exactly in GMP
// rationals (exact_rational.h: graph precomputation and Gaussian elimination; MDPs by
// enumerating every memoryless deterministic policy) and by recur's solvers, called as the
// logic layer calls them: value iteration (--plain-vi), the certified default (--sound, relative
// and --absolute), both with Jacobi and Gauss-Seidel sweeps, and, for MDPs, the strategies
// recur extracts, evaluated exactly on the DTMC they induce.
//
// Tolerances, and why:
// * The models hold the nearest doubles to the rationals (relative error <= 2^-53 each), which
//   moves the values by about 2^-53 times the expected number of steps; kSlack = 1e-12 covers
//   that and the solvers' own rounding. The worst errors seen are recorded as test properties
//   (Worst): step-bounded ones stay below 1e-15, and interval iteration's reach its
//   half-width (to within rounding) only where the lower bound is already exact.
// * Value iteration with PRISM's stopping rule bounds only the last sweep's relative change,
//   not the error, which can exceed it by the factor 1/(1 - contraction rate). Run at
//   epsilon 1e-10 it must be within kViTol = 1e-6 relative (room for rates up to 1 - 1e-4;
//   the worst seen is about 1e-8). At the default epsilon 1e-6 the error is recorded but not
//   asserted: nothing bounds it (that is what --sound is for); about 1e-5 is seen.
// * The sound solvers report a value within epsilon (times |value| when relative) of the
//   exact one, and certified bounds (Solution::lower/upper) that contain it (expect_bounds).
// * Qualitative answers come from graph algorithms and must be exact: P = 0 and P = 1,
//   R = +infinity, R = 0 (strategies included: Pmax = 1, Pmin = 0, Rmin < infinity and
//   Rmax = infinity wherever the optimum is).
// * Step-bounded probabilities are k floating Bellman steps: within kSlack of the exact ones.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "recur/solve/reach.h"
#include "recur/solve/reward.h"
#include "recur/solve/scc.h"
#include "recur/solve/steady.h"
#include "unit/solve/exact_rational.h"
#include "unit/solve/rational_models.h"

namespace recur::solve {
namespace {

namespace ex = test::exact;
using ex::Q;

constexpr double kSlack = 1e-12;
constexpr double kViTol = 1e-6;

// Odd rounds use Gauss-Seidel sweeps (--gauss-seidel), even rounds Jacobi.
SolveOptions tight_vi(int round) {
  SolveOptions o;
  o.epsilon = 1e-10;
  o.sound = false;
  o.gauss_seidel = round % 2 == 1;
  return o;
}

// PRISM's plain value iteration at its default epsilon (--plain-vi).
SolveOptions plain_default() {
  SolveOptions o;
  o.sound = false;
  return o;
}

// --sound [--absolute] at the default epsilon 1e-6.
SolveOptions sound(int round, bool relative) {
  SolveOptions o;
  o.sound = true;
  o.relative = relative;
  o.gauss_seidel = round % 2 == 1;
  return o;
}

// The largest errors seen, recorded as test properties (visible in the XML output).
struct Worst {
  double vi = 0, vi_default = 0, sound = 0, bounded = 0;
  void record() const {
    auto str = [](double v) {
      std::ostringstream os;
      os.precision(10);
      os << v;
      return os.str();
    };
    testing::Test::RecordProperty("worst_tight_vi_rel_error", str(vi));
    testing::Test::RecordProperty("worst_default_vi_rel_error", str(vi_default));
    testing::Test::RecordProperty("worst_sound_error_over_halfwidth", str(sound));
    testing::Test::RecordProperty("worst_bounded_abs_error", str(bounded));
  }
};

// How often each interesting case occurs among the non-target states, so that a change to
// the generator cannot quietly make the checks vacuous; recorded as test properties.
constexpr int kMinCases = 20;
struct Cases {
  std::map<std::string, int> count;
  void add(const char* name, bool happened) { count[name] += happened; }
  void expect_each(int min) const {
    for (const auto& [name, c] : count) {
      testing::Test::RecordProperty("cases: " + name, c);
      EXPECT_GE(c, min) << "the random models rarely give " << name;
    }
  }
};

double rel_error(double got, double exact) {
  return std::fabs(got - exact) / std::max(std::fabs(exact), 1e-300);
}

std::string where(const char* what, int round, uint32_t s) {
  return std::string(what) + ", round " + std::to_string(round) + ", state " + std::to_string(s);
}

// Probabilities: 0 and 1 exactly (graph precomputation), else within kViTol relative.
void expect_prob(double got, const Q& exact, double& worst, const std::string& what) {
  double e = ex::nearest(exact);
  if (exact == 0 || exact == 1) {
    EXPECT_EQ(got, e) << what;
    return;
  }
  worst = std::max(worst, rel_error(got, e));
  EXPECT_NEAR(got, e, kViTol * e + kSlack) << what;
}

// Rewards: +infinity and 0 exactly, else within kViTol relative.
void expect_reward(double got, const ex::Reward& exact, double& worst, const std::string& what) {
  if (exact.infinite) {
    EXPECT_EQ(got, kInfinity) << what;
    return;
  }
  double e = ex::nearest(exact.value);
  if (exact.value == 0) {
    EXPECT_EQ(got, 0.0) << what;
    return;
  }
  worst = std::max(worst, rel_error(got, e));
  EXPECT_NEAR(got, e, kViTol * e + kSlack) << what;
}

// Interval iteration: the exact value lies in the reported interval; 0/1/infinity exactly.
void expect_enclosed(double mid, bool infinite, const Q& exact, const SolveOptions& o,
                     double& worst, const std::string& what) {
  if (infinite) {
    EXPECT_EQ(mid, kInfinity) << what;
    return;
  }
  double e = ex::nearest(exact);
  double half = o.relative ? o.epsilon * std::fabs(mid) : o.epsilon;
  double err = std::fabs(mid - e);
  if (half > 0) worst = std::max(worst, err / half);
  EXPECT_LE(err, half + kSlack * std::max(1.0, e)) << what << ": " << mid << " vs " << e;
}

// The certified bounds (issue 11): present, and lower <= exact <= upper, up to kSlack for
// the doubles the model holds instead of its rationals; infinity gives lower == upper.
void expect_bounds(const Solution& sol, uint32_t s, bool infinite, const Q& exact,
                   const std::string& what) {
  ASSERT_EQ(sol.lower.size(), sol.values.size()) << what << ": no certified bounds";
  ASSERT_EQ(sol.upper.size(), sol.values.size()) << what;
  double lo = sol.lower[s], hi = sol.upper[s];
  EXPECT_LE(lo, sol.values[s]) << what;
  EXPECT_GE(hi, sol.values[s]) << what;
  if (infinite) {
    EXPECT_EQ(lo, kInfinity) << what;
    return;
  }
  double e = ex::nearest(exact);
  double slack = kSlack * std::max(1.0, std::fabs(e));
  EXPECT_LE(lo, e + slack) << what << ": lower " << lo << " above exact " << e;
  EXPECT_GE(hi, e - slack) << what << ": upper " << hi << " below exact " << e;
}

// The shape of round `round`'s model: every fourth one makes progress towards its last
// state (a target, so that finite Rmax and Rmin < Rmax are common), the others have 0-2
// absorbing states.
ex::Shape shape_of(int round, uint32_t n, uint32_t max_choices) {
  ex::Shape shape;
  shape.max_choices = max_choices;
  shape.progress = round % 4 == 3;
  shape.absorbing = shape.progress ? 1 : std::min<uint32_t>(round % 3, n - 1);
  return shape;
}

// A random target: one state (the last with progress), sometimes more, and every 16th round
// none at all.
Bitset random_target(std::mt19937& rng, uint32_t n, int round, const ex::Shape& shape) {
  Bitset t(n);
  if (round % 16 == 14) return t;
  std::bernoulli_distribution extra(0.15);
  t.set(shape.progress ? n - 1 : std::uniform_int_distribution<uint32_t>(0, n - 1)(rng));
  for (uint32_t s = 0; s < n; ++s)
    if (extra(rng)) t.set(s);
  return t;
}

std::vector<uint32_t> policy_of(const Solution& sol) {
  std::vector<uint32_t> p;
  for (int32_t c : sol.choices) p.push_back(c < 0 ? 0 : static_cast<uint32_t>(c));
  return p;
}

constexpr int kDtmcRounds = 500;
constexpr int kMdpRounds = 500;

TEST(ExactRational, DtmcUntilRewardAndBoundedMatchExactSolve) {
  std::mt19937 rng(20240605);
  Worst worst;
  Cases cases;
  for (int round = 0; round < kDtmcRounds; ++round) {
    uint32_t n = 2 + static_cast<uint32_t>(round % 7);  // 2..8 states
    ex::Shape shape = shape_of(round, n, 1);
    ex::Mdp q = ex::random_rational_mdp(rng, n, shape);
    model::Model m = ex::to_model(q, model::ModelType::Dtmc);
    Bitset target = random_target(rng, n, round, shape);
    Bitset phi1(n, true);
    if (round % 3 == 0) phi1.reset(std::uniform_int_distribution<uint32_t>(0, n - 1)(rng));

    std::vector<Q> p = ex::until(q, phi1, target);
    std::vector<ex::Reward> r = ex::reach_reward(q, target);
    for (uint32_t s = 0; s < n; ++s) {
      if (target.test(s)) continue;
      cases.add("0 < P < 1", p[s] > 0 && p[s] < 1);
      cases.add("P = 1", p[s] == 1);
      cases.add("R = infinity", r[s].infinite);
      cases.add("0 < R < infinity", !r[s].infinite && r[s].value > 0);
    }
    Solution vi = until(m, phi1, target, Direction::Max, tight_vi(round));
    Solution vd = until(m, phi1, target, Direction::Max, plain_default());
    ASSERT_TRUE(vi.stats.converged) << "round " << round;
    for (bool rel : {true, false}) {
      Solution ii = until(m, phi1, target, Direction::Max, sound(round, rel));
      ASSERT_TRUE(ii.stats.converged) << "round " << round;
      for (uint32_t s = 0; s < n; ++s) {
        expect_enclosed(ii.values[s], false, p[s], sound(round, rel), worst.sound,
                        where("sound P", round, s));
        expect_bounds(ii, s, false, p[s], where("sound P", round, s));
      }
    }
    for (uint32_t s = 0; s < n; ++s) {
      expect_prob(vi.values[s], p[s], worst.vi, where("P", round, s));
      if (p[s] != 0 && p[s] != 1)
        worst.vi_default = std::max(worst.vi_default, rel_error(vd.values[s], ex::nearest(p[s])));
    }

    Solution rv = reach_reward(m, m.rewards[0], target, Direction::Min, tight_vi(round));
    ASSERT_TRUE(rv.stats.converged) << "round " << round;
    for (uint32_t s = 0; s < n; ++s)
      expect_reward(rv.values[s], r[s], worst.vi, where("R", round, s));
    for (bool rel : {true, false}) {
      Solution rs = reach_reward(m, m.rewards[0], target, Direction::Min, sound(round, rel));
      ASSERT_TRUE(rs.stats.converged) << "round " << round;
      for (uint32_t s = 0; s < n; ++s) {
        expect_enclosed(rs.values[s], r[s].infinite, r[s].value, sound(round, rel), worst.sound,
                        where("sound R", round, s));
        expect_bounds(rs, s, r[s].infinite, r[s].value, where("sound R", round, s));
      }
    }

    uint32_t k = std::uniform_int_distribution<uint32_t>(0, 12)(rng);
    std::vector<Q> b = ex::bounded_until(q, phi1, target, k, true);
    Solution bv = bounded_until(m, phi1, target, 0, k, Direction::Max, SolveOptions{});
    for (uint32_t s = 0; s < n; ++s) {
      double e = ex::nearest(b[s]);
      if (b[s] == 0) {
        EXPECT_EQ(bv.values[s], 0.0) << where("P<=k", round, s);
      }
      worst.bounded = std::max(worst.bounded, std::fabs(bv.values[s] - e));
      EXPECT_NEAR(bv.values[s], e, kSlack) << where("P<=k", round, s) << ", k " << k;
    }
  }
  worst.record();
  cases.expect_each(kMinCases);
}

TEST(ExactRational, MdpOptimaAndStrategiesMatchPolicyEnumeration) {
  std::mt19937 rng(5);
  Worst worst;
  uint64_t policies = 0;
  Cases cases;
  for (int round = 0; round < kMdpRounds; ++round) {
    uint32_t n = 3 + static_cast<uint32_t>(round % 4);  // 3..6 states, <= 3^6 = 729 policies
    ex::Shape shape = shape_of(round, n, 3);
    ex::Mdp q = ex::random_rational_mdp(rng, n, shape);
    model::Model m = ex::to_model(q, model::ModelType::Mdp);
    Bitset target = random_target(rng, n, round, shape);
    Bitset all(n, true);
    policies += ex::num_policies(q);
    ex::Optima opt = ex::optima(q, target);
    for (uint32_t s = 0; s < n; ++s) {
      if (target.test(s)) continue;
      const ex::Reward &lo = opt.rmin[s], &hi = opt.rmax[s];
      cases.add("0 < Pmax < 1", opt.pmax[s] > 0 && opt.pmax[s] < 1);
      cases.add("0 < Pmin < 1", opt.pmin[s] > 0 && opt.pmin[s] < 1);
      cases.add("Pmin < Pmax = 1 (Rmin < Rmax = infinity)", opt.pmin[s] < 1 && opt.pmax[s] == 1);
      cases.add("0 = Pmin < Pmax", opt.pmin[s] == 0 && opt.pmax[s] > 0);
      cases.add("Rmin = infinity", lo.infinite);
      cases.add("Rmin = 0", !lo.infinite && lo.value == 0);
      cases.add("0 < Rmin < Rmax < infinity",
                !lo.infinite && !hi.infinite && lo.value > 0 && lo.value < hi.value);
    }

    for (Direction dir : {Direction::Max, Direction::Min}) {
      bool max = dir == Direction::Max;
      const std::vector<Q>& p = max ? opt.pmax : opt.pmin;
      const std::vector<ex::Reward>& r = max ? opt.rmax : opt.rmin;
      const char* pn = max ? "Pmax" : "Pmin";
      const char* rn = max ? "Rmax" : "Rmin";

      SolveOptions vo = tight_vi(round);
      vo.produce_choices = true;
      Solution pv = until(m, all, target, dir, vo);
      Solution rv = reach_reward(m, m.rewards[0], target, dir, vo);
      Solution pd = until(m, all, target, dir, plain_default());
      ASSERT_TRUE(pv.stats.converged && rv.stats.converged) << "round " << round;
      for (uint32_t s = 0; s < n; ++s) {
        expect_prob(pv.values[s], p[s], worst.vi, where(pn, round, s));
        expect_reward(rv.values[s], r[s], worst.vi, where(rn, round, s));
        if (p[s] != 0 && p[s] != 1)
          worst.vi_default = std::max(worst.vi_default, rel_error(pd.values[s], ex::nearest(p[s])));
      }

      // The strategies, evaluated exactly, achieve the optima (to kViTol), and the
      // qualitative ones exactly: Pmax = 1 and Pmin = 0 where possible, Rmax = infinity.
      std::vector<Q> ps = ex::until(ex::induced(q, policy_of(pv)), all, target);
      std::vector<ex::Reward> rs = ex::reach_reward(ex::induced(q, policy_of(rv)), target);
      for (uint32_t s = 0; s < n; ++s) {
        double unused = 0;
        if (p[s] == 0 || p[s] == 1) {
          EXPECT_TRUE(ps[s] == p[s]) << where(pn, round, s) << " strategy: " << ps[s];
        } else {
          expect_prob(ex::nearest(ps[s]), p[s], unused, where(pn, round, s) + " strategy");
        }
        EXPECT_EQ(rs[s].infinite, r[s].infinite) << where(rn, round, s) << " strategy";
        if (!rs[s].infinite && !r[s].infinite)
          expect_reward(ex::nearest(rs[s].value), r[s], unused, where(rn, round, s) + " strategy");
      }

      for (bool rel : {true, false}) {
        Solution ii = until(m, all, target, dir, sound(round, rel));
        ASSERT_TRUE(ii.stats.converged) << pn << " round " << round;
        for (uint32_t s = 0; s < n; ++s) {
          expect_enclosed(ii.values[s], false, p[s], sound(round, rel), worst.sound,
                          where(pn, round, s) + " sound");
          expect_bounds(ii, s, false, p[s], where(pn, round, s) + " sound");
        }
      }
      for (bool rel : {true, false}) {
        Solution ri = reach_reward(m, m.rewards[0], target, dir, sound(round, rel));
        ASSERT_TRUE(ri.stats.converged) << rn << " round " << round;
        for (uint32_t s = 0; s < n; ++s) {
          expect_enclosed(ri.values[s], r[s].infinite, r[s].value, sound(round, rel), worst.sound,
                          where(rn, round, s) + " sound");
          expect_bounds(ri, s, r[s].infinite, r[s].value, where(rn, round, s) + " sound");
        }
      }

      uint32_t k = std::uniform_int_distribution<uint32_t>(0, 10)(rng);
      std::vector<Q> b = ex::bounded_until(q, all, target, k, max);
      Solution bv = bounded_until(m, all, target, 0, k, dir, SolveOptions{});
      for (uint32_t s = 0; s < n; ++s) {
        double e = ex::nearest(b[s]);
        if (b[s] == 0) {
          EXPECT_EQ(bv.values[s], 0.0) << where(pn, round, s) << "<=" << k;
        }
        worst.bounded = std::max(worst.bounded, std::fabs(bv.values[s] - e));
        EXPECT_NEAR(bv.values[s], e, kSlack) << where(pn, round, s) << "<=" << k;
      }
    }
  }
  testing::Test::RecordProperty("policies_enumerated", std::to_string(policies));
  cases.expect_each(kMinCases);
  worst.record();
}

// Two models from a longer run of the checks above (different seeds), on which --sound
// reachability rewards ran into max_iterations: the optimistic upper guess never verified,
// because hi <- F(hi) oscillated on a periodic cycle through states that earn nothing
// (4 <-> 5 below; 0 -> 2 -> 4 -> 0 in the MDP). Fixed in equations.cpp (guess_upper).
ex::Mdp rational(const std::vector<std::vector<ex::Dist>>& choices,
                 const std::vector<std::vector<Q>>& choice_rewards, std::vector<Q> state_rewards) {
  ex::Mdp m;
  m.state_reward = std::move(state_rewards);
  for (size_t s = 0; s < choices.size(); ++s) {
    m.choices.emplace_back();
    for (size_t j = 0; j < choices[s].size(); ++j)
      m.choices[s].push_back({choices[s][j], choice_rewards[s][j]});
  }
  return m;
}

void expect_sound_rewards(const ex::Mdp& q, model::ModelType type, const Bitset& target,
                          Direction dir, bool gauss_seidel) {
  model::Model m = ex::to_model(q, type);
  ex::Optima opt = ex::optima(q, target);
  const std::vector<ex::Reward>& exact = dir == Direction::Min ? opt.rmin : opt.rmax;
  SolveOptions o = sound(gauss_seidel ? 1 : 0, true);
  Solution r = reach_reward(m, m.rewards[0], target, dir, o);
  EXPECT_TRUE(r.stats.converged) << r.stats.iterations << " iterations";
  EXPECT_LT(r.stats.iterations, 1000u);
  double unused = 0;
  for (uint32_t s = 0; s < q.num_states(); ++s) {
    expect_enclosed(r.values[s], exact[s].infinite, exact[s].value, o, unused,
                    "state " + std::to_string(s));
    expect_bounds(r, s, exact[s].infinite, exact[s].value, "state " + std::to_string(s));
  }
}

TEST(ExactRational, SoundRewardsOnPeriodicZeroRewardCycles) {
  Q h(1, 2), one(1), zero(0);
  auto f = [](long a, long b) {
    Q q(a, b);
    q.canonicalize();
    return q;
  };
  ex::Mdp dtmc = rational({{{{0, f(1, 6)}, {1, f(1, 6)}, {2, f(2, 3)}}},
                           {{{3, one}}},
                           {{{3, f(6, 7)}, {4, f(1, 7)}}},
                           {{{0, h}, {4, f(1, 4)}, {5, f(1, 4)}}},
                           {{{5, f(9, 10)}, {6, f(1, 10)}}},
                           {{{4, f(5, 8)}, {6, f(3, 8)}}},
                           {{{6, one}}}},
                          {{zero}, {zero}, {h}, {f(3, 2)}, {h}, {zero}, {zero}},
                          {Q(2), zero, h, one, zero, zero, f(3, 2)});
  Bitset dtmc_target(7);
  dtmc_target.set(2);
  dtmc_target.set(6);
  expect_sound_rewards(dtmc, model::ModelType::Dtmc, dtmc_target, Direction::Min, true);

  ex::Mdp mdp = rational(
      {{{{2, f(3, 4)}, {3, f(1, 4)}}},
       {{{0, f(1, 9)}, {1, f(4, 9)}, {3, f(4, 9)}}, {{1, one}}, {{1, f(3, 7)}, {2, f(4, 7)}}},
       {{{3, f(1, 3)}, {4, f(2, 3)}}},
       {{{3, f(7, 9)}, {4, f(2, 9)}}, {{1, one}}},
       {{{4, one}}, {{0, one}}}},
      {{zero}, {zero, zero, zero}, {zero}, {zero, zero}, {Q(2), zero}},
      {f(3, 2), Q(2), zero, zero, zero});
  Bitset mdp_target(5);
  mdp_target.set(3);
  expect_sound_rewards(mdp, model::ModelType::Mdp, mdp_target, Direction::Min, false);
}

std::string dump(const ex::Mdp& q) {
  std::ostringstream os;
  for (uint32_t s = 0; s < q.num_states(); ++s) {
    os << "\n" << s << ":";
    for (const auto& [t, p] : q.choices[s][0].dist) os << " " << t << ":" << p;
  }
  return os.str();
}

// Steady state (issue 11): S=? and R[S] on random DTMCs against the exact long-run averages
// (stationary distributions by Gaussian elimination in rationals). The certified bounds
// must contain the exact value (kSlack for the doubles the model holds), be within the
// requested precision, and the direct path and the iterative path (Gauss-Seidel with an
// optimistic verification, forced by zero direct-solve limits) must both hold.
TEST(ExactRational, SteadyStateBoundsContainExactLongRunAverages) {
  std::mt19937 rng(1789);
  Cases cases;
  double worst_width = 0;
  for (int round = 0; round < 400; ++round) {
    uint32_t n = 2 + static_cast<uint32_t>(round % 11);  // 2..12 states
    ex::Shape shape;
    shape.absorbing = round % 5 == 4 ? 1 : 0;
    ex::Mdp q = ex::random_rational_mdp(rng, n, shape);
    model::Model m = ex::to_model(q, model::ModelType::Dtmc);
    // Values: the state rewards (R[S]) or an indicator (S=?), alternately.
    std::vector<Q> fq(n);
    std::vector<double> f(n);
    std::bernoulli_distribution in_phi(0.5);
    for (uint32_t s = 0; s < n; ++s) {
      fq[s] = round % 2 ? q.state_reward[s] : Q(in_phi(rng) ? 1 : 0);
      f[s] = ex::nearest(fq[s]);
    }
    std::vector<Q> exact = ex::steady_state(q, fq);
    auto bsccs = bottom_sccs(m.matrix);
    size_t largest = 0;
    for (const auto& b : bsccs) largest = std::max(largest, b.size());
    cases.add("BSCC of 4+ states", largest >= 4);
    cases.add("2+ BSCCs", bsccs.size() >= 2);
    for (uint32_t s = 0; s < n; ++s)
      cases.add("value strictly between 0 and max", exact[s] > 0 && ex::nearest(exact[s]) < 2);

    Solution sol = steady_state(m, f, SolveOptions{});
    ASSERT_TRUE(sol.stats.converged) << "round " << round;
    EXPECT_FALSE(sol.stats.unverified) << "round " << round;
    for (uint32_t s = 0; s < n; ++s) {
      expect_bounds(sol, s, false, exact[s], where("S", round, s));
      double half = std::max(sol.upper[s] - sol.values[s], sol.values[s] - sol.lower[s]);
      worst_width = std::max(worst_width, half / std::max(std::fabs(sol.values[s]), 1e-300));
      EXPECT_LE(half, 1e-6 * std::fabs(sol.values[s]) + 1e-300) << where("S width", round, s);
    }
    // Each BSCC on its own, both paths.
    for (const auto& b : bsccs) {
      for (bool direct : {true, false}) {
        DirectLimits limits;
        if (!direct) limits.max_entries = 0;
        BsccAverage a = bscc_average(m, b, f, SolveOptions{}, limits);
        std::string what = where(direct ? "BSCC direct" : "BSCC iterative", round, b[0]);
        EXPECT_FALSE(a.fallback) << what;
        EXPECT_TRUE(a.stats.converged) << what;
        double e = ex::nearest(exact[b[0]]);
        double slack = kSlack * std::max(1.0, std::fabs(e));
        EXPECT_LE(a.lower, e + slack) << what << ": lower " << a.lower << " above " << e;
        EXPECT_GE(a.upper, e - slack) << what << ": upper " << a.upper << " below " << e;
        EXPECT_LE(a.upper - a.lower, 2e-6 * std::fabs(e) + 1e-300) << what;
      }
    }
    // --plain-vi: Gauss-Seidel, no bound (at epsilon 1e-10, so that the transient part's
    // value iteration is close too).
    SolveOptions plain;
    plain.sound = false;
    plain.epsilon = 1e-10;
    Solution pv = steady_state(m, f, plain);
    EXPECT_TRUE(pv.stats.unverified);
    EXPECT_TRUE(pv.lower.empty());
    for (uint32_t s = 0; s < n; ++s)
      EXPECT_NEAR(pv.values[s], ex::nearest(exact[s]), 1e-6 * (1 + std::fabs(ex::nearest(exact[s]))))
          << where("S plain", round, s) << dump(q);  // dump: the model, for a reproduction
  }
  testing::Test::RecordProperty("worst_steady_relative_halfwidth", std::to_string(worst_width));
  cases.expect_each(kMinCases);
}

}  // namespace
}  // namespace recur::solve
