#pragma once
// The planning methods behind `recur replan` (replan.h, docs/replan.md): the exact search or
// the large-scale method on the replanning problem (a PlanProblem with a start state), chosen
// as `recur synth --method auto` chooses, and what the large-scale method can prove without
// a cycle to rejoin. Verification stays in replan.cpp.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/logic/engine_options.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_problem.h"
#include "recur/scenario/replan.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The large-scale method's budget without --timeout: it stops only when its bound meets its
/// schedule, which on large floors takes minutes; its first schedules come well within it.
inline constexpr double kReplanLargeScaleBudget = 5.0;

/// What the chosen method established about a replanning problem.
struct ReplanSolve {
  std::optional<ExactSchedule> schedule;  ///< rows t0..T, passed check_schedule
  ExactStatus status = ExactStatus::Unknown;
  int64_t lower_bound = 0;  ///< on the least energy, the best of both methods
  std::string method;       ///< whose answer: "exact" or "large-scale"
  std::string reason;
  /// Infeasible by the large-scale method: the rooms and robots its proof names.
  std::vector<LostRoom> proof_rooms;
  std::vector<std::string> proof_robots;
};

/// The exact search's options for a replanning search: the user's budget and threads.
ExactOptions search_options(const ReplanOptions& o);

/// --method exact: the exact search; auto: the exact search where auto_tries_exact accepts
/// the problem (within its share of the budget), then the large-scale method on the rest,
/// or the large-scale method alone; large-scale: that method alone. `candidate` (rows t0..T)
/// is handed to the large-scale method as a schedule to start from.
ReplanSolve solve_replan(const PlanProblem& p, const ReplanOptions& o,
                         const std::optional<std::vector<std::vector<int>>>& candidate,
                         const logic::EngineOptions& opts);

/// The rooms of `p` (a start state with loose rejoin targets) that reach their threshold
/// before T whatever the robots do: a robot that is down stands in them (cover_windows).
std::vector<LostRoom> rooms_breaking_anyway(const Scenario& s, const PlanProblem& p);

}  // namespace recur::scenario
