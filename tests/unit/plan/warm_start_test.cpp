// The subgradient's warm start (warm_start.h): the bound from the parts' multipliers, and
// from wherever the subgradient goes on from them, never exceeds the exact optimum; and the
// subgradient really starts at the multipliers it is given.
#include "recur/plan/warm_start.h"

#include <gtest/gtest.h>

#include <random>

#include "random_plans.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/patrol.h"
#include "recur/plan/subgradient.h"
#include "recur/plan/visit_cuts.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;

TEST(WarmStart, BoundFromThePartsNeverExceedsTheOptimum) {
  std::mt19937 rng(17);
  int compared = 0, start_positive = 0;
  for (int i = 0; i < 200; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 2 + i % 2, 8);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const double optimum = static_cast<double>(exact.schedule->energy);
    const RoomCover cover = cover_windows(pb);
    const std::vector<VisitCut> cuts = visit_cuts(pb, cover);
    const PatrolPlan patrol = patrol_schedule(pb, cover);
    // The patrols' energies steer each part where they exist; the optimum otherwise (any
    // target gives valid multipliers).
    std::vector<double> upper(pb.robots.size(), optimum);
    if (patrol.paths)
      for (size_t r = 0; r < upper.size(); ++r)
        upper[r] = static_cast<double>((*patrol.paths)[r].energy);
    WarmStartOptions wo;
    wo.max_steps = 100;
    const std::vector<double> start = part_multipliers(pb, cover, cuts, patrol.owner, upper, wo);
    ASSERT_EQ(start.size(), cover.windows.size() + cuts.size());
    SubgradientOptions so;
    so.cuts = cuts;
    so.start = start;
    so.upper_bound = optimum;
    so.max_steps = 1;  // the start's own Lagrangian value
    const SubgradientResult at_start = subgradient_bound(pb, cover, so);
    EXPECT_LE(at_start.bound, optimum + 1e-6);
    so.max_steps = 200;
    const SubgradientResult after = subgradient_bound(pb, cover, so);
    EXPECT_LE(after.bound, optimum + 1e-6);
    EXPECT_GE(after.bound, at_start.bound);
    ++compared;
    start_positive += at_start.bound > 0.5 ? 1 : 0;
  }
  EXPECT_GT(compared, 40);
  // Not a trivial start: the parts' multipliers alone are a positive bound on many problems.
  EXPECT_GT(start_positive, 20);
}

TEST(WarmStart, SubgradientStartsAtTheGivenMultipliers) {
  std::mt19937 rng(23);
  int resumed = 0;
  for (int i = 0; i < 60; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, 8);
    SCOPED_TRACE("instance " + std::to_string(i));
    const RoomCover cover = cover_windows(pb);
    SubgradientOptions so;
    so.cuts = visit_cuts(pb, cover);
    so.upper_bound = 1000;
    so.max_steps = 60;
    const SubgradientResult first = subgradient_bound(pb, cover, so);
    if (first.steps == 0) continue;
    ASSERT_EQ(first.multipliers.size(), cover.windows.size() + so.cuts.size());
    // One step from the best multipliers is worth exactly the best value.
    so.start = first.multipliers;
    so.max_steps = 1;
    const SubgradientResult again = subgradient_bound(pb, cover, so);
    EXPECT_NEAR(again.bound, first.bound, 1e-9);
    resumed += first.bound > 0.5 ? 1 : 0;
  }
  EXPECT_GT(resumed, 10);
}

}  // namespace
}  // namespace recur::plan
