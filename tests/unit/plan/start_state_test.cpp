// The large-scale method from a start state (PlanProblem::initial, replanning) against the
// exact search from the same state, on random small problems both finish: its lower bound
// never exceeds the optimum, its schedules are never better than the optimum and pass
// check_schedule from the start state, it says optimal only at the optimum, and it proves
// infeasibility only where the complete search finds no schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "random_plans.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/large_scale.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;
using scenario::PlanProblem;
using scenario::PlanStart;

bool in(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// A random problem with a random start state: every ω fixed, robots on distinct places with
// charges 1..capacity, rooms below their thresholds, sometimes a closed place (a robot down).
PlanProblem random_start_problem(std::mt19937& rng, int robots) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  PlanProblem pb = testing::plan_of(rng, robots, robots == 1 ? 10 : 7);
  PlanStart st;
  st.step = pick(0, pb.period - 1);
  const int n = static_cast<int>(pb.places.size());
  for (scenario::PlanRobot& b : pb.robots) {
    if (!b.omega) b.omega = pick(1, b.capacity);
    int p = pick(0, n - 1);
    while (in(st.place, p)) p = (p + 1) % n;
    st.place.push_back(p);
    st.charge.push_back(pick(1, b.capacity));
  }
  for (scenario::PlanRoom& room : pb.rooms) {
    if (!room.omega) room.omega = pick(0, room.threshold - 1);
    st.contamination.push_back(pick(0, room.threshold - 1));
  }
  if (pick(0, 2) == 0) {
    const int p = pick(0, n - 1);
    if (!in(st.place, p)) st.closed.push_back(p);
  }
  pb.initial = st;
  return pb;
}

TEST(LargeScaleStartState, AgreesWithTheExactSearch) {
  std::mt19937 rng(11);
  int optimal_both = 0, infeasible_both = 0, with_schedule = 0, closed_kept = 0;
  for (int i = 0; i < 600; ++i) {
    const PlanProblem pb = random_start_problem(rng, 1 + i % 2);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    ASSERT_TRUE(exact.status == ExactStatus::Optimal || exact.status == ExactStatus::Infeasible);
    LargeScaleOptions lo;
    lo.time_limit_s = 5;
    lo.threads = 1;
    const LargeScaleResult ls = solve_large_scale(pb, lo);
    if (exact.status == ExactStatus::Infeasible) {
      EXPECT_FALSE(ls.schedule.has_value());
      EXPECT_NE(ls.status, ExactStatus::Optimal);
      infeasible_both += ls.status == ExactStatus::Infeasible;
      continue;
    }
    const int64_t optimum = exact.schedule->energy;
    EXPECT_NE(ls.status, ExactStatus::Infeasible) << ls.reason;
    EXPECT_LE(ls.lower_bound, optimum);
    if (ls.schedule) {
      ++with_schedule;
      closed_kept += !pb.initial->closed.empty();
      EXPECT_GE(ls.schedule->energy, optimum);
      EXPECT_EQ(static_cast<int>(ls.schedule->place.size()), pb.period - pb.initial->step + 1);
      const auto again = scenario::check_schedule(pb, ls.schedule->place, ls.schedule->robot_omega,
                                                  ls.schedule->room_omega);
      EXPECT_TRUE(again.ok) << again.failure;
      EXPECT_EQ(again.trajectory.energy, ls.schedule->energy);
    }
    if (ls.status == ExactStatus::Optimal) {
      ASSERT_TRUE(ls.schedule);
      EXPECT_EQ(ls.schedule->energy, optimum);
      ++optimal_both;
    }
  }
  // coverage: the comparison is not vacuous
  EXPECT_GT(optimal_both, 60);
  EXPECT_GT(infeasible_both, 20);
  EXPECT_GT(closed_kept, 4);
  RecordProperty("optimal_both", optimal_both);
  RecordProperty("infeasible_both", infeasible_both);
  RecordProperty("with_schedule", with_schedule);
}

// The caller's schedule is a starting point when it keeps the requirements (the exact
// optimum given as candidate comes back with its energy) and is ignored when it does not.
TEST(LargeScaleStartState, UsesAValidCandidateOnly) {
  std::mt19937 rng(5);
  int used = 0;
  for (int i = 0; i < 200; ++i) {
    const PlanProblem pb = random_start_problem(rng, 2);
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    SCOPED_TRACE("instance " + std::to_string(i));
    LargeScaleOptions lo;
    lo.time_limit_s = 0.3;
    lo.threads = 1;
    lo.candidate = exact.schedule->place;
    const LargeScaleResult good = solve_large_scale(pb, lo);
    ASSERT_TRUE(good.schedule);
    EXPECT_EQ(good.schedule->energy, exact.schedule->energy);
    ++used;
    // Every robot jumps to robot 0's start place at the last step: never a schedule.
    auto bad = exact.schedule->place;
    for (int& p : bad.back()) p = bad.front().front();
    lo.candidate = bad;
    const LargeScaleResult ignored = solve_large_scale(pb, lo);
    if (ignored.schedule) {
      const auto again = scenario::check_schedule(
          pb, ignored.schedule->place, ignored.schedule->robot_omega, ignored.schedule->room_omega);
      EXPECT_TRUE(again.ok) << again.failure;
    }
  }
  EXPECT_GT(used, 15);
}

// The windows from a start state: a room at contamination c at step t0 needs its first visit
// by the step its contamination would reach the threshold; a closed room that would need one
// cannot be kept.
TEST(LargeScaleStartState, FirstWindowIsShorterAndClosedRoomsBreak) {
  PlanProblem pb;
  pb.period = 12;
  pb.add_place("C1", true);
  pb.add_place("R1", false);
  pb.add_place("R2", false);
  pb.add_door("C1", "R1");
  pb.add_door("R1", "R2");
  pb.add_room("R1", 1, 6, 5);
  pb.add_room("R2", 1, 6, 5);
  pb.add_robot("B1", "C1", 6, 2, 1, 3);
  PlanStart st;
  st.step = 4;
  st.place = {0};
  st.charge = {4};
  st.contamination = {3, 0};
  pb.initial = st;
  const RoomCover cover = cover_windows(pb);
  ASSERT_TRUE(cover.impossible.empty());
  // R1: 3 at step 4 reaches 6 at step 7, so a visit is due in steps 5..7.
  ASSERT_FALSE(cover.windows.empty());
  EXPECT_EQ(cover.windows.front().room, 0);
  EXPECT_EQ(cover.windows.front().steps, (std::vector<int>{5, 6, 7}));
  for (const CoverWindow& w : cover.windows) EXPECT_GE(w.steps.front(), 5);
  pb.initial->closed = {1};  // a robot down in R1
  const RoomCover closed = cover_windows(pb);
  ASSERT_EQ(closed.impossible.size(), 1u);
  ASSERT_EQ(closed.impossible_at.size(), 1u);
  EXPECT_EQ(closed.impossible_at.front().room, 0);
  EXPECT_EQ(closed.impossible_at.front().step, 7);
  EXPECT_TRUE(closed.impossible_at.front().alone);
  const LargeScaleResult ls = solve_large_scale(pb);
  EXPECT_EQ(ls.status, ExactStatus::Infeasible);
  EXPECT_EQ(ls.blocking_at.size(), ls.blocking.size());
}

}  // namespace
}  // namespace recur::plan
