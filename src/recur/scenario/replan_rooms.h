#pragma once
// Which rooms a planning problem cannot keep, and from when (`recur replan` without a
// schedule, docs/replan.md). Dropping a room's requirements (its contamination no longer
// counts; UT stays, it protects people) relaxes the problem; rooms are added back one at a
// time in file order while a schedule still exists, which gives a maximal set of rooms that
// can be kept together. The others cannot be kept in addition to it.
#include <string>
#include <vector>

#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_problem.h"
#include "recur/scenario/replan.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

struct RoomAnalysis {
  /// The rooms outside the kept set, each with the first step it breaks CT (or, when it
  /// does not, ωC at T) on the least-energy schedule that keeps the kept set, and whether it
  /// cannot be kept even alone.
  std::vector<LostRoom> rooms;
  /// When no schedule exists even with every room dropped: the robots that alone cannot keep
  /// BC and come home with their ω (sentences); empty otherwise.
  std::vector<std::string> robots;
};

/// The analysis of an infeasible problem `p` (with or without a start state) of scenario `s`
/// (same rooms, in file order). Throws Error{Limit} when a budget stops a search before it
/// decides, as an undecided room must not be reported lost.
RoomAnalysis rooms_not_kept(const PlanProblem& p, const Scenario& s, const ExactOptions& eo);

}  // namespace recur::scenario
