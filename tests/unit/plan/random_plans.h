#pragma once
// Small random planning problems for the plan layer's tests: a few places on a tree plus
// extra doors, rooms with rate 0..2 and thresholds 2..9 (some with a fixed ω, some with a
// blocked step), robots on their own chargers with small batteries.
#include <random>
#include <string>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan::testing {

inline scenario::PlanProblem random_plan(std::mt19937& rng, int robots, int max_period) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  scenario::PlanProblem pb;
  pb.period = pick(3, max_period);
  for (int c = 0; c < robots + pick(0, 1); ++c) pb.add_place("C" + std::to_string(c), true);
  const int rooms = pick(1, 2 + robots);
  for (int j = 0; j < rooms; ++j) {
    scenario::PlanRoom& room = pb.add_room("R" + std::to_string(j), pick(0, 2), pick(2, 9));
    if (pick(0, 3) == 0) room.omega = pick(0, room.threshold - 1);
    if (pick(0, 3) == 0) room.blocked_steps.push_back(pick(0, pb.period - 1));
  }
  const int n = static_cast<int>(pb.places.size());
  for (int p = 1; p < n; ++p) pb.add_door(pb.places[p].name, pb.places[pick(0, p - 1)].name);
  for (int e = pick(0, 2); e > 0; --e) {
    const int a = pick(0, n - 1), b = pick(0, n - 1);
    if (a != b) pb.add_door(pb.places[a].name, pb.places[b].name);
  }
  for (int r = 0; r < robots; ++r) {
    scenario::PlanRobot& robot = pb.add_robot("B" + std::to_string(r), "C" + std::to_string(r),
                                              pick(2, 6), pick(1, 3), pick(1, 2));
    if (pick(0, 2) == 0) robot.omega = pick(1, robot.capacity);
  }
  return pb;
}

}  // namespace recur::plan::testing
