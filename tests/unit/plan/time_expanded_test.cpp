// The time-expanded MILP against the exact search on random small problems: with no budget CBC
// finishes, and then its optimum is the exact optimum and its infeasibility the exact search's
// (the MILP is exact for the integer model, time_expanded.h); the battery budget never claims
// more steps away than an optimal schedule of a feasible problem spends; and the exact search
// started from an incumbent keeps the optimum.
#include "recur/plan/time_expanded.h"

#include <gtest/gtest.h>

#include <random>

#include "random_plans.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;

TEST(TimeExpanded, AgreesWithTheExactSearch) {
  std::mt19937 rng(11);
  int optimal = 0, infeasible = 0;
  for (int i = 0; i < 60; ++i) {
    scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, i % 2 ? 6 : 9);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    ASSERT_TRUE(exact.status == ExactStatus::Optimal || exact.status == ExactStatus::Infeasible);
    TimeExpandedOptions o;
    o.visit_cuts = i % 3 != 0;
    const TimeExpandedResult te = solve_time_expanded(pb, o);
    if (exact.status == ExactStatus::Infeasible) {
      EXPECT_EQ(te.status, ExactStatus::Infeasible);
      EXPECT_FALSE(te.schedule.has_value());
      infeasible += te.status == ExactStatus::Infeasible;
      continue;
    }
    ASSERT_EQ(te.status, ExactStatus::Optimal) << te.reason;
    ASSERT_TRUE(te.schedule);
    EXPECT_EQ(te.schedule->energy, exact.schedule->energy);
    EXPECT_EQ(te.lower_bound, exact.schedule->energy);
    // A feasible problem's batteries never block it.
    EXPECT_TRUE(battery_budget(pb, 0).empty());
    // The exact search from the MILP's schedule proves it optimal (or finds an equal one).
    scenario::ExactOptions eo;
    eo.threads = 1;
    eo.incumbent = te.schedule;
    const scenario::ExactResult again = scenario::solve_exact(pb, eo);
    EXPECT_EQ(again.status, ExactStatus::Optimal);
    ASSERT_TRUE(again.schedule);
    EXPECT_EQ(again.schedule->energy, exact.schedule->energy);
    ++optimal;
  }
  EXPECT_GT(optimal, 10);
  EXPECT_GT(infeasible, 3);
}

// Feasibility only: any schedule it returns passes the independent check.
TEST(TimeExpanded, FeasibilityOnlyGivesCheckedSchedules) {
  std::mt19937 rng(5);
  for (int i = 0; i < 20; ++i) {
    scenario::PlanProblem pb = testing::plan_of(rng, 2, 6);
    TimeExpandedOptions o;
    o.energy = false;
    const TimeExpandedResult te = solve_time_expanded(pb, o);
    if (!te.schedule) continue;
    const auto check = scenario::check_schedule(pb, te.schedule->place, te.schedule->robot_omega,
                                                te.schedule->room_omega);
    EXPECT_TRUE(check.ok) << check.failure;
  }
}

}  // namespace
}  // namespace recur::plan
