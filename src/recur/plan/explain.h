#pragma once
// Why no schedule exists, in the building's own terms: the smallest single change that makes
// one exist, found by re-solving with the large-scale method. Candidates: a room's threshold
// raised (the least raise that works, by doubling then bisection), a room's use windows
// dropped, a robot's capacity or charge rate raised (least raise), one robot more on a free
// charger (a copy of the first robot). On small buildings a re-solve that column generation
// leaves without a schedule gets the time-expanded MILP too (time_expanded.h). Each candidate
// counts only when a re-solve returns a schedule that passed check_schedule, so every suggestion is
// a schedule that exists.
#include <string>
#include <vector>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct ExplainOptions {
  double time_limit_s = 20;  ///< all re-solves together
  double per_solve_s = 2;    ///< each re-solve
  std::vector<int> rooms;    ///< rooms (indices into PlanProblem::rooms) to try first
  /// Try each robot's charge rate first (the batteries are what blocks: battery_budget).
  bool batteries_first = false;
  /// Each re-solve of a small problem (time_expanded_size) that the large-scale method left
  /// without a schedule also gets the time-expanded MILP for this long.
  double milp_per_solve_s = 8;
  int threads = 1;
};

/// Sentences such as "raise R3's threshold from 12 to 15", cheapest change first within each
/// kind; empty when no single change found a schedule within the budget.
std::vector<std::string> smallest_changes(const scenario::PlanProblem& problem,
                                          const ExplainOptions& options);

}  // namespace recur::plan
