// The exact search from a start state (PlanProblem::initial, replanning) against an
// independent brute force: every joint schedule from the start step is enumerated and
// simulated from the text of docs/replan.md (the state at step t0, BC, CT, UT from then on,
// no robot in a closed place, each robot home at T with at least its ω, rooms at most their
// ω), and the least energy must equal solve_exact's optimum, or both find none.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "recur/base/error.h"
#include "recur/scenario/exact/exact_search.h"
#include "support/random_plan.h"

namespace recur::scenario {
namespace {

bool in(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// The energy of `pos` (rows t0..T), or nullopt when it breaks a requirement.
std::optional<long> evaluate(const PlanProblem& pb, const std::vector<std::vector<int>>& pos) {
  const PlanStart& st = *pb.initial;
  const int T = pb.period, t0 = st.step;
  std::vector<int> c = st.charge, d = st.contamination;
  long energy = 0;
  for (int t = t0; t <= T; ++t) {
    const auto& row = pos[t - t0];
    if (t > t0) {
      for (size_t r = 0; r < row.size(); ++r) {
        const PlanRobot& b = pb.robots[r];
        c[r] = pb.places[row[r]].is_charger ? std::min(b.capacity, c[r] + b.charge)
                                            : std::max(0, c[r] - b.discharge);
        if (in(st.closed, row[r])) return std::nullopt;
      }
      for (size_t j = 0; j < pb.rooms.size(); ++j)
        d[j] = in(row, pb.rooms[j].place) ? 0 : d[j] + pb.rooms[j].rate;
    }
    for (size_t r = 0; r < row.size(); ++r)
      if (c[r] == 0) return std::nullopt;
    for (const PlanRoom& room : pb.rooms)
      if (in(row, room.place) && in(room.blocked_steps, t % T)) return std::nullopt;
    for (size_t j = 0; j < pb.rooms.size(); ++j)
      if (d[j] >= pb.rooms[j].threshold) return std::nullopt;
    if (t < T)
      for (size_t r = 0; r < row.size(); ++r) energy += pb.robots[r].capacity - c[r];
  }
  for (size_t r = 0; r < pb.robots.size(); ++r)
    if (pos.back()[r] != pb.robots[r].start || c[r] < *pb.robots[r].omega) return std::nullopt;
  for (size_t j = 0; j < pb.rooms.size(); ++j)
    if (d[j] > *pb.rooms[j].omega) return std::nullopt;
  return energy;
}

std::optional<long> brute_force(const PlanProblem& pb) {
  const int T = pb.period, t0 = pb.initial->step;
  const size_t k = pb.robots.size();
  std::vector<std::vector<int>> pos(T - t0 + 1, std::vector<int>(k));
  pos[0] = pb.initial->place;
  std::optional<long> best;
  auto rec = [&](auto&& self, int i, size_t r) -> void {
    if (i > T - t0) {
      if (auto e = evaluate(pb, pos); e && (!best || *e < *best)) best = e;
      return;
    }
    if (r == k) return self(self, i + 1, 0);
    const int from = pos[i - 1][r];
    std::vector<int> options = pb.doors[from];
    options.push_back(from);
    for (int q : options) {
      bool ok = true;
      for (size_t o = 0; o < r; ++o)
        if (pos[i][o] == q || (q != from && pos[i][o] == from && pos[i - 1][o] == q)) ok = false;
      if (!ok) continue;
      pos[i][r] = q;
      self(self, i, r + 1);
    }
  };
  rec(rec, 1, 0);
  return best;
}

// A random problem with a random start state: fixed ω everywhere, robots on distinct places,
// charges 1..capacity, contamination below the threshold, sometimes a closed place.
PlanProblem random_start_problem(std::mt19937& rng, int robots) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  testing::RandomPlanShape shape;
  shape.max_period = robots == 1 ? 8 : 6;
  PlanProblem pb = testing::random_plan(rng, robots, shape);
  PlanStart st;
  st.step = pick(0, pb.period - 1);
  const int n = static_cast<int>(pb.places.size());
  for (PlanRobot& b : pb.robots) {
    if (!b.omega) b.omega = pick(1, b.capacity);
    int p = pick(0, n - 1);
    while (in(st.place, p)) p = (p + 1) % n;
    st.place.push_back(p);
    st.charge.push_back(pick(1, b.capacity));
  }
  for (PlanRoom& room : pb.rooms) {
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

void expect_matches(const PlanProblem& pb, const ExactOptions& opt) {
  const std::optional<long> want = brute_force(pb);
  const ExactResult got = solve_exact(pb, opt);
  if (!want) {
    EXPECT_EQ(got.status, ExactStatus::Infeasible);
    return;
  }
  ASSERT_EQ(got.status, ExactStatus::Optimal);
  ASSERT_TRUE(got.schedule.has_value());
  EXPECT_EQ(got.schedule->energy, *want);
  EXPECT_EQ(static_cast<int>(got.schedule->place.size()), pb.period - pb.initial->step + 1);
  EXPECT_EQ(evaluate(pb, got.schedule->place), std::optional<long>(*want));
}

TEST(StartState, MatchesBruteForceOneRobot) {
  std::mt19937 rng(7);
  int feasible = 0;
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_start_problem(rng, 1);
    ExactOptions opt;
    opt.beam_width = i % 3 == 0 ? 0 : 4;
    opt.threads = 1 + i % 2;
    feasible += brute_force(pb).has_value();
    expect_matches(pb, opt);
  }
  EXPECT_GT(feasible, 20);  // both outcomes are exercised
  EXPECT_LT(feasible, 180);
}

TEST(StartState, MatchesBruteForceTwoRobots) {
  std::mt19937 rng(8);
  int feasible = 0;
  for (int i = 0; i < 80; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_start_problem(rng, 2);
    ExactOptions opt;
    opt.threads = 1 + i % 2;
    feasible += brute_force(pb).has_value();
    expect_matches(pb, opt);
  }
  EXPECT_GT(feasible, 5);
}

TEST(StartState, ClosedPlaceIsNeverEntered) {
  // C0 - R0 - C1: the robot on C0 must clean R0 every 2 steps; R0 closed leaves no schedule.
  PlanProblem pb;
  pb.period = 4;
  pb.add_place("C0", true);
  pb.add_place("C1", true);
  pb.add_room("R0", 1, 3, 2);
  pb.add_door("C0", "R0");
  pb.add_door("R0", "C1");
  pb.add_robot("B0", "C0", 4, 2, 1, 1);
  pb.initial = PlanStart{1, {0}, {4}, {0}, {}};
  ASSERT_EQ(solve_exact(pb).status, ExactStatus::Optimal);
  pb.initial->closed = {2};
  EXPECT_EQ(solve_exact(pb).status, ExactStatus::Infeasible);
}

TEST(StartState, ValidationNamesTheProblem) {
  PlanProblem pb;
  pb.period = 4;
  pb.add_place("C0", true);
  pb.add_room("R0", 1, 3, 2);
  pb.add_door("C0", "R0");
  pb.add_robot("B0", "C0", 4, 2, 1);  // auto ω
  pb.initial = PlanStart{1, {0}, {4}, {0}, {}};
  try {
    solve_exact(pb);
    FAIL() << "auto omega with a start state was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fixed omega"), std::string::npos) << e.what();
  }
  pb.robots[0].omega = 2;
  pb.initial->charge = {0};
  EXPECT_THROW(solve_exact(pb), Error);
  pb.initial->charge = {2};
  pb.initial->step = 4;
  EXPECT_THROW(solve_exact(pb), Error);
}

}  // namespace
}  // namespace recur::scenario
