#pragma once
// The pricing problem of column generation: the cheapest single-robot schedule under
// additive prices on its steps. A robot alone is a shortest path in its (step, place,
// charge) graph: moves along doors or staying, charge up on a charger (capped) and down
// elsewhere, never 0 (BC), never in a room at a blocked step (UT), home at step T with at
// least its start charge (FR, ωR). The search is exact (dynamic programming over that
// graph), which is what makes the Lagrangian lower bound of the master valid.
#include <array>
#include <cstdint>
#include <vector>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

/// Prices of a robot's steps, indexed by step t (0..T) and place p as t * P + p, and of its
/// moves, indexed by step t (0..T-1, the move from t to t+1) and door slot (offsets of
/// PlanProblem::doors) as t * D + slot. A price is a cost: a dual reward is negative.
struct StepPrices {
  int places = 0;
  int door_slots = 0;            ///< D: total size of the doors lists
  std::vector<int> door_offset;  ///< first slot of each place's doors (size P + 1)
  std::vector<double> at;        ///< being at p at step t (any way)
  std::vector<double> arrive;    ///< arriving at p at step t from another place
  std::vector<double> stay;      ///< having been at p at step t - 1 already
  std::vector<double> move;      ///< taking door slot s from step t to t + 1

  explicit StepPrices(const scenario::PlanProblem& problem);
  void clear();
};

/// A single robot's schedule: its place at steps 0..T and its start charge (ω). With a start
/// state (replanning from step t0) the steps before t0 repeat the observed place, start_charge
/// is the robot's fixed ω (the least charge at T) and energy counts steps t0..T-1.
struct RobotPath {
  std::vector<int> place;
  int start_charge = 0;
  int64_t energy = 0;  ///< sum over t < T of capacity - charge
  double cost = 0;     ///< energy_weight * energy plus its prices
};

/// Subset-row cuts (row_cuts.h) that a robot's programme prices exactly: for each, the room's
/// place, the steps of its three windows and its multiplier mu. A path that holds the robot in
/// the place at some step of n of the three windows earns -mu * ceil(n / 2), which depends on
/// which windows it has already covered: the programme carries that as 3 bits per cut (at
/// most 4 cuts, i.e. 4096 times the states, and as many times the parent table's memory).
struct TrackedCut {
  int place = 0;
  std::array<std::vector<int>, 3> steps;
  double mu = 0;
};

/// A capped visit count that a robot's programme prices exactly (count_rows.h): within each
/// of its disjoint step intervals, each visit to one of its places (presence at the
/// interval's first step, or an arrival later) earns -rho of the interval, until `cap`
/// visits in that interval; the count restarts at each interval. Carried as a counter
/// 0..cap, i.e. cap + 1 times the states.
struct TrackedCount {
  std::vector<char> in_set;          ///< per place: counts
  std::vector<int> interval_of;      ///< per step 0..T: its interval, or -1
  std::vector<char> interval_start;  ///< per step 0..T: first step of an interval
  std::vector<double> rho;           ///< per interval
  int cap = 1;
};

/// Makes `path`'s places at steps 1..T-1 and the reverse of its moves unaffordable in
/// `prices` (+1e9 each): a robot priced then either avoids the path (no shared place, no swap
/// through a door) or costs at least 1e8, which callers read as "no path around it".
void forbid_path(const scenario::PlanProblem& problem, const RobotPath& path, StepPrices& prices);

/// The cheapest path of robot `robot` for each admissible start charge (the fixed ω, or
/// every charge 1..capacity for auto ω), cheapest first; empty when the robot cannot keep
/// BC, UT and FR on its own. With a start state: the one cheapest path from the observed place
/// and charge at t0, outside the closed places after t0, home at T with at least its ω.
/// `energy_weight` 0 prices feasibility only.
/// `tracked` and `counts` (no start state only) add those cuts' and counts' bonuses to the
/// cost.
std::vector<RobotPath> price_robot(const scenario::PlanProblem& problem, int robot,
                                   const StepPrices& prices, double energy_weight = 1.0,
                                   const std::vector<TrackedCut>& tracked = {},
                                   const std::vector<TrackedCount>& counts = {});

}  // namespace recur::plan
