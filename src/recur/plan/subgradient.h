#pragma once
// A lower bound for floors too large for the master LP: Lagrangian relaxation of the rooms'
// covering windows (the conflict rows dropped, which only weakens it), maximised by
// subgradient steps (Polyak's rule towards the best schedule's energy). Each step prices
// every robot exactly (robot_pricing.h) and needs no LP, so it takes milliseconds where a
// master re-solve takes seconds; every step's value is a valid lower bound. Rows that need
// state in a robot's programme (row_cuts.h, count_rows.h) may be dualised too.
#include <functional>
#include <vector>

#include "recur/plan/count_rows.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/row_cuts.h"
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
  /// Subset-row cuts (row_cuts.h), dualised with the rest, and for each robot the cuts it
  /// prices exactly (indices into row_cuts, at most 4; empty: none); the others it prices by
  /// their visit counts, which keeps the bound valid.
  std::vector<RowCut> row_cuts;
  std::vector<std::vector<int>> row_tracking;
  /// Capped count rows (count_rows.h), one per family interval, and for each robot the
  /// families it prices exactly (at most 2; the others by their plain visit counts).
  std::vector<CountFamily> count_families;
  std::vector<std::vector<int>> count_tracking;
  /// Multipliers to start from (windows, cuts, row cuts, then count rows, as in
  /// SubgradientResult::multipliers; a shorter start, e.g. windows and cuts alone, leaves the
  /// rest at 0);
  /// empty: all 0. Any start gives a valid bound; a good one saves steps (warm_start.h).
  std::vector<double> start;
  /// Called with the robots' priced paths whenever they cover every window (a Lagrangian
  /// heuristic: they may still conflict, which the callee checks); may be empty.
  std::function<void(const std::vector<RobotPath>&)> on_cover;
  /// Called with the step (1-based) and the value whenever the bound improves, for benches
  /// that trace the convergence (bench/bound_bench.cpp); may be empty.
  std::function<void(int, double)> on_better;
  /// Called after every step with each robot's priced path (for separation); may be empty.
  std::function<void(const std::vector<RobotPath>&)> on_step;
};

struct SubgradientResult {
  double bound = 0;  ///< the best Lagrangian value reached (before rounding up)
  int steps = 0;
  /// The multipliers of that value: the windows', the cuts' (in the scaled units the method
  /// works in), the row cuts', then the count rows' (family by family, interval by interval, each
  /// row scaled to right-hand side 1); SubgradientOptions::start takes them back.
  std::vector<double> multipliers;
  /// Each robot's cheapest path at those multipliers (what the relaxation does there).
  std::vector<RobotPath> paths;
};

SubgradientResult subgradient_bound(const scenario::PlanProblem& problem, const RoomCover& cover,
                                    const SubgradientOptions& options);

}  // namespace recur::plan
