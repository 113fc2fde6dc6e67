// Visit cuts: the pattern programme against brute force over every set of visit steps, the
// cuts against the optimal schedules of the exact search (each cut holds on them), the facets
// of the uniform cyclic room worked out by hand, and the cuts' effect on the bound.
#include "recur/plan/visit_cuts.h"

#include <gtest/gtest.h>

#include <random>

#include "random_plans.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/subgradient.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;

std::vector<const CoverWindow*> windows_of(const RoomCover& cover, int room) {
  std::vector<const CoverWindow*> out;
  for (const CoverWindow& w : cover.windows)
    if (w.room == room) out.push_back(&w);
  return out;
}

// The least a * runs + b * steps over all sets of steps 1..T-1 outside the use windows that
// hit every window, by enumeration; -1 when none does.
int64_t brute_force(const scenario::PlanProblem& pb, const std::vector<const CoverWindow*>& ws,
                    int room, int64_t a, int64_t b) {
  const int T = pb.period;
  int64_t best = -1;
  for (uint32_t set = 0; set < (1U << (T - 1)); ++set) {
    auto in = [&](int t) { return t >= 1 && t <= T - 1 && ((set >> (t - 1)) & 1U) != 0; };
    bool ok = true;
    for (int t : pb.rooms[room].blocked_steps) ok = ok && !in(t);
    for (const CoverWindow* w : ws) {
      bool hit = false;
      for (int t : w->steps) hit = hit || in(t);
      ok = ok && hit;
    }
    if (!ok) continue;
    int64_t runs = 0, steps = 0;
    for (int t = 1; t <= T - 1; ++t) {
      steps += in(t) ? 1 : 0;
      runs += in(t) && !in(t - 1) ? 1 : 0;
    }
    const int64_t v = a * runs + b * steps;
    if (best < 0 || v < best) best = v;
  }
  return best;
}

TEST(VisitCuts, PatternProgrammeMatchesBruteForce) {
  std::mt19937 rng(11);
  int compared = 0, feasible = 0;
  for (int i = 0; i < 300; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1, 12);
    const RoomCover cover = cover_windows(pb, i % 3 != 0);
    for (size_t j = 0; j < pb.rooms.size(); ++j) {
      const auto ws = windows_of(cover, static_cast<int>(j));
      for (auto [a, b] : {std::pair<int64_t, int64_t>{1, 0}, {0, 1}, {3, 1}, {1, 2}, {13, 13}}) {
        SCOPED_TRACE("instance " + std::to_string(i) + " room " + std::to_string(j));
        const VisitPattern p = cheapest_visit_pattern(pb, ws, static_cast<int>(j), a, b);
        EXPECT_EQ(p.value, brute_force(pb, ws, static_cast<int>(j), a, b));
        if (p.value >= 0) {
          EXPECT_EQ(p.value, a * p.runs + b * p.steps);
        }
        ++compared;
        feasible += p.value > 0;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(feasible, 300);
}

// Threshold 39, rate 1, auto ω over 96 steps: one run needs 58 steps, two runs 20, three
// runs 3 single steps; the hull's facets are S >= 3, 17 A + S >= 54 and 38 A + S >= 96 (the
// last is the sum of the covering rows, the others are new).
TEST(VisitCuts, UniformCyclicRoomHasTheFacetsWorkedOutByHand) {
  scenario::PlanProblem pb;
  pb.period = 96;
  pb.add_place("C", true);
  pb.add_room("R", 1, 39);
  pb.add_door("C", "R");
  pb.add_robot("B", "C", 40, 4, 1);
  const auto cuts = visit_cuts(pb, cover_windows(pb));
  auto has = [&](int64_t a, int64_t b, int64_t rhs) {
    for (const VisitCut& c : cuts)
      if (c.arrivals == a && c.presence == b && c.rhs == rhs) return true;
    return false;
  };
  EXPECT_TRUE(has(0, 1, 3));
  EXPECT_TRUE(has(17, 1, 54));
  EXPECT_TRUE(has(38, 1, 96));
  EXPECT_TRUE(has(1, 0, 1));
  EXPECT_EQ(cuts.size(), 4U);
}

// Every cut holds on every optimal schedule of the exact search.
TEST(VisitCuts, HoldOnOptimalSchedules) {
  std::mt19937 rng(5);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, i % 2 ? 6 : 9);
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const auto& place = exact.schedule->place;
    for (const VisitCut& c : visit_cuts(pb, cover_windows(pb))) {
      const int pj = pb.rooms[c.room].place;
      int64_t arrivals = 0, steps = 0;
      for (int t = 1; t <= pb.period; ++t)
        for (size_t r = 0; r < pb.robots.size(); ++r) {
          if (place[t][r] != pj) continue;
          ++steps;
          arrivals += place[t - 1][r] != pj ? 1 : 0;
        }
      EXPECT_GE(c.arrivals * arrivals + c.presence * steps, c.rhs) << "instance " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

// With the cuts the subgradient bound stays below the optimum and meets it more often.
TEST(VisitCuts, LiftTheSubgradientBound) {
  std::mt19937 rng(9);
  int met_with = 0, met_without = 0, compared = 0;
  for (int i = 0; i < 200; ++i) {
    const scenario::PlanProblem pb = testing::plan_of(rng, 1 + i % 2, 8);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const double optimum = static_cast<double>(exact.schedule->energy);
    const RoomCover cover = cover_windows(pb);
    SubgradientOptions so;
    so.time_limit_s = 2;
    so.max_steps = 300;
    so.upper_bound = optimum;
    const double without = subgradient_bound(pb, cover, so).bound;
    so.cuts = visit_cuts(pb, cover);
    const double with = subgradient_bound(pb, cover, so).bound;
    EXPECT_LE(with, optimum + 1e-6);
    met_without += std::ceil(without - 1e-6) >= optimum;
    met_with += std::ceil(with - 1e-6) >= optimum;
    ++compared;
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(met_with, met_without);
  RecordProperty("met_with", met_with);
  RecordProperty("met_without", met_without);
}

}  // namespace
}  // namespace recur::plan
