#pragma once
// The whole planning problem as one time-expanded MILP on CBC (docs/large-scale-method.md,
// "Small awkward buildings"): a binary per robot, place and step, a binary per robot, move and
// step, and the robots' charges as continuous variables below the integer model's update.
// Exact for the integer model (scenario-format.md, "Meaning"): every integer solution is a
// schedule and the least-energy one is the optimum, so CBC's answers carry over:
// infeasible means that no recurrent schedule exists, and its bound bounds the optimum.
// It pays off where column generation's covering relaxation is weak and the exact search's
// state space is too wide: a few robots sharing one hub corridor under tight use windows.
// Every schedule it returns has passed check_schedule.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct TimeExpandedOptions {
  double time_limit_s = 0;      ///< CBC's wall-clock budget; 0 = none
  bool room_recurrence = true;  ///< ωC on (see ExactOptions::room_recurrence)
  int max_contamination = -1;   ///< >= 0: every room stays <= this at every step
  bool energy = true;           ///< minimise energy; off: any schedule (feasibility only)
  /// Drop the batteries (no charge rows, BC and ωR) and minimise the robot-steps spent off a
  /// charger instead: the least time away that keeping the rooms needs (battery_budget).
  bool away_steps = false;
  int threads = 1;         ///< CBC's threads
  bool visit_cuts = true;  ///< add visit_cuts.h's facets as rows
  /// A schedule to start from (rows 0..T of every robot's place), used as CBC's mipstart
  /// when check_schedule accepts it.
  std::optional<std::vector<std::vector<int>>> start;
};

struct TimeExpandedResult {
  /// Optimal (CBC proved it; with `energy` off: a schedule was found), Feasible (a schedule,
  /// the budget stopped the proof), Infeasible (CBC proved that no schedule exists), Unknown.
  scenario::ExactStatus status = scenario::ExactStatus::Unknown;
  std::optional<scenario::ExactSchedule> schedule;
  int64_t lower_bound = 0;  ///< on the least energy (0 unless `energy`)
  std::string reason;
  int rows = 0, columns = 0;
  double time_s = 0;
};

/// Builds and solves the MILP. Problems with a start state (replanning) are not supported
/// (throws recur::Error, Unsupported); the caller decides when the program is small enough.
TimeExpandedResult solve_time_expanded(const scenario::PlanProblem& problem,
                                       const TimeExpandedOptions& options = {});

/// Why the batteries make a building infeasible, when they do: every robot can be off its
/// charger at most floor(T * charge / (charge + discharge)) steps of a period (what it uses
/// away it must win back on the charger, since the period repeats), and when the rooms need
/// more robot-steps away than all robots together have (a lower bound from the MILP without
/// batteries, within `time_limit_s`), the sentence says so; empty when that was not shown.
std::vector<std::string> battery_budget(const scenario::PlanProblem& problem, double time_limit_s,
                                        int threads = 1);

/// Binaries the MILP of `problem` would have (robots × (places + moves) × steps), for the
/// caller's size rule.
int64_t time_expanded_size(const scenario::PlanProblem& problem);

}  // namespace recur::plan
