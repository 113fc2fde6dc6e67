#pragma once
// Questions answered by repeated exact solves: the least number of robots that admits a
// recurrent schedule (the paper's k_min) and the Pareto front of energy against the worst
// contamination reached.
#include <cstdint>
#include <vector>

#include "recur/scenario/exact/exact_search.h"

namespace recur::scenario {

/// Answer of min_robots.
struct MinRobotsResult {
  bool found = false;      ///< some subset of the robots admits a recurrent schedule
  bool complete = true;    ///< false when a budget left a smaller subset undecided
  int count = 0;           ///< the least number of robots (when found)
  std::vector<int> robots; ///< indices of the subset of that size with the least energy found
  /// True when established that no other subset of `count` robots has a recurrent schedule
  /// with less energy (each other one infeasible, or its lower bound at least the energy
  /// found); false when a budget cut another subset's solve before that was settled.
  bool cheapest = false;
  ExactResult best;        ///< its solve (schedule indices refer to the subset)
  int subsets_solved = 0;
};

/// Tries the subsets of the problem's robots by increasing size (every subset of a size
/// before the next size) and returns the first size with a recurrent schedule, with the
/// subset of that size whose schedule uses the least energy found (`cheapest` says whether
/// it is established to be a least-energy subset). Each solve gets `options`; `time_limit_s` is the
/// budget of all solves together.
MinRobotsResult min_robots(const PlanProblem& problem, const ExactOptions& options = {});

/// One point of the energy / worst-contamination front.
struct ParetoPoint {
  int worst_contamination = 0;  ///< max over steps 0..T and rooms along the schedule
  int64_t energy = 0;           ///< least energy among schedules at most this contaminated
  ExactStatus status = ExactStatus::Optimal;  ///< Feasible when a budget cut the solve
  ExactSchedule schedule;
};

/// The front, by decreasing worst contamination (so increasing energy).
struct ParetoFront {
  std::vector<ParetoPoint> points;
  bool complete = true;  ///< every solve finished (points optimal, end infeasible by a complete search)
};

/// Sweeps the contamination limit down from the thresholds: each solve minimises energy
/// with every room at most K at every step, K then drops below the worst value reached;
/// the sweep ends when no recurrent schedule remains. Points of equal energy keep the
/// least contaminated one, so every point is Pareto-optimal. `options.time_limit_s` is the
/// budget of all solves together.
ParetoFront pareto_front(const PlanProblem& problem, const ExactOptions& options = {});

}  // namespace recur::scenario
