#pragma once
// A start for the subgradient bound on large floors (subgradient.h): each robot alone with the
// rooms of its own part of the building (the patrols' partition, patrol.h). One robot's
// Lagrangian needs one robot's pricing per step and converges in some dozens of steps, where
// the whole floor's needs hundreds of steps that each price every robot; the union of the
// parts' multipliers is where the floor's subgradient then starts. Any multipliers give a
// valid bound, so the start decides how many steps the bound needs, never whether it holds.
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/visit_cuts.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct WarmStartOptions {
  double time_limit_s = 2;  ///< for all parts together (wall clock)
  int max_steps = 200;      ///< subgradient steps per part
  int threads = 1;          ///< parts solved side by side
};

/// Multipliers for subgradient_bound(problem, cover, {cuts}): windows, then cuts, each from
/// the Lagrangian of the robot owning its room's place (`owner`: robot of each place, -1 for
/// none) alone with the rooms it owns, steered by `upper` (each robot's best known energy,
/// e.g. its patrol's). Windows and cuts of rooms nobody owns start at 0. Not for problems
/// with a start state (replanning), whose robots are not where their parts are.
std::vector<double> part_multipliers(const scenario::PlanProblem& problem, const RoomCover& cover,
                                     const std::vector<VisitCut>& cuts,
                                     const std::vector<int>& owner,
                                     const std::vector<double>& upper,
                                     const WarmStartOptions& options);

}  // namespace recur::plan
