// recur's exact solver (src/recur/solve/exact, check --exact) against the independent
// rational reference of exact_rational.h (textbook Gaussian elimination and, for MDPs, the
// enumeration of every memoryless policy): on random small DTMCs and MDPs the values must be
// equal as rationals, not merely close.
#include "recur/solve/exact/exact_solve.h"

#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "recur/base/error.h"
#include "unit/solve/exact_rational.h"
#include "unit/solve/rational_models.h"

namespace recur {
// gtest prints a Rational as its fraction.
inline void PrintTo(const Rational& r, std::ostream* os) { *os << r.to_string(); }
}  // namespace recur

namespace recur::solve::exact {
namespace {

namespace ex = recur::test::exact;

// GMP's mpq_class and recur's Rational meet through their decimal fractions.
Rational to_rational(const ex::Q& q) { return *Rational::parse(q.get_str()); }

// The exact probabilities and rewards of `q` laid out as recur's model `m` (built from q).
model::ExactModel exact_of(const ex::Mdp& q, const model::Model& m) {
  model::ExactModel e;
  e.rewards.resize(1);
  e.rewards[0].state.resize(q.num_states());
  const auto& mx = m.matrix;
  for (uint32_t s = 0; s < q.num_states(); ++s) {
    e.rewards[0].state[s] = to_rational(q.state_reward[s]);
    for (uint32_t c = 0; c < mx.num_choices(s); ++c) {
      const ex::Choice& ch = q.choices[s][c];
      e.rewards[0].choice.push_back(to_rational(ch.reward));
      for (uint32_t t : mx.row_cols(mx.first_row(s) + c)) {
        Rational p;
        for (const auto& [succ, pq] : ch.dist)
          if (succ == t) p += to_rational(pq);
        e.probs.push_back(p);
      }
    }
  }
  return e;
}

Bitset random_target(std::mt19937& rng, uint32_t n, bool progress) {
  Bitset t(n);
  t.set(progress ? n - 1 : std::uniform_int_distribution<uint32_t>(0, n - 1)(rng));
  std::bernoulli_distribution extra(0.15);
  for (uint32_t s = 0; s < n; ++s)
    if (extra(rng)) t.set(s);
  return t;
}

ex::Shape shape_of(int round, uint32_t n, uint32_t max_choices) {
  ex::Shape shape;
  shape.max_choices = max_choices;
  shape.progress = round % 4 == 3;
  shape.absorbing =
      shape.progress ? 1 : std::min<uint32_t>(static_cast<uint32_t>(round % 3), n - 1);
  return shape;
}

void expect_reward(const Values& v, uint32_t s, const ex::Reward& want, const std::string& where) {
  ASSERT_EQ(v.infinite.test(s), want.infinite) << where;
  if (!want.infinite) {
    EXPECT_EQ(v.value[s], to_rational(want.value)) << where;
  }
}

TEST(ExactSolve, RandomDtmcsEqualGaussianElimination) {
  std::mt19937 rng(20261216);
  int nontrivial = 0;
  for (int round = 0; round < 300; ++round) {
    const uint32_t n = 2 + static_cast<uint32_t>(round % 9);  // 2..10 states
    ex::Shape shape = shape_of(round, n, 1);
    ex::Mdp q = ex::random_rational_mdp(rng, n, shape);
    model::Model m = ex::to_model(q, model::ModelType::Dtmc);
    model::ExactModel e = exact_of(q, m);
    ExactView view{m, e};
    Bitset target = random_target(rng, n, shape.progress);
    Bitset phi1(n, true);
    if (round % 3 == 0) phi1.reset(std::uniform_int_distribution<uint32_t>(0, n - 1)(rng));
    const std::string where = "round " + std::to_string(round);

    std::vector<ex::Q> p = ex::until(q, phi1, target);
    QVec got = until(view, phi1, target, Direction::Max);
    for (uint32_t s = 0; s < n; ++s) {
      EXPECT_EQ(got[s], to_rational(p[s])) << where << " state " << s;
      if (sgn(p[s]) > 0 && cmp(p[s], 1) < 0) ++nontrivial;
    }
    std::vector<ex::Reward> r = ex::reach_reward(q, target);
    Values rv = reach_reward(view, e.rewards[0].state, e.rewards[0].choice, target, Direction::Min);
    for (uint32_t s = 0; s < n; ++s)
      expect_reward(rv, s, r[s], where + " R state " + std::to_string(s));
    const uint32_t k = std::uniform_int_distribution<uint32_t>(0, 8)(rng);
    std::vector<ex::Q> b = ex::bounded_until(q, phi1, target, k, true);
    QVec bv = bounded_until(view, phi1, target, k, Direction::Max);
    for (uint32_t s = 0; s < n; ++s) EXPECT_EQ(bv[s], to_rational(b[s])) << where << " P<=" << k;
  }
  EXPECT_GT(nontrivial, 100);  // the rounds exercise the linear solve, not only graph cases
}

TEST(ExactSolve, RandomMdpsEqualPolicyEnumeration) {
  std::mt19937 rng(1216);
  int strict = 0;
  for (int round = 0; round < 300; ++round) {
    const uint32_t n = 3 + static_cast<uint32_t>(round % 4);  // 3..6 states
    ex::Shape shape = shape_of(round, n, 3);
    ex::Mdp q = ex::random_rational_mdp(rng, n, shape);
    model::Model m = ex::to_model(q, model::ModelType::Mdp);
    model::ExactModel e = exact_of(q, m);
    ExactView view{m, e};
    Bitset target = random_target(rng, n, shape.progress);
    Bitset all(n, true);
    ex::Optima opt = ex::optima(q, target);
    const std::string where = "round " + std::to_string(round);
    QVec pmin = until(view, all, target, Direction::Min),
         pmax = until(view, all, target, Direction::Max);
    for (uint32_t s = 0; s < n; ++s) {
      EXPECT_EQ(pmin[s], to_rational(opt.pmin[s])) << where << " Pmin state " << s;
      EXPECT_EQ(pmax[s], to_rational(opt.pmax[s])) << where << " Pmax state " << s;
      strict += opt.pmin[s] < opt.pmax[s];
    }
    Values rmax =
        reach_reward(view, e.rewards[0].state, e.rewards[0].choice, target, Direction::Max);
    for (uint32_t s = 0; s < n; ++s)
      expect_reward(rmax, s, opt.rmax[s], where + " Rmax state " + std::to_string(s));
    try {
      Values rmin =
          reach_reward(view, e.rewards[0].state, e.rewards[0].choice, target, Direction::Min);
      for (uint32_t s = 0; s < n; ++s)
        expect_reward(rmin, s, opt.rmin[s], where + " Rmin state " + std::to_string(s));
    } catch (const Error& err) {
      ADD_FAILURE() << where << ": Rmin: " << err.what();
    }
    const uint32_t k = std::uniform_int_distribution<uint32_t>(0, 6)(rng);
    for (bool max : {false, true}) {
      std::vector<ex::Q> b = ex::bounded_until(q, all, target, k, max);
      QVec bv = bounded_until(view, all, target, k, max ? Direction::Max : Direction::Min);
      for (uint32_t s = 0; s < n; ++s) EXPECT_EQ(bv[s], to_rational(b[s])) << where << " P<=" << k;
    }
  }
  EXPECT_GT(strict, 100);
}

// s0: a = 1/2 goal + 1/2 s1, b = 1/4 goal + 3/4 fail; s1: c = 1/3 goal + 2/3 fail, d = back
// to s0. By hand: Pmax(s0) = 1 (a, d forever), Pmin(s0) = 1/4 (b), Pmin(s1) = 1/4 (d, b);
// one reward per step: Rmin(s0) = 3 (x0 = 1 + x1/2, x1 = 1 + x0), Rmax(s0) = Infinity
// (b misses the goal with probability 3/4); P(X goal) max 1/2, min 1/4; P(F<=2 goal) max
// from s0 = 1/2 + 1/2 * 1/3 = 2/3.
TEST(ExactSolve, HandSolvedMdp) {
  model::Model m;
  m.type = model::ModelType::Mdp;
  auto& mx = m.matrix;
  model::ExactModel e;
  auto row = [&](const std::vector<std::pair<uint32_t, Rational>>& d) {
    for (const auto& [t, p] : d) {
      mx.cols.push_back(t);
      mx.vals.push_back(p.to_double());
      e.probs.push_back(p);
    }
    mx.close_row();
  };
  row({{1, Rational(1, 2)}, {2, Rational(1, 2)}});  // s0 a (s1 = 1, goal = 2, fail = 3)
  row({{2, Rational(1, 4)}, {3, Rational(3, 4)}});  // s0 b
  mx.group_start.push_back(2);
  row({{2, Rational(1, 3)}, {3, Rational(2, 3)}});  // s1 c
  row({{0, Rational(1)}});                          // s1 d
  mx.group_start.push_back(4);
  row({{2, Rational(1)}});
  mx.group_start.push_back(5);
  row({{3, Rational(1)}});
  mx.group_start.push_back(6);
  m.initial_states = {0};
  ExactView v{m, e};
  Bitset all(4, true), goal(4);
  goal.set(2);
  EXPECT_EQ(until(v, all, goal, Direction::Max)[0], Rational(1));
  EXPECT_EQ(until(v, all, goal, Direction::Min)[0], Rational(1, 4));
  EXPECT_EQ(until(v, all, goal, Direction::Min)[1], Rational(1, 4));
  QVec step(4, Rational(1)), none;
  Values rmin = reach_reward(v, step, none, goal, Direction::Min);
  EXPECT_FALSE(rmin.infinite.test(0));
  EXPECT_EQ(rmin.value[0], Rational(3));
  EXPECT_EQ(rmin.value[1], Rational(4));
  EXPECT_TRUE(reach_reward(v, step, none, goal, Direction::Max).infinite.test(0));
  EXPECT_EQ(next(v, goal, Direction::Max)[0], Rational(1, 2));
  EXPECT_EQ(next(v, goal, Direction::Min)[0], Rational(1, 4));
  EXPECT_EQ(bounded_until(v, all, goal, 2, Direction::Max)[0], Rational(2, 3));
  // Rewards in s0 and s1 only: C<=3 min = 1 (b, then fail); max = 1 + 1/2 * (1 + 1) = 2
  // (a, then d, then anything); I=1 of the indicator of s1: max 1/2 (a), min 0 (b).
  QVec busy{Rational(1), Rational(1), Rational(0), Rational(0)};
  EXPECT_EQ(cumulative_reward(v, busy, none, 3, Direction::Min)[0], Rational(1));
  EXPECT_EQ(cumulative_reward(v, busy, none, 3, Direction::Max)[0], Rational(2));
  QVec at_s1{Rational(0), Rational(1), Rational(0), Rational(0)};
  EXPECT_EQ(instantaneous_reward(v, at_s1, 1, Direction::Max)[0], Rational(1, 2));
  EXPECT_EQ(instantaneous_reward(v, at_s1, 1, Direction::Min)[0], Rational(0));
}

TEST(ExactSolve, SingularSystemIsReportedNotGuessed) {
  std::vector<QRow> rows(2);
  rows[0][1] = Rational(1);
  rows[1][0] = Rational(1);  // x0 = x1, x1 = x0: no unique solution
  EXPECT_THROW(solve_fixed_point(rows, QVec(2)), Error);
  std::vector<QRow> ok(2);
  ok[0][0] = Rational(1, 2);
  ok[0][1] = Rational(1, 4);
  ok[1][0] = Rational(1, 3);  // x0 = 1 + x0/2 + x1/4, x1 = x0/3 -> x0 = 12/5, x1 = 4/5
  QVec x = solve_fixed_point(ok, {Rational(1), Rational(0)});
  EXPECT_EQ(x[0], Rational(12, 5));
  EXPECT_EQ(x[1], Rational(4, 5));
}

}  // namespace
}  // namespace recur::solve::exact
