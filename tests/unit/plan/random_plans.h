#pragma once
// The plan layer's random problems: tests/support/random_plan.h with more rooms, higher
// thresholds and larger batteries than the exact search's brute force can take.
#include <random>

#include "recur/scenario/exact/exact_search.h"
#include "support/random_plan.h"

namespace recur::plan::testing {

inline scenario::PlanProblem plan_of(std::mt19937& rng, int robots, int max_period) {
  recur::testing::RandomPlanShape shape;
  shape.max_period = max_period;
  shape.max_rooms = 2 + robots;
  shape.max_threshold = 9;
  shape.max_capacity = 6;
  shape.room_omega_one_in = 4;
  shape.blocked_one_in = 4;
  shape.robot_omega_one_in = 3;
  return recur::testing::random_plan(rng, robots, shape);
}

// The exact search's answer on one thread: the reference the plan layer's methods are
// compared with.
inline scenario::ExactResult exact_of(const scenario::PlanProblem& pb) {
  scenario::ExactOptions eo;
  eo.threads = 1;
  return scenario::solve_exact(pb, eo);
}

}  // namespace recur::plan::testing
