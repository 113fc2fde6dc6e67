// solve_lp and exact_vertex on LPs whose optima are known exactly.
#include <gtest/gtest.h>

#include "recur/lp/linear_program.h"

namespace recur::lp {
namespace {

// min -x - y  s.t.  0.6 x + 0.5 y <= 0.52,  x + y = 1,  x, y >= 0: the optimum is any point
// of the feasible segment, value -1.
LinearProgram segment(double cap) {
  LinearProgram p;
  const int r0 = p.add_row(-kInfinity, cap);
  const int r1 = p.add_row(1, 1);
  p.add_column({-1, 0, kInfinity, false, {r0, r1}, {0.6, 1}});
  p.add_column({-1, 0, kInfinity, false, {r0, r1}, {0.5, 1}});
  return p;
}

TEST(ExactVertex, FeasibleOptimalVertex) {
  LinearProgram p = segment(0.52);
  LpSolution s = solve_lp(p);
  ASSERT_EQ(s.status, Status::Optimal);
  EXPECT_NEAR(s.objective, -1, 1e-9);
  auto v = exact_vertex(p, s);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->feasible);
  EXPECT_TRUE(v->optimal);
  EXPECT_EQ(v->objective_sign, -1);
}

// max t  s.t.  0.6 x + 0.5 y >= 0.52 + t,  x + y = 1 (x = 0.2 gives t = 0 exactly in decimal,
// though not in binary floating point).
TEST(ExactVertex, DecidesTheSignOfATightMargin) {
  LinearProgram p;
  const int r0 = p.add_row(0.52, kInfinity);
  const int r1 = p.add_row(1, 1);
  const int r2 = p.add_row(-kInfinity, 0.2);  // x <= 0.2
  p.add_column({0, 0, kInfinity, false, {r0, r1, r2}, {0.6, 1, 1}});
  p.add_column({0, 0, kInfinity, false, {r0, r1}, {0.5, 1}});
  p.add_column({-1, -kInfinity, 1, false, {r0}, {-1}});
  LpSolution s = solve_lp(p);
  ASSERT_EQ(s.status, Status::Optimal);
  auto v = exact_vertex(p, s);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->feasible);
  EXPECT_TRUE(v->optimal);
  EXPECT_EQ(v->objective_sign, 0);
}

TEST(ExactVertex, RepeatedRowsAreSummed) {
  LinearProgram p;
  const int r = p.add_row(1, 1);
  p.add_column({1, 0, kInfinity, false, {r, r}, {1, -0.5}});  // 0.5 x = 1
  LpSolution s = solve_lp(p);
  ASSERT_EQ(s.status, Status::Optimal);
  EXPECT_NEAR(s.primal[0], 2, 1e-12);
  auto v = exact_vertex(p, s);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->feasible);
  EXPECT_EQ(v->objective_sign, 1);
  EXPECT_DOUBLE_EQ(v->objective, 2);
}

}  // namespace
}  // namespace recur::lp
