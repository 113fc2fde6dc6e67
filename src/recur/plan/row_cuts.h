#pragma once
// Subset-row cuts (rank-1 Chvátal-Gomory cuts with multiplier 1/2) on three windows of a room,
// for the Lagrangian bound (subgradient.h). In every schedule each of the three windows holds
// a robot, so the robots' paths cover them at least three times in all, and summing each
// path's ceil(n / 2) (n: how many of the three it covers) gives at least ceil(3 / 2) = 2:
//
//   sum over robots of ceil(n_r / 2) >= 2.
//
// The covering rows count a path's visits in a window, so a robot's relaxed day may be a
// mixture of days that each cover a room's windows by halves (docs/large-scale-method.md,
// "Limits"); two such half-days that each cover two of the three windows are worth 1 here,
// not 2. A path's term is not a sum over its steps, so a robot's programme prices it exactly
// only by carrying which of the three windows it has covered (robot_pricing.h, TrackedCut);
// a robot that does not track a cut is priced with n_r's upper bound, its visit count in the
// three windows (what the covering rows count), which only lowers the bound: it stays valid.
#include <array>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

/// Three windows (indices into RoomCover::windows) of one room.
struct RowCut {
  int room = 0;
  std::array<int, 3> windows{};
};

/// How often a window counts a path: presence at its first step plus each arrival at a later
/// step (the master's u/v link counting, which the covering rows and the bound share).
double window_visits(const CoverWindow& w, int room_place, const RobotPath& path);

/// ceil(n / 2) for the n of the cut's windows that hold the path in the room at some step.
int row_cut_coefficient(const scenario::PlanProblem& problem, const RoomCover& cover,
                        const RowCut& cut, const RobotPath& path);

/// The upper bound a robot that does not track the cut is priced with: its visits in the
/// three windows, counted as window_visits counts them.
double row_cut_relaxed(const scenario::PlanProblem& problem, const RoomCover& cover,
                       const RowCut& cut, const RobotPath& path);

/// The cut's windows in the form the pricing carries.
TrackedCut tracked_cut(const scenario::PlanProblem& problem, const RoomCover& cover,
                       const RowCut& cut, double mu);

/// Cuts that the relaxation's recent paths violate on average (`history`: per step, each
/// robot's priced path), at most one per room (the most violated of the triples i, i + n/3,
/// i + 2n/3 of its n windows in time order), most violated first, at most `max_cuts`, none
/// already in `known`. Only for problems without a start state.
std::vector<RowCut> separate_row_cuts(const scenario::PlanProblem& problem, const RoomCover& cover,
                                      const std::vector<std::vector<RobotPath>>& history,
                                      const std::vector<RowCut>& known, int max_cuts);

/// Cuts and who prices them: the separated cuts (separate_row_cuts) in order, each kept only
/// when the robot owning its room (`owner`: robot of each place, -1 for none, patrol.h) and
/// every robot whose paths in `history` touch the room can still price it exactly (at
/// most `per_robot` cuts each; the pricing's states grow 8-fold per cut). A robot that prices
/// a cut by its visit counts loses up to one multiplier per covered window against the exact
/// ceil, which on the measured floors cancels the cut's gain (docs/large-scale-method.md).
struct RowCutSelection {
  std::vector<RowCut> cuts;
  std::vector<std::vector<int>> tracking;  ///< per robot, indices into cuts
};
RowCutSelection select_row_cuts(const scenario::PlanProblem& problem, const RoomCover& cover,
                                const std::vector<std::vector<RobotPath>>& history,
                                const std::vector<int>& owner, int per_robot, int max_cuts);

}  // namespace recur::plan
