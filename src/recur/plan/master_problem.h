#pragma once
// The restricted master problem of the large-scale method: choose one generated path per
// robot (convexity rows) so that every cover window holds a visit (covering rows), no two
// robots share a place at a step (occupancy rows) and none swap through a door (swap rows).
// Occupancy and swap rows enter lazily, when a solution violates them.
//
// Visits go through link variables, so that a path column has at most 2T + 1 entries
// however many windows its visits fall in: u[j][t] <= (robots in room j at step t) and
// v[j][t] <= (robots arriving in j at step t), and a window w counts u at its first step
// plus v at its other steps. A path that stays in a room through a window thus counts once,
// not once per step, which keeps the LP bound from being fooled by fractional waiting. The master
// owns the bookkeeping from rows to prices: the duals of its rows become StepPrices for pricing,
// and the same duals give the Lagrangian lower bound.
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "recur/lp/linear_program.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/visit_cuts.h"

namespace recur::plan {

class MasterProblem {
 public:
  /// `cuts` (visit_cuts.h) become rows of their own: valid for every schedule, they only
  /// tighten the LP and its Lagrangian bound.
  MasterProblem(const scenario::PlanProblem& problem, RoomCover cover, double penalty,
                std::vector<VisitCut> cuts = {});

  struct PathColumn {
    int column;  ///< the path's column, new or already there
    bool added;  ///< whether this call added it
  };
  /// Adds a path of `robot` unless it is already in.
  PathColumn add_path(int robot, const RobotPath& path);
  /// Solves the LP relaxation (warm); the row duals are kept for prices() and bound().
  lp::LpSolution solve_lp(double time_limit_s);
  /// Adds the occupancy and swap rows the given column values violate; returns how many.
  int separate(const std::vector<double>& values, double tolerance);
  /// Prices for the pricing problem from the last LP duals (clamped to their signs).
  void prices(StepPrices& out) const;
  /// The Lagrangian value of the last duals given each robot's cheapest priced path cost
  /// (the convexity rows excluded): a lower bound on every schedule's energy.
  double lagrangian_bound(const std::vector<double>& cheapest_path_cost) const;
  /// With feasibility prices (paths priced at energy weight 0) the same sum is the bound
  /// of the covering problem alone: > 0 proves that no schedule exists.

  /// Diving: only `column` remains for its robot, and every other robot's path that
  /// shares a place or swaps with it is switched off. undo_fixing() restores them all.
  void fix(int column);
  void undo_fixing();
  /// Whether the paths of these columns (one per robot) never share a place or swap.
  bool conflict_free(const std::vector<int>& columns) const;
  const std::vector<int>& fixed() const { return fixed_; }
  /// Adds prohibitive prices for what the fixed paths occupy (places at steps, and the
  /// reverse of their moves), so that pricing only proposes compatible paths.
  void forbid_fixed(StepPrices& prices) const;

  /// Sets the link columns of a solution whose path columns are given to the values those
  /// paths allow (1 where a chosen path is in the room / arrives there), so that the
  /// solution is feasible in the master when the paths are a schedule.
  void complete_links(std::vector<double>& values) const;

  /// The master as a MILP (path columns binary), for CBC.
  lp::LinearProgram as_mip() const;
  /// The chosen path of each robot in an integer solution, or -1 where none is chosen.
  std::vector<int> chosen(const std::vector<double>& values) const;
  /// The sum of the artificial (uncovered window) columns in a solution.
  double uncovered(const std::vector<double>& values) const;
  /// The windows left uncovered in a solution (with their room), for explanations.
  std::vector<int> uncovered_windows(const std::vector<double>& values) const;

  const RobotPath& path(int column) const { return paths_[column].second; }
  int path_robot(int column) const { return paths_[column].first; }
  int columns() const { return lp_.columns(); }
  int rows() const { return lp_.rows(); }
  const RoomCover& cover() const { return cover_; }
  const std::vector<double>& duals() const { return duals_; }
  /// Prices and bounds at other duals than the LP's (dual smoothing); same signs.
  void set_duals(std::vector<double> duals) { duals_ = std::move(duals); }

 private:
  std::vector<double> entries_for(const RobotPath& path, std::vector<int>& rows) const;
  double row_sum_duals() const;

  const scenario::PlanProblem& problem_;
  RoomCover cover_;
  double penalty_;
  lp::ColumnLp lp_;
  lp::LinearProgram mirror_;                          // same rows and columns, for the MILP
  std::vector<int> window_row_;                       // window -> row
  std::vector<int> presence_row_;                     // t * P + place -> link row, or -1
  std::vector<int> arrival_row_;                      // t * P + place -> link row, or -1
  std::vector<int> static_columns_;                   // the u and v link columns
  std::vector<int> artificial_column_;                // window -> its artificial column
  std::vector<std::pair<int, RobotPath>> paths_;      // column -> (robot, path); -1 = artificial
  std::map<std::pair<int, int>, int> occupancy_row_;  // (t, place) -> row
  std::map<std::pair<int, int>, int> swap_row_;       // (t, slot of the lower place) -> row
  std::vector<std::vector<int>> window_of_room_;      // room -> windows
  std::unordered_multimap<uint64_t, int> column_of_hash_;  // path hash -> column
  std::vector<double> duals_;
  std::vector<int> row_kind_;  // 0 convexity, 1 window, 2 occupancy, 3 swap, 4 link, 5 cut
  std::vector<VisitCut> cuts_;
  std::vector<int> cut_row_;                     // cut -> row
  std::vector<std::vector<int>> cuts_of_place_;  // place -> its room's cuts
  std::vector<int> fixed_;                       // columns fixed by fix()
  std::vector<int> switched_off_;
};

}  // namespace recur::plan
