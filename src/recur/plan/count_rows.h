#pragma once
// Capped count rows for the Lagrangian bound (subgradient.h). For a set Q of rooms and a step
// interval I that holds a whole window of each room of Q, every schedule visits each room of
// Q within I, so summing over robots the number of rooms of Q each one covers in I gives at
// least |Q|. A robot's number of covered rooms is at most min(|Q|, its visits to Q in I)
// (visits counted as the covering rows count them: presence at I's first step, arrivals
// later), so
//
//   sum over robots of min(|Q|, visits_r(Q, I)) >= |Q|
//
// holds for every schedule. The covering rows count every visit, so in the relaxation a robot
// whose day tours a wing twice as often as needed covers it at half weight (docs/large-scale-
// method.md, "Limits"); the cap counts the second tour for nothing. min() is not a sum over a
// path's steps: a robot's programme prices it exactly only with a counter 0..|Q| in its
// state (robot_pricing.h, TrackedCount); a robot that does not carry it is priced with its
// plain visit count, an upper bound, which keeps the bound valid.
#include <utility>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

/// Rooms (indices into PlanProblem::rooms) and disjoint step intervals [first, last] within
/// 1..T, in time order; one row per interval.
struct CountFamily {
  std::vector<int> rooms;
  std::vector<std::pair<int, int>> intervals;
};

/// Whether every room of the family has a window (RoomCover) inside each of its intervals,
/// which is what makes its rows valid; families that fail are never used.
bool count_family_valid(const RoomCover& cover, const CountFamily& family);

/// A path's visits to the family's rooms in interval i (presence at the first step, arrivals
/// later), the count its rows' relaxed pricing uses.
int count_visits(const scenario::PlanProblem& problem, const CountFamily& family, size_t i,
                 const RobotPath& path);

/// The family in the form the pricing carries, with the rows' multipliers `rho` (one per
/// interval).
TrackedCount tracked_count(const scenario::PlanProblem& problem, const CountFamily& family,
                           const std::vector<double>& rho);

/// Families for the floor's parts (`owner`: robot of each place, patrol.h): for each part the
/// `size` rooms farthest from its charger (the ones a robot must tour the whole wing for),
/// with the largest window length L among them, and intervals [1 + offset, L + offset],
/// [L + 1 + offset, 2L + offset], ... inside 1..T. Only valid families are returned.
std::vector<CountFamily> part_count_families(const scenario::PlanProblem& problem,
                                             const RoomCover& cover, const std::vector<int>& owner,
                                             int size, int offset);

}  // namespace recur::plan
