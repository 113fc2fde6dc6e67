// The subset-row cuts (row_cuts.h) and capped count rows (count_rows.h) of the Lagrangian
// bound: the pricing that carries them is exact (against every path of small problems), they
// hold on the exact search's optimal schedules, and the bound with them, at any multipliers
// and after subgradient steps, never exceeds the exact optimum.
#include "recur/plan/row_cuts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "random_plans.h"
#include "recur/plan/count_rows.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/patrol.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/subgradient.h"
#include "recur/plan/visit_cuts.h"
#include "recur/scenario/exact/exact_search.h"

namespace recur::plan {
namespace {

using scenario::ExactStatus;
using scenario::PlanProblem;

// The cost price_robot minimises, from a path alone: energy, the step prices, each tracked
// cut's -mu * ceil(covered / 2) and each tracked count's capped visits.
double path_cost(const PlanProblem& pb, const StepPrices& prices, const std::vector<int>& place,
                 int64_t energy, const std::vector<TrackedCut>& cuts,
                 const std::vector<TrackedCount>& counts) {
  const int T = pb.period;
  const int P = static_cast<int>(pb.places.size());
  double cost = static_cast<double>(energy) + prices.at[place[0]];
  for (int t = 1; t <= T; ++t) {
    const int p = place[t - 1], q = place[t];
    cost += prices.at[static_cast<size_t>(t) * P + q];
    if (p == q) {
      cost += prices.stay[static_cast<size_t>(t) * P + q];
    } else {
      const auto& doors = pb.doors[p];
      const int slot = static_cast<int>(std::find(doors.begin(), doors.end(), q) - doors.begin());
      cost +=
          prices.arrive[static_cast<size_t>(t) * P + q] +
          prices
              .move[static_cast<size_t>(t - 1) * prices.door_slots + prices.door_offset[p] + slot];
    }
  }
  for (const TrackedCut& c : cuts) {
    int covered = 0;
    for (const auto& steps : c.steps)
      if (std::any_of(steps.begin(), steps.end(), [&](int t) { return place[t] == c.place; }))
        ++covered;
    cost -= c.mu * ((covered + 1) / 2);
  }
  for (const TrackedCount& tc : counts) {
    std::vector<int> n(tc.rho.size(), 0);
    for (int t = 1; t <= T; ++t) {
      const int iv = tc.interval_of[t];
      const bool visit = tc.interval_start[t] || place[t - 1] != place[t];
      if (iv >= 0 && tc.in_set[place[t]] && visit && n[iv] < tc.cap) {
        ++n[iv];
        cost -= tc.rho[iv];
      }
    }
  }
  return cost;
}

// Every path of robot 0 (doors or staying, charge rules, UT, home at T with at least its start
// charge), cheapest cost by path_cost.
double cheapest_by_enumeration(const PlanProblem& pb, const StepPrices& prices,
                               const std::vector<TrackedCut>& cuts,
                               const std::vector<TrackedCount>& counts) {
  const auto& r = pb.robots[0];
  const int T = pb.period;
  std::vector<std::vector<char>> blocked(pb.places.size(), std::vector<char>(T, 0));
  for (const auto& room : pb.rooms)
    for (int t : room.blocked_steps)
      if (t >= 0 && t < T) blocked[room.place][t] = 1;
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> place(T + 1);
  std::vector<int> starts;
  if (r.omega)
    starts.push_back(*r.omega);
  else
    for (int c = 1; c <= r.capacity; ++c) starts.push_back(c);
  for (int c0 : starts) {
    place[0] = r.start;
    auto walk = [&](auto&& self, int t, int charge, int64_t energy) -> void {
      if (t == T) {
        if (place[T] == r.start && charge >= c0)
          best = std::min(best, path_cost(pb, prices, place, energy, cuts, counts));
        return;
      }
      const int p = place[t];
      std::vector<int> next{p};
      next.insert(next.end(), pb.doors[p].begin(), pb.doors[p].end());
      for (int q : next) {
        if (blocked[q][(t + 1) % T]) continue;
        const int c1 = pb.places[q].is_charger ? std::min(charge + r.charge, r.capacity)
                                               : charge - r.discharge;
        if (c1 < 1) continue;
        place[t + 1] = q;
        self(self, t + 1, c1, energy + (t + 1 < T ? r.capacity - c1 : 0));
      }
    };
    if (!blocked[r.start][0]) walk(walk, 0, c0, r.capacity - c0);
  }
  return best;
}

TEST(RowCuts, TrackedPricingIsExact) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> price(-2.0, 1.0);
  int compared = 0, with_bonus = 0;
  for (int i = 0; i < 150; ++i) {
    PlanProblem pb = testing::plan_of(rng, 1, 6);
    SCOPED_TRACE("instance " + std::to_string(i));
    const int T = pb.period;
    const int P = static_cast<int>(pb.places.size());
    StepPrices prices(pb);
    for (auto* v : {&prices.at, &prices.arrive, &prices.stay, &prices.move})
      for (double& x : *v) x = price(rng) * 0.3;
    std::uniform_int_distribution<int> step(1, T), at(0, P - 1);
    std::vector<TrackedCut> cuts(1 + i % 2);
    for (TrackedCut& c : cuts) {
      c.place = at(rng);
      for (auto& steps : c.steps) {
        const int a = step(rng), b = step(rng);
        for (int t = std::min(a, b); t <= std::max(a, b); ++t) steps.push_back(t);
      }
      c.mu = 3.0 * (price(rng) + 2.0);
    }
    std::vector<TrackedCount> counts(i % 3 == 0 ? 0 : 1);
    for (TrackedCount& tc : counts) {
      tc.in_set.assign(P, 0);
      for (int p = 0; p < P; ++p) tc.in_set[p] = rng() % 2 ? 1 : 0;
      tc.interval_of.assign(T + 1, -1);
      tc.interval_start.assign(T + 1, 0);
      const int mid = 1 + static_cast<int>(rng() % T);
      for (int t = 1; t <= T; ++t) tc.interval_of[t] = t < mid ? 0 : 1;
      tc.interval_start[1] = 1;
      tc.interval_start[mid] = 1;
      tc.rho = {2.0 + price(rng), 2.0 + price(rng)};
      tc.cap = 1 + static_cast<int>(rng() % 2);
    }
    const std::vector<RobotPath> dp = price_robot(pb, 0, prices, 1.0, cuts, counts);
    const double brute = cheapest_by_enumeration(pb, prices, cuts, counts);
    if (dp.empty()) {
      EXPECT_EQ(brute, std::numeric_limits<double>::infinity());
      continue;
    }
    EXPECT_NEAR(dp.front().cost, brute, 1e-9);
    EXPECT_NEAR(path_cost(pb, prices, dp.front().place, dp.front().energy, cuts, counts),
                dp.front().cost, 1e-9);
    // The extension is not a no-op: without it the same prices give another optimum.
    const std::vector<RobotPath> plain = price_robot(pb, 0, prices, 1.0);
    if (plain.front().cost > dp.front().cost + 1e-6) ++with_bonus;
    ++compared;
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(with_bonus, 50);
}

// Each robot's path in an exact schedule.
std::vector<RobotPath> paths_of(const scenario::ExactSchedule& s, size_t robots) {
  std::vector<RobotPath> out(robots);
  for (size_t r = 0; r < robots; ++r)
    for (const auto& row : s.place) out[r].place.push_back(row[r]);
  return out;
}

// Every triple of a room's windows (row cuts) and the families of the patrols' parts at every
// offset (count rows), on a problem.
std::vector<RowCut> all_row_cuts(const RoomCover& cover) {
  std::vector<RowCut> out;
  const int W = static_cast<int>(cover.windows.size());
  for (int a = 0; a < W; ++a)
    for (int b = a + 1; b < W; ++b)
      for (int c = b + 1; c < W; ++c)
        if (cover.windows[a].room == cover.windows[b].room &&
            cover.windows[b].room == cover.windows[c].room)
          out.push_back({cover.windows[a].room, {a, b, c}});
  return out;
}

std::vector<CountFamily> all_families(const PlanProblem& pb, const RoomCover& cover,
                                      const std::vector<int>& owner) {
  std::vector<CountFamily> out;
  for (int size = 1; size <= 3; ++size)
    for (int offset = 0; offset < 3; ++offset)
      for (CountFamily& f : part_count_families(pb, cover, owner, size, offset))
        out.push_back(std::move(f));
  return out;
}

TEST(RowCuts, HoldOnOptimalSchedules) {
  std::mt19937 rng(29);
  int schedules = 0, row_cuts = 0, count_rows = 0;
  for (int i = 0; i < 150; ++i) {
    const PlanProblem pb = testing::plan_of(rng, 1 + i % 3, 10);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const RoomCover cover = cover_windows(pb);
    const std::vector<RobotPath> paths = paths_of(*exact.schedule, pb.robots.size());
    for (const RowCut& cut : all_row_cuts(cover)) {
      int lhs = 0;
      for (const RobotPath& p : paths) {
        lhs += row_cut_coefficient(pb, cover, cut, p);
        EXPECT_LE(row_cut_coefficient(pb, cover, cut, p), row_cut_relaxed(pb, cover, cut, p));
      }
      EXPECT_GE(lhs, 2);
      ++row_cuts;
    }
    const PatrolPlan patrol = patrol_schedule(pb, cover);
    for (const CountFamily& fam : all_families(pb, cover, patrol.owner)) {
      ASSERT_TRUE(count_family_valid(cover, fam));
      const int q = static_cast<int>(fam.rooms.size());
      for (size_t iv = 0; iv < fam.intervals.size(); ++iv) {
        int lhs = 0;
        for (const RobotPath& p : paths) lhs += std::min(q, count_visits(pb, fam, iv, p));
        EXPECT_GE(lhs, q);
        ++count_rows;
      }
    }
    ++schedules;
  }
  EXPECT_GT(schedules, 40);
  EXPECT_GT(row_cuts, 200);
  EXPECT_GT(count_rows, 50);
}

TEST(RowCuts, BoundWithThemNeverExceedsTheOptimum) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0, lifted = 0;
  for (int i = 0; i < 150; ++i) {
    const PlanProblem pb = testing::plan_of(rng, 1 + i % 3, 10);
    SCOPED_TRACE("instance " + std::to_string(i));
    const scenario::ExactResult exact = testing::exact_of(pb);
    if (exact.status != ExactStatus::Optimal) continue;
    const double optimum = static_cast<double>(exact.schedule->energy);
    const RoomCover cover = cover_windows(pb);
    if (cover.windows.empty()) continue;
    const PatrolPlan patrol = patrol_schedule(pb, cover);
    SubgradientOptions so;
    so.cuts = visit_cuts(pb, cover);
    so.upper_bound = optimum;
    // Some cuts and families, each robot carrying a random few exactly (any choice is valid).
    std::vector<RowCut> cuts = all_row_cuts(cover);
    std::shuffle(cuts.begin(), cuts.end(), rng);
    cuts.resize(std::min<size_t>(cuts.size(), 6));
    so.row_cuts = cuts;
    so.count_families = all_families(pb, cover, patrol.owner);
    const size_t k = pb.robots.size();
    so.row_tracking.assign(k, {});
    so.count_tracking.assign(k, {});
    for (size_t r = 0; r < k; ++r) {
      for (size_t c = 0; c < cuts.size(); ++c)
        if (rng() % 2) so.row_tracking[r].push_back(static_cast<int>(c));
      for (size_t f = 0; f < so.count_families.size(); ++f)
        if (rng() % 2) so.count_tracking[r].push_back(static_cast<int>(f));
    }
    size_t rows = 0;
    for (const CountFamily& f : so.count_families) rows += f.intervals.size();
    const size_t n = cover.windows.size() + so.cuts.size() + cuts.size() + rows;
    // At random multipliers: one step's value.
    so.start.assign(n, 0.0);
    for (double& x : so.start) x = unit(rng) * 4.0;
    so.max_steps = 1;
    EXPECT_LE(subgradient_bound(pb, cover, so).bound, optimum + 1e-6);
    // After subgradient steps from 0, with and without the new rows.
    so.start.clear();
    so.max_steps = 150;
    const SubgradientResult with = subgradient_bound(pb, cover, so);
    EXPECT_LE(with.bound, optimum + 1e-6);
    SubgradientOptions plain = so;
    plain.row_cuts.clear();
    plain.count_families.clear();
    const SubgradientResult without = subgradient_bound(pb, cover, plain);
    if (with.bound > without.bound + 1e-6) ++lifted;
    ++compared;
  }
  EXPECT_GT(compared, 25);
  // Not inert: on some problems the rows lift the bound above the bound without them.
  EXPECT_GT(lifted, 0);
}

}  // namespace
}  // namespace recur::plan
