#pragma once
// CT and ωC of a room as covering constraints on its visits. In the integer model a room's
// contamination is 0 at a step with a robot in it and grows by its rate otherwise, so CT and
// ωC hold exactly when every window below holds a visit (docs/large-scale-method.md):
// - K = (threshold - 1) / rate is the longest run of unvisited steps after a visit;
// - auto ω with ωC (the period repeats): every cyclic run of K+1 steps of 1..T;
// - fixed ω: a visit in 1..F+1 with F = (threshold - 1 - ω) / rate, every run of K+1 steps
//   within 1..T, and (with ωC) a visit in T - ω/rate .. T.
// Step 0 is the period's start (its contamination is ω), so visits count at steps 1..T.
// With a start state (PlanProblem::initial, replanning) visits count at steps t0+1..T, the
// first visit is due by the time the room's contamination at t0 reaches its threshold, and a
// room in a closed place (a robot down in it) that would need a visit is impossible.
#include <string>
#include <vector>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::plan {

/// One covering constraint: room `room` (index into PlanProblem::rooms) must hold a robot at
/// one of `steps` (each in 1..T, in the order they follow each other in time; a cyclic
/// window wraps from T to 1).
struct CoverWindow {
  int room = 0;
  std::vector<int> steps;
  std::string why;  ///< "CT", "omegaC" or "CT before the first visit"
};

/// Where and when a room breaks a requirement whatever the robots do.
struct RoomBreak {
  int room = -1;            ///< index into PlanProblem::rooms
  int step = -1;            ///< the step by which it breaks
  std::string requirement;  ///< "CT" or "omegaC"
  bool alone = false;       ///< it breaks even with every robot free to keep it
};

struct RoomCover {
  std::vector<CoverWindow> windows;
  /// Rooms that no schedule can keep (e.g. a fixed ω at or above the threshold), with why.
  std::vector<std::string> impossible;
  std::vector<RoomBreak> impossible_at;  ///< the same rooms, one entry per sentence
};

/// The windows of every room. `max_contamination` >= 0 caps every room's contamination at
/// every step on top of its threshold; `room_recurrence` off drops ωC (rooms start at their
/// fixed ω, auto: 0, and may end anywhere).
RoomCover cover_windows(const scenario::PlanProblem& problem, bool room_recurrence = true,
                        int max_contamination = -1);

/// The ω of each room that a schedule visiting rooms at these steps repeats from: the given
/// value, or for auto the contamination at step T (0 for rate 0, or without ωC).
std::vector<int> room_omega_of(const scenario::PlanProblem& problem,
                               const std::vector<std::vector<int>>& place, bool room_recurrence);

}  // namespace recur::plan
