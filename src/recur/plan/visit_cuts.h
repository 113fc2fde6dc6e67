#pragma once
// Valid inequalities on a room's visits that the covering LP misses (docs/large-scale-method.md,
// "Visit cuts"). The LP may cover a room's windows with fractions of paths: with threshold 39
// over 96 steps, 0.82 of a path that visits the room three times covers every window, although
// no integer schedule visits it fewer than three times. For room j let A_j be the number of
// arrivals of robots in j (steps t in 1..T with a robot in j at t and elsewhere at t - 1) and
// S_j the number of robot-steps in j (steps 1..T). In every schedule the steps with a robot in
// j form runs, each begun by an arrival, that hit every window of j; so every point (A_j, S_j)
// of a schedule lies above the set of (runs, steps) of such visit patterns, and each facet
// a * A_j + b * S_j >= c (a, b >= 0, integers) of that set's convex hull is valid. The facets
// come from an exact dynamic programme over the room's steps alone, so they are instant.
#include <cstdint>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

/// arrivals * A_j + presence * S_j >= rhs for room `room` (index into PlanProblem::rooms).
struct VisitCut {
  int room = 0;
  int64_t arrivals = 0;
  int64_t presence = 0;
  int64_t rhs = 0;
};

/// The least value of arrivals * runs + presence * steps over the sets of steps that a room
/// can hold a robot at (1..T-1, outside its use windows) and that hit all its windows, with
/// one minimiser's (runs, steps); nullopt-like {-1} when no such set exists.
struct VisitPattern {
  int64_t value = -1;
  int runs = 0;
  int steps = 0;
};
VisitPattern cheapest_visit_pattern(const scenario::PlanProblem& problem,
                                    const std::vector<const CoverWindow*>& windows, int room,
                                    int64_t arrivals, int64_t presence);

/// The facets of every room's (runs, steps) hull that are not trivial (rhs > 0). Rooms that
/// are a robot's start (a robot may stay there across the period's end) get none, and so does
/// a problem that starts mid-period; the cuts are then simply absent, never wrong.
std::vector<VisitCut> visit_cuts(const scenario::PlanProblem& problem, const RoomCover& cover);

}  // namespace recur::plan
