#pragma once
// The bridge between the scenario layer's domain data (scenario.h) and the exact search's
// PlanProblem. Place indices are kept, so schedules convert without renumbering.
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_problem.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The planning problem of a scenario: same places (PlaceId order), doors, rooms (file
/// order), robots, blocked steps and ω (auto stays auto). Throws recur::Error (Input) when
/// a value is outside what the exact search supports (see validate()).
PlanProblem plan_problem_from(const Scenario& scenario);

/// The schedule of an exact result in the scenario layer's form.
Schedule to_schedule(const ExactSchedule& schedule);

/// The ω of an exact result (auto values resolved by the search).
Omega to_omega(const ExactSchedule& schedule);

}  // namespace recur::scenario
