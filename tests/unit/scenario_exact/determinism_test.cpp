// The exact search gives the same schedule for the same problem whatever the number of
// threads and however they are scheduled: several schedules often share the least energy,
// and the one returned must not depend on which thread reached a state first.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/example_problems.h"
#include "support/random_plan.h"

namespace recur::scenario {
namespace {

// Solves `pb` with 1 thread and then with 2, 3 and 4 (twice each: the threads' timing
// differs between runs) and expects the same status, energy and schedule every time.
void expect_same_for_any_threads(const PlanProblem& pb, ExactOptions opt,
                                 const std::vector<int>& thread_counts = {2, 3, 4}) {
  opt.threads = 1;
  const ExactResult one = solve_exact(pb, opt);
  for (int threads : thread_counts)
    for (int run = 0; run < 2; ++run) {
      SCOPED_TRACE(std::to_string(threads) + " threads, run " + std::to_string(run));
      opt.threads = threads;
      const ExactResult many = solve_exact(pb, opt);
      ASSERT_EQ(many.status, one.status) << many.reason;
      ASSERT_EQ(many.schedule.has_value(), one.schedule.has_value());
      if (!one.schedule) continue;
      EXPECT_EQ(many.schedule->energy, one.schedule->energy);
      EXPECT_EQ(many.schedule->place, one.schedule->place);
      EXPECT_EQ(many.schedule->robot_omega, one.schedule->robot_omega);
      EXPECT_EQ(many.schedule->room_omega, one.schedule->room_omega);
    }
}

TEST(ExactDeterminism, CaseStudyBuildingsGiveOneScheduleForAnyThreads) {
  expect_same_for_any_threads(two_robot_building(), {});
  expect_same_for_any_threads(reduced_building(4), {});
  ExactOptions correct;
  correct.room_recurrence = false;
  expect_same_for_any_threads(reduced_building(3), correct);
  // Layers of tens of thousands of states: every thread takes part in every layer.
  expect_same_for_any_threads(scaled_3r11(), {}, {2});
}

TEST(ExactDeterminism, NarrowBeamAndFeasibilityPassGiveOneScheduleForAnyThreads) {
  ExactOptions opt;
  opt.beam_width = 5;  // many states share the beam's cut-off bound
  expect_same_for_any_threads(two_robot_building(), opt);
  opt.beam_width = 0;  // no incumbent: the feasibility pass, whose dominance ignores energy
  expect_same_for_any_threads(two_robot_building(), opt);
  opt.feasibility_only = true;
  expect_same_for_any_threads(two_robot_building(), opt);
}

TEST(ExactDeterminism, RandomProblemsGiveOneScheduleForAnyThreads) {
  std::mt19937 rng(17);
  testing::RandomPlanShape shape;
  shape.max_period = 10;
  shape.max_rooms = 4;
  int with_schedule = 0;
  for (int i = 0; i < 40; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = testing::random_plan(rng, 1 + i % 2, shape);
    ExactOptions opt;
    opt.beam_width = i % 3 == 0 ? 0 : 3;
    opt.interchangeable = i % 4 == 1 && pb.robots.size() == 2;
    const ExactResult r = solve_exact(pb, opt);
    with_schedule += r.schedule.has_value();
    expect_same_for_any_threads(pb, opt);
  }
  EXPECT_GT(with_schedule, 10);  // the sample has schedules to compare
}

}  // namespace
}  // namespace recur::scenario
