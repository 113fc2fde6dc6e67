#pragma once
// A lower bound for floors too large for the master LP: Lagrangian relaxation of the rooms'
// covering windows (the conflict rows dropped, which only weakens it), maximised by
// subgradient steps (Polyak's rule towards the best schedule's energy). Each step prices
// every robot exactly (robot_pricing.h) and needs no LP, so it takes milliseconds where a
// master re-solve takes seconds; every step's value is a valid lower bound.
#include <functional>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/visit_cuts.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

struct SubgradientOptions {
  double time_limit_s = 10;
  double upper_bound = 0;  ///< the energy of the best schedule known (steers the step)
  int threads = 1;
  int max_steps = 100000;
  /// Visit cuts (visit_cuts.h), dualised with the windows: valid for every schedule, they
  /// lift the bound above the covering LP's.
  std::vector<VisitCut> cuts;
  /// Multipliers to start from (windows, then cuts, as in SubgradientResult::multipliers);
  /// empty: all 0. Any start gives a valid bound; a good one saves steps (warm_start.h).
  std::vector<double> start;
  /// Called with the robots' priced paths whenever they cover every window (a Lagrangian
  /// heuristic: they may still conflict, which the callee checks); may be empty.
  std::function<void(const std::vector<RobotPath>&)> on_cover;
  /// Called with the step (1-based) and the value whenever the bound improves, for benches
  /// that trace the convergence (bench/bound_bench.cpp); may be empty.
  std::function<void(int, double)> on_better;
};

struct SubgradientResult {
  double bound = 0;  ///< the best Lagrangian value reached (before rounding up)
  int steps = 0;
  /// The multipliers of that value: the windows', then the cuts' (in the scaled units the
  /// method works in; SubgradientOptions::start takes them back).
  std::vector<double> multipliers;
  /// Each robot's cheapest path at those multipliers (what the relaxation does there).
  std::vector<RobotPath> paths;
};

SubgradientResult subgradient_bound(const scenario::PlanProblem& problem, const RoomCover& cover,
                                    const SubgradientOptions& options);

}  // namespace recur::plan
