// The large-scale method against the exact search on random small problems: its lower
// bound never exceeds the optimum, its schedules are never better than the optimum (they
// pass check_schedule, so the complete search would have found them), it says optimal only
// at the optimum, and it proves infeasibility only where the complete search does.
#include "recur/plan/large_scale.h"

#include <gtest/gtest.h>

#include <random>

#include "random_plans.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/subgradient.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;

TEST(LargeScale, AgreesWithTheExactSearch) {
  std::mt19937 rng(7);
  int optimal_both = 0, infeasible_both = 0, bound_met = 0, compared = 0;
  for (int i = 0; i < 300; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, i % 2 ? 6 : 9);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    ASSERT_TRUE(exact.status == ExactStatus::Optimal || exact.status == ExactStatus::Infeasible);
    LargeScaleOptions lo;
    lo.time_limit_s = 5;
    lo.threads = 1;
    const LargeScaleResult ls = solve_large_scale(pb, lo);
    ++compared;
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
      EXPECT_GE(ls.schedule->energy, optimum);
      const auto again = scenario::check_schedule(pb, ls.schedule->place, ls.schedule->robot_omega,
                                                  ls.schedule->room_omega);
      EXPECT_TRUE(again.ok) << again.failure;
    }
    if (ls.status == ExactStatus::Optimal) {
      ASSERT_TRUE(ls.schedule);
      EXPECT_EQ(ls.schedule->energy, optimum);
      ++optimal_both;
    }
    bound_met += ls.lower_bound == optimum;
  }
  EXPECT_EQ(compared, 300);
  // coverage: the comparison is not vacuous
  EXPECT_GT(optimal_both, 60);
  EXPECT_GT(infeasible_both, 10);
  EXPECT_GT(bound_met, 60);
  RecordProperty("optimal_both", optimal_both);
  RecordProperty("infeasible_both", infeasible_both);
  RecordProperty("bound_met", bound_met);
}

// The subgradient bound (used on large floors only) is a lower bound too, and not a trivial
// one: on random problems it never exceeds the optimum and often comes close.
TEST(Subgradient, BoundNeverExceedsTheOptimum) {
  std::mt19937 rng(9);
  int compared = 0, positive = 0, traced = 0;
  for (int i = 0; i < 200; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, 8);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const RoomCover cover = cover_windows(pb);
    SubgradientOptions so;
    so.time_limit_s = 2;
    so.max_steps = 300;
    so.upper_bound = static_cast<double>(exact.schedule->energy);
    // The trace of improvements (bench/bound_bench.cpp) rises and ends at the bound (no
    // steps at all without windows).
    std::vector<std::pair<int, double>> trace;
    so.on_better = [&](int step, double value) { trace.emplace_back(step, value); };
    const SubgradientResult sg = subgradient_bound(pb, cover, so);
    EXPECT_LE(sg.bound, static_cast<double>(exact.schedule->energy) + 1e-6);
    ++compared;
    positive += sg.bound > 0.5;
    ASSERT_EQ(trace.empty(), sg.steps == 0);
    traced += !trace.empty();
    if (trace.empty()) continue;
    for (size_t t = 1; t < trace.size(); ++t) {
      EXPECT_GT(trace[t].first, trace[t - 1].first);
      EXPECT_GT(trace[t].second, trace[t - 1].second);
    }
    EXPECT_LE(trace.back().first, sg.steps);
    EXPECT_EQ(trace.back().second, sg.bound);
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(positive, 20);
  EXPECT_GT(traced, 20);
}

TEST(LargeScale, ARoomNoRobotCanReachIsExplained) {
  scenario::PlanProblem pb;
  pb.period = 6;
  pb.add_place("C1", true);
  pb.add_room("Near", 1, 4);
  pb.add_room("Far", 1, 3);
  pb.add_door("C1", "Near");
  pb.add_door("Near", "Far");
  pb.rooms[1].blocked_steps = {1, 2, 3, 4, 5};  // Far is in use all day but step 0
  pb.add_robot("B1", "C1", 6, 2, 1);
  const LargeScaleResult ls = solve_large_scale(pb, {});
  ASSERT_EQ(ls.status, ExactStatus::Infeasible) << ls.reason;
  ASSERT_FALSE(ls.blocking.empty());
  EXPECT_NE(ls.blocking.front().find("Far"), std::string::npos) << ls.blocking.front();
}

}  // namespace
}  // namespace recur::plan
