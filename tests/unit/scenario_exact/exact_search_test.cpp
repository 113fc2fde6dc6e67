// The exact search against an independent brute force: every joint schedule of a small
// problem is enumerated and simulated literally (scenario-format.md), every ω value is
// tried, and the least energy must equal solve_exact's optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "recur/scenario/exact/example_problems.h"
#include "recur/scenario/exact/exact_extras.h"
#include "recur/scenario/exact/exact_search.h"
#include "support/random_plan.h"

namespace recur::scenario {
namespace {

struct Mode {
  bool swap = false;            // interchangeable robots
  bool room_recurrence = true;  // ωC required
};

struct Value {
  long energy = 0;
  int worst = 0;  // least worst contamination over the valid room ω
};

/// Energy of the best ω for a fixed joint schedule (and its least worst contamination), or
/// nullopt when no ω makes it recurrent. Written from the format's text, sharing no code
/// with the search.
std::optional<Value> evaluate_full(const PlanProblem& pb, const std::vector<std::vector<int>>& pos,
                                   Mode mode) {
  const bool interchangeable = mode.swap;
  int worst_all = 0;
  const int T = pb.period;
  // Every robot r starts at its home with charge w[r]; the ω belongs to the home (the role).
  // Without exchange each robot ends at its own home with charge >= its w; with exchange
  // (interchangeable robots) it may end at the home of a robot of its class, with charge >=
  // that robot's w, so that the collective's state repeats with roles exchanged.
  const size_t k = pb.robots.size();
  struct Run {
    bool ok = false;
    long energy = 0;
    int end_charge = 0;
  };
  std::vector<std::vector<Run>> run(k);  // [robot][w]
  for (size_t r = 0; r < k; ++r) {
    const PlanRobot& robot = pb.robots[r];
    run[r].resize(robot.capacity + 1);
    for (int w = 1; w <= robot.capacity; ++w) {
      if (robot.omega && *robot.omega != w) continue;
      int c = w;
      long e = 0;
      bool ok = true;
      for (int t = 0; t <= T && ok; ++t) {
        if (t > 0) {
          const bool charger = pb.places[pos[t][r]].is_charger;
          c = charger ? std::min(robot.capacity, c + robot.charge) : std::max(0, c - robot.discharge);
        }
        if (c == 0) ok = false;
        if (t < T) e += robot.capacity - c;
      }
      run[r][w] = Run{ok, e, c};
    }
  }
  std::vector<int> owner(k);  // the robot whose home robot r ends at
  for (size_t r = 0; r < k; ++r) {
    const PlanRobot& robot = pb.robots[r];
    const int end = pos[T][r];
    int o = -1;
    for (size_t q = 0; q < k; ++q)
      if (pb.robots[q].start == end) o = static_cast<int>(q);
    const bool same_class = o >= 0 && pb.robots[o].capacity == robot.capacity &&
                            pb.robots[o].charge == robot.charge &&
                            pb.robots[o].discharge == robot.discharge &&
                            pb.robots[o].omega == robot.omega;
    if (o != static_cast<int>(r) && !(interchangeable && same_class)) return std::nullopt;
    owner[r] = o;
  }
  std::optional<long> best;
  std::vector<int> ws(k, 1);  // one ω per robot (per home)
  while (true) {
    bool ok = true;
    long e = 0;
    for (size_t r = 0; r < k && ok; ++r) {
      const Run& x = run[r][ws[r]];
      ok = x.ok && x.end_charge >= ws[owner[r]];
      e += x.energy;
    }
    if (ok && (!best || e < *best)) best = e;
    size_t r = 0;
    while (r < k && ws[r] == pb.robots[r].capacity) ws[r++] = 1;
    if (r == k) break;
    ++ws[r];
  }
  if (!best) return std::nullopt;
  const long energy = *best;
  for (const PlanRoom& room : pb.rooms) {
    for (int t = 0; t <= T; ++t)
      for (int p : pos[t])
        if (p == room.place && std::count(room.blocked_steps.begin(), room.blocked_steps.end(), t % T))
          return std::nullopt;
    std::optional<int> least_worst;
    for (int w = 0; w < room.threshold; ++w) {
      if (room.omega && *room.omega != w) continue;
      if (!mode.room_recurrence && !room.omega && w != 0) continue;
      int c = w, worst = w;
      bool ok = true;
      for (int t = 1; t <= T && ok; ++t) {
        const bool here = std::count(pos[t].begin(), pos[t].end(), room.place) > 0;
        c = here ? 0 : c + room.rate;
        if (c >= room.threshold) ok = false;
        worst = std::max(worst, c);
      }
      if (ok && (c <= w || !mode.room_recurrence) && (!least_worst || worst < *least_worst))
        least_worst = worst;
    }
    if (!least_worst) return std::nullopt;
    worst_all = std::max(worst_all, *least_worst);
  }
  return Value{energy, worst_all};
}

/// Every recurrent schedule's (worst contamination, energy), via the visitor.
template <class F>
void enumerate(const PlanProblem& pb, Mode mode, F&& visit) {
  const int T = pb.period;
  const size_t k = pb.robots.size();
  std::vector<std::vector<int>> pos(T + 1, std::vector<int>(k));
  for (size_t r = 0; r < k; ++r) pos[0][r] = pb.robots[r].start;
  auto rec = [&](auto&& self, int t, size_t r) -> void {
    if (t > T) {
      if (auto v = evaluate_full(pb, pos, mode)) visit(*v);
      return;
    }
    if (r == k) return self(self, t + 1, 0);
    const int from = pos[t - 1][r];
    std::vector<int> options = pb.doors[from];
    options.push_back(from);
    for (int q : options) {
      bool ok = true;
      for (size_t o = 0; o < r; ++o)
        if (pos[t][o] == q || (q != from && pos[t][o] == from && pos[t - 1][o] == q)) ok = false;
      if (!ok) continue;
      pos[t][r] = q;
      self(self, t, r + 1);
    }
  };
  rec(rec, 1, 0);
}

/// Least energy over all joint schedules (moves, no sharing, no swaps), or nullopt.
std::optional<long> brute_force(const PlanProblem& pb, bool interchangeable = false,
                                bool room_recurrence = true) {
  std::optional<long> best;
  enumerate(pb, Mode{interchangeable, room_recurrence}, [&](const Value& v) {
    if (!best || v.energy < *best) best = v.energy;
  });
  return best;
}

PlanProblem random_problem(std::mt19937& rng, int robots) {
  recur::testing::RandomPlanShape shape;
  shape.max_period = robots == 1 ? 8 : 5;
  return recur::testing::random_plan(rng, robots, shape);
}

void expect_matches_brute_force(const PlanProblem& pb, const ExactOptions& opt) {
  const auto expected = brute_force(pb, opt.interchangeable, opt.room_recurrence);
  const ExactResult got = solve_exact(pb, opt);
  if (!expected) {
    EXPECT_EQ(got.status, ExactStatus::Infeasible);
    return;
  }
  ASSERT_EQ(got.status, ExactStatus::Optimal) << got.reason;
  ASSERT_TRUE(got.schedule);
  EXPECT_EQ(got.schedule->energy, *expected);
  EXPECT_EQ(got.lower_bound, *expected);
  // the returned schedule is recurrent by the brute force's own evaluator, at that energy
  const auto again = evaluate_full(pb, got.schedule->place, Mode{opt.interchangeable, opt.room_recurrence});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->energy, *expected);
}

TEST(ExactSearch, MatchesBruteForceOneRobot) {
  std::mt19937 rng(1);
  int feasible = 0;
  for (int i = 0; i < 150; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 1);
    ExactOptions opt;
    opt.beam_width = i % 3 == 0 ? 0 : 4;
    opt.threads = 1 + i % 2;
    feasible += brute_force(pb).has_value();
    expect_matches_brute_force(pb, opt);
  }
  EXPECT_GT(feasible, 20);  // the sample exercises both outcomes
}

TEST(ExactSearch, MatchesBruteForceTwoRobots) {
  std::mt19937 rng(2);
  int feasible = 0;
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 2);
    ExactOptions opt;
    opt.beam_width = i % 2 == 0 ? 0 : 3;
    opt.visit_bound = i % 4 != 1;
    feasible += brute_force(pb).has_value();
    expect_matches_brute_force(pb, opt);
  }
  EXPECT_GT(feasible, 5);
}

TEST(ExactSearch, MatchesBruteForceCorrectSchedules) {
  std::mt19937 rng(3);
  for (int i = 0; i < 80; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 1 + i % 2);
    ExactOptions opt;
    opt.room_recurrence = false;
    expect_matches_brute_force(pb, opt);
  }
}

TEST(ExactSearch, MatchesBruteForceInterchangeableRobots) {
  std::mt19937 rng(4);
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    PlanProblem pb = random_problem(rng, 2);
    pb.robots[1].capacity = pb.robots[0].capacity;  // one class of two robots
    pb.robots[1].charge = pb.robots[0].charge;
    pb.robots[1].discharge = pb.robots[0].discharge;
    pb.robots[1].omega = pb.robots[0].omega;
    ExactOptions opt;
    opt.interchangeable = true;
    expect_matches_brute_force(pb, opt);
    // exchanging roles can only help
    const ExactResult strict = solve_exact(pb);
    const ExactResult swapped = solve_exact(pb, opt);
    if (strict.schedule) {
      ASSERT_TRUE(swapped.schedule);
      EXPECT_LE(swapped.schedule->energy, strict.schedule->energy);
    }
  }
}

// Issue 11: with auto ω, two robots of one class could start with different charges and end
// at each other's homes; the search took that for recurrent and its own check refused the
// schedule (an internal error). The ω belongs to the home: the robot ending there needs the
// charge its owner started with.
TEST(ExactSearch, InterchangeableRobotsWithAutoOmegaKeepEachHomesOmega) {
  std::mt19937 rng(11);
  int swapped_homes = 0;
  // 80 instances, and more until one where exchanging homes pays (random_problem's argument
  // evaluation order differs between compilers, so the sample does too).
  for (int i = 0; i < 600 && (i < 80 || swapped_homes == 0); ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    PlanProblem pb = random_problem(rng, 2);
    pb.robots[1].capacity = pb.robots[0].capacity;
    pb.robots[1].charge = pb.robots[0].charge;
    pb.robots[1].discharge = pb.robots[0].discharge;
    pb.robots[0].omega.reset();
    pb.robots[1].omega.reset();
    ExactOptions opt;
    opt.interchangeable = true;
    opt.threads = 1 + i % 2;
    expect_matches_brute_force(pb, opt);
    // The coverage count: instances where exchanging homes is strictly better than keeping
    // them (by the brute force, so the same on every machine); which of several
    // equal-energy schedules the search returns is not.
    const auto with = brute_force(pb, true), without = brute_force(pb, false);
    if (with && (!without || *with < *without)) ++swapped_homes;
    const ExactResult got = solve_exact(pb, opt);
    if (got.schedule && got.schedule->place.back()[0] != pb.robots[0].start) {
      const auto& x = *got.schedule;
      EXPECT_GE(x.charge.back()[0], x.robot_omega[1]);
      EXPECT_GE(x.charge.back()[1], x.robot_omega[0]);
    }
  }
  EXPECT_GT(swapped_homes, 0);  // the sample exercises the exchange
}

TEST(ExactSearch, ParetoFrontMatchesBruteForce) {
  std::mt19937 rng(5);
  for (int i = 0; i < 40; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 1 + i % 2);
    std::vector<std::pair<int, long>> all;  // (worst, energy) of every recurrent schedule
    enumerate(pb, Mode{}, [&](const Value& v) { all.emplace_back(v.worst, v.energy); });
    std::sort(all.begin(), all.end(), [](auto& a, auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    // Pareto-optimal pairs by decreasing worst contamination: energy strictly increasing
    std::vector<std::pair<int, long>> expected;
    for (size_t a = 0; a < all.size(); ++a) {
      bool dominated = false;
      for (const auto& b : all)
        if (b.first <= all[a].first && b.second <= all[a].second &&
            (b.first < all[a].first || b.second < all[a].second))
          dominated = true;
      if (!dominated && (expected.empty() || expected.back() != all[a])) expected.push_back(all[a]);
    }
    const ParetoFront front = pareto_front(pb);
    EXPECT_TRUE(front.complete);
    std::vector<std::pair<int, long>> got;
    for (const ParetoPoint& p : front.points) got.emplace_back(p.worst_contamination, p.energy);
    EXPECT_EQ(got, expected);
  }
}

TEST(ExactSearch, MinRobotsMatchesSubsetBruteForce) {
  std::mt19937 rng(6);
  for (int i = 0; i < 30; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 2);
    std::optional<int> least;
    std::optional<long> energy;
    for (const std::vector<int>& sub : {std::vector<int>{0}, std::vector<int>{1}}) {
      if (auto e = brute_force(with_robots(pb, sub))) {
        least = 1;
        if (!energy || *e < *energy) energy = e;
      }
    }
    if (!least)
      if ((energy = brute_force(pb))) least = 2;
    const MinRobotsResult got = min_robots(pb);
    EXPECT_TRUE(got.complete);
    ASSERT_EQ(got.found, least.has_value());
    if (!least) continue;
    EXPECT_EQ(got.count, *least);
    ASSERT_TRUE(got.best.schedule);
    EXPECT_EQ(got.best.schedule->energy, *energy);
  }
}

// Under a budget, min_robots keeps the subset with the least energy *found*; it may only
// call it the least-energy subset of its size (`cheapest`) when that was established: the
// brute force over every subset decides (issue 11).
TEST(ExactSearch, MinRobotsCallsASubsetCheapestOnlyWhenEstablished) {
  std::mt19937 rng(61);
  int cheapest = 0, open = 0, wrong_pick = 0;
  for (int i = 0; i < 800; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PlanProblem pb = random_problem(rng, 2);
    ExactOptions opt;
    opt.max_states = 1 + rng() % 6;
    opt.beam_width = rng() % 2 ? 0 : 4;
    const MinRobotsResult got = min_robots(pb, opt);
    if (!got.found || got.count != 1) continue;
    const auto mine = brute_force(with_robots(pb, got.robots));
    const auto other = brute_force(with_robots(pb, {1 - got.robots[0]}));
    ASSERT_TRUE(mine);
    const bool really_cheapest = !other || *mine <= *other;
    if (got.cheapest) {
      ++cheapest;
      EXPECT_TRUE(really_cheapest) << "cheapest claimed: " << *mine << " > " << *other;
    } else {
      ++open;
    }
    wrong_pick += !really_cheapest;
    // Without a budget the answer is always established.
    const MinRobotsResult full = min_robots(pb);
    EXPECT_TRUE(full.cheapest);
  }
  RecordProperty("cheapest", cheapest);
  RecordProperty("open", open);
  RecordProperty("wrong_pick", wrong_pick);
  EXPECT_GE(cheapest, 10);
  EXPECT_GE(open, 3);        // budgets do cut the other subset's solve
  EXPECT_GE(wrong_pick, 1);  // and then the subset kept is sometimes not the cheapest
}

TEST(ExactSearch, BudgetGivesBestFoundAndValidLowerBound) {
  const PlanProblem pb = two_robot_building();
  const ExactResult full = solve_exact(pb);
  ASSERT_EQ(full.status, ExactStatus::Optimal);
  ExactOptions opt;
  opt.max_states = 2000;
  const ExactResult cut = solve_exact(pb, opt);
  ASSERT_TRUE(cut.status == ExactStatus::Feasible || cut.status == ExactStatus::Unknown);
  EXPECT_LE(cut.lower_bound, full.schedule->energy);
  if (cut.schedule) {
    EXPECT_GE(cut.schedule->energy, full.schedule->energy);
  }
}

// Issue 11: `synth --timeout 8` on eleven rooms with auto robot ω could be ended by the
// watchdog with nothing written: the budget was only looked at between chunks of a pass, and
// the beam pass and the dominance filter's sort ignored it. Every part now stops in time.
TEST(ExactSearch, BudgetIsKeptWithAutoRobotOmega) {
  PlanProblem pb = scaled_3r11();
  for (PlanRobot& r : pb.robots) r.omega.reset();
  for (double limit : {0.3, 1.0}) {
    SCOPED_TRACE("time limit " + std::to_string(limit));
    ExactOptions opt;
    opt.time_limit_s = limit;
    opt.threads = 2;
    const auto t0 = std::chrono::steady_clock::now();
    const ExactResult r = solve_exact(pb, opt);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(took, 1.25 * limit + 0.25) << to_string(r.status) << ": " << r.reason;
  }
}

// ../shared/case-study/README.md: "at charge rate 2 no schedule at all keeps every room
// below its threshold (checked on the integer model), at 3 one does". That holds for
// correct schedules (rooms start clean, ωC not required)...
TEST(ExactSearch, ReducedBuildingCorrectScheduleNeedsChargeRateThree) {
  ExactOptions opt;
  opt.room_recurrence = false;
  const ExactResult cr2 = solve_exact(reduced_building(2), opt);
  EXPECT_EQ(cr2.status, ExactStatus::Infeasible) << cr2.reason;
  const ExactResult cr3 = solve_exact(reduced_building(3), opt);
  ASSERT_EQ(cr3.status, ExactStatus::Optimal) << cr3.reason;
  const ScheduleCheck c = check_schedule(reduced_building(3), cr3.schedule->place,
                                         cr3.schedule->robot_omega, cr3.schedule->room_omega,
                                         false, false);
  EXPECT_TRUE(c.ok) << c.failure;
}

// ... while a recurrent schedule (every ω auto or 6) needs charge rate 4: consistent with
// the README's finding that no PRISM strategy at rate 3 was recurrent.
TEST(ExactSearch, ReducedBuildingRecurrentScheduleNeedsChargeRateFour) {
  for (int cr : {2, 3}) {
    PlanProblem pb = reduced_building(cr);
    EXPECT_EQ(solve_exact(pb).status, ExactStatus::Infeasible) << cr;
    pb.robots[0].omega.reset();
    EXPECT_EQ(solve_exact(pb).status, ExactStatus::Infeasible) << cr;
  }
  const PlanProblem pb = reduced_building(4);
  const ExactResult r = solve_exact(pb);
  ASSERT_EQ(r.status, ExactStatus::Optimal) << r.reason;
  const ScheduleCheck c = check_schedule(pb, r.schedule->place, r.schedule->robot_omega,
                                         r.schedule->room_omega);
  EXPECT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.trajectory.energy, r.schedule->energy);
}

}  // namespace
}  // namespace recur::scenario
