#pragma once
// The large-scale method (docs/large-scale-method.md): column generation over single-robot
// schedules, with the covering of every room's CT/ωC windows, no shared place and no swap in
// a restricted master problem solved by CLP, exact pricing by dynamic programming, a
// Lagrangian lower bound after every pricing round, and integer schedules from the master
// solved as a MILP by CBC. Every schedule it returns has passed check_schedule, the same
// independent re-simulation as the exact search's.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct LargeScaleOptions {
  double time_limit_s = 0;      ///< wall-clock budget of the whole solve; 0 = none
  double target_gap = 0;        ///< stop once (energy - bound) / energy <= this
  bool room_recurrence = true;  ///< ωC on (see ExactOptions::room_recurrence)
  int max_contamination = -1;   ///< >= 0: every room stays <= this at every step
  int threads = 0;              ///< pricing threads; 0 = hardware concurrency
  /// With a start state (PlanProblem::initial): a schedule to start from, rows t0..T of every
  /// robot's place (replanning passes the plan in force). Used only when check_schedule
  /// accepts it; otherwise ignored.
  std::optional<std::vector<std::vector<int>>> candidate;
  /// Called with a line of progress (iterations, bound, best); may be empty.
  std::function<void(const std::string&)> progress;
};

struct LargeScaleStats {
  int iterations = 0;  ///< pricing rounds
  int columns = 0;     ///< paths generated
  int rows = 0;        ///< master rows at the end (lazy rows included)
  int mip_solves = 0;
  int subgradient_steps = 0;  ///< Lagrangian steps on large floors (subgradient.h)
  bool lp_converged = false;  ///< no path with negative reduced cost remained
  double lp_bound = 0;        ///< the last Lagrangian bound (before rounding up)
  double time_s = 0;
  double first_schedule_s = -1;
  double pricing_s = 0, lp_s = 0, mip_s = 0;
};

struct LargeScaleResult {
  scenario::ExactStatus status = scenario::ExactStatus::Unknown;
  std::optional<scenario::ExactSchedule> schedule;  ///< Optimal and Feasible
  int64_t lower_bound = 0;  ///< on the least energy of any recurrent schedule
  std::string reason;
  /// When no schedule exists (or none was found): the requirements the relaxation could not
  /// meet, in the building's words ("R3: CT needs a robot in steps 5..12").
  std::vector<std::string> blocking;
  /// The rooms among `blocking` and the step by which each breaks (robots' lines: room -1).
  std::vector<RoomBreak> blocking_at;
  LargeScaleStats stats;
};

/// The least-energy recurrent schedule the method finds within the budget, with a lower
/// bound on the optimum; Optimal when the two meet, Infeasible when the relaxation proves
/// that no schedule exists. With a start state (replanning, PlanProblem::initial; every ω
/// fixed) the schedule's rows are steps t0..T from that state, as the exact search's are.
LargeScaleResult solve_large_scale(const scenario::PlanProblem& problem,
                                   const LargeScaleOptions& options = {});

}  // namespace recur::plan
