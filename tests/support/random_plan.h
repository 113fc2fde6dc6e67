#pragma once
// Small random planning problems for the planners' tests (exact search, large-scale method):
// chargers and rooms on a random spanning tree plus a few extra doors, rooms with rate 0..2
// (some with a fixed ω, some with a blocked step), robots on their own chargers with small
// batteries. Every draw goes into a named local first: the order in which a compiler
// evaluates call arguments is unspecified, and the instances must be the same with gcc and
// clang.
#include <random>
#include <string>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::testing {

struct RandomPlanShape {
  int min_period = 3, max_period = 8;
  int extra_chargers = 1;       ///< up to this many chargers beyond one per robot
  int min_rooms = 1, max_rooms = 3;
  int max_threshold = 7;        ///< thresholds are drawn from 2..this
  int max_capacity = 5;         ///< capacities from 2..this
  int room_omega_one_in = 3;    ///< a room has a fixed ω with probability 1/this
  int blocked_one_in = 3;       ///< and a blocked step with probability 1/this
  int robot_omega_one_in = 2;   ///< a robot has a fixed ω with probability 1/this
};

inline scenario::PlanProblem random_plan(std::mt19937& rng, int robots,
                                         const RandomPlanShape& shape) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  scenario::PlanProblem pb;
  pb.period = pick(shape.min_period, shape.max_period);
  const int chargers = robots + pick(0, shape.extra_chargers);
  for (int c = 0; c < chargers; ++c) pb.add_place("C" + std::to_string(c), true);
  const int rooms = pick(shape.min_rooms, shape.max_rooms);
  for (int j = 0; j < rooms; ++j) {
    const int rate = pick(0, 2);
    const int threshold = pick(2, shape.max_threshold);
    scenario::PlanRoom& room = pb.add_room("R" + std::to_string(j), rate, threshold);
    if (pick(1, shape.room_omega_one_in) == 1) room.omega = pick(0, room.threshold - 1);
    if (pick(1, shape.blocked_one_in) == 1) room.blocked_steps.push_back(pick(0, pb.period - 1));
  }
  const int n = static_cast<int>(pb.places.size());
  for (int p = 1; p < n; ++p) {
    const int to = pick(0, p - 1);
    pb.add_door(pb.places[p].name, pb.places[to].name);
  }
  for (int e = pick(0, 2); e > 0; --e) {
    const int a = pick(0, n - 1);
    const int b = pick(0, n - 1);
    if (a != b) pb.add_door(pb.places[a].name, pb.places[b].name);
  }
  for (int r = 0; r < robots; ++r) {
    const int capacity = pick(2, shape.max_capacity);
    const int charge_rate = pick(1, 3);
    const int discharge = pick(1, 2);
    scenario::PlanRobot& robot = pb.add_robot("B" + std::to_string(r), "C" + std::to_string(r),
                                              capacity, charge_rate, discharge);
    if (pick(1, shape.robot_omega_one_in) == 1) robot.omega = pick(1, robot.capacity);
  }
  return pb;
}

}  // namespace recur::testing
