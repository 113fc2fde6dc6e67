// The pair neighbourhood (neighbourhood.h) on random small problems, from the patrols: what it
// returns is a schedule (check_schedule accepts it), never worse than its start and never
// better than the exact optimum; every schedule it hands to the caller is one too; and it
// does improve some starts, so the comparison is not vacuous.
#include "recur/plan/neighbourhood.h"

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

scenario::ScheduleCheck check_paths(const scenario::PlanProblem& pb,
                                    const std::vector<RobotPath>& paths) {
  const int T = pb.period;
  std::vector<std::vector<int>> place(T + 1, std::vector<int>(paths.size()));
  std::vector<int> robot_omega;
  for (size_t r = 0; r < paths.size(); ++r) {
    for (int t = 0; t <= T; ++t) place[t][r] = paths[r].place[t];
    robot_omega.push_back(paths[r].start_charge);
  }
  return scenario::check_schedule(pb, place, robot_omega, room_omega_of(pb, place, true));
}

TEST(Neighbourhood, ImprovesPatrolsIntoSchedulesNoBetterThanTheOptimum) {
  std::mt19937 rng(23);
  int compared = 0, gap = 0, improved = 0, offered = 0;
  for (int i = 0; i < 400; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 2 + i % 2, 8);
    SCOPED_TRACE("instance " + std::to_string(i));
    const RoomCover cover = cover_windows(pb);
    if (!cover.impossible.empty()) continue;
    const PatrolPlan patrol = patrol_schedule(pb, cover);
    if (!patrol.paths) continue;
    const scenario::ExactResult exact = testing::exact_of(pb);
    ASSERT_EQ(exact.status, ExactStatus::Optimal);  // the patrols are a schedule
    const int64_t optimum = exact.schedule->energy;
    int64_t start = 0;
    for (const RobotPath& p : *patrol.paths) start += p.energy;
    const std::vector<VisitCut> cuts = visit_cuts(pb, cover);
    // Multipliers to start from, as the large-scale method passes them.
    SubgradientOptions so;
    so.cuts = cuts;
    so.upper_bound = static_cast<double>(start);
    so.max_steps = 100;
    NeighbourhoodOptions no;
    no.time_limit_s = 10;
    no.cuts = cuts;
    no.start = subgradient_bound(pb, cover, so).multipliers;
    no.steps = 30;
    int64_t last = start;
    no.accept = [&](const std::vector<RobotPath>& next) {
      ++offered;
      const scenario::ScheduleCheck check = check_paths(pb, next);
      EXPECT_TRUE(check.ok) << check.failure;
      int64_t energy = 0;
      for (const RobotPath& p : next) energy += p.energy;
      EXPECT_EQ(check.trajectory.energy, energy);
      EXPECT_LT(energy, last);
      last = energy;
      return check.ok;
    };
    const NeighbourhoodResult nb = improve_by_pairs(pb, cover, *patrol.paths, no);
    const scenario::ScheduleCheck check = check_paths(pb, nb.paths);
    ASSERT_TRUE(check.ok) << check.failure;
    EXPECT_EQ(check.trajectory.energy, nb.energy);
    EXPECT_LE(nb.energy, start);
    EXPECT_GE(nb.energy, optimum);
    ++compared;
    improved += nb.energy < start;
    gap += start > optimum;
  }
  // The patrols are optimal on most small problems; the search must improve some of the
  // others (on seed 23 it improves 3 of the 4 of the first 200 with a gap).
  EXPECT_GT(compared, 80);
  EXPECT_GT(gap, 3);
  EXPECT_GE(improved, 2);
  EXPECT_GE(offered, improved);
}

}  // namespace
}  // namespace recur::plan
