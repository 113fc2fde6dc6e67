#pragma once
// A large-neighbourhood search on a schedule (docs/large-scale-method.md, "Schedules"): destroy
// two robots' paths, keep the others fixed, and repair the pair on the windows the fixed
// robots leave open. The pair's Lagrangian (the open windows dualised, both robots priced
// exactly around the fixed ones) is maximised by subgradient steps; at every step one robot's
// priced path is kept and the other is priced around it (its places and reversed moves
// forbidden) by a short subgradient of its own on the windows the first leaves open. A repair
// that covers every window and costs less than the pair's paths is handed to the caller,
// which checks the whole schedule. A heuristic: it proves nothing, and when the pair's
// Lagrangian value reaches the pair's energy it stops (no cheaper pair exists around the
// fixed robots then).
#include <cstdint>
#include <functional>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/visit_cuts.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct NeighbourhoodOptions {
  double time_limit_s = 5;  ///< wall clock for the whole search
  int threads = 1;          ///< the pair's two robots (and the two repairs) side by side
  /// The robot of each place (the patrols' parts, -1: none): only pairs whose parts share a
  /// door are tried. Empty: every pair.
  std::vector<int> owner;
  /// Visit cuts (visit_cuts.h), dualised with the windows in both Lagrangians (the other
  /// robots' share of a cut taken off its right-hand side): without them a robot alone is
  /// far from covering (docs/large-scale-method.md, "Visit cuts").
  std::vector<VisitCut> cuts;
  /// Multipliers to start each pair's subgradient from, windows then cuts as in
  /// SubgradientResult::multipliers (e.g. the floor's best); shorter or empty: the rest 0.
  std::vector<double> start;
  int steps = 60;         ///< subgradient steps per pair and pass
  int repair_steps = 12;  ///< single-robot steps of a repair
  /// Weights of the other robot's rooms when the first robot of a repair is priced (1: the
  /// pair's multipliers as they are); each is one repair per robot and step.
  std::vector<double> alphas{1.0, 0.9};
  /// The caller's check of a cheaper schedule (one path per robot): true when it is taken.
  /// Every candidate already covers every window and avoids every other robot.
  std::function<bool(const std::vector<RobotPath>&)> accept;
};

struct NeighbourhoodResult {
  std::vector<RobotPath> paths;  ///< the best schedule found (the start when none was better)
  int64_t energy = 0;
  int pairs = 0;         ///< pair searches run
  int steps = 0;         ///< the pairs' subgradient steps, all together
  int repairs = 0;       ///< repairs that covered every window
  int improvements = 0;  ///< schedules the caller took
};

/// Improves `paths` (a schedule: one path per robot, covering every window of `cover`, no
/// shared place, no swap) pair by pair until a pass over the pairs finds nothing or the time
/// is up. Not for problems with a start state.
NeighbourhoodResult improve_by_pairs(const scenario::PlanProblem& problem, const RoomCover& cover,
                                     std::vector<RobotPath> paths,
                                     const NeighbourhoodOptions& options);

}  // namespace recur::plan
