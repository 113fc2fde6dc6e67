#pragma once
// A fast first schedule for large buildings: split the places among the robots (each place
// to the nearest robot's start, a multi-source breadth-first search, so every part is
// connected and holds its robot's charger), give each robot a patrol of its part (a closed
// walk from its charger through every room, nearest room first), and run the patrol n
// times a period, evenly spaced, waiting on the charger in between. The least n and shift
// whose schedule keeps the robot's own rooms, its battery and the use windows is taken.
// With a start state (replanning) each robot first walks home from where it is, around the
// places closed by robots that are down (which belong to nobody), and patrols the rest of the
// period; those walks cross other parts, so the robots' schedules may conflict there (the
// caller checks the schedule as a whole).
// Parts are disjoint, so the robots' schedules never conflict (without a start state). A heuristic:
// it proves nothing when it fails, and its schedule is re-checked like every other.
#include <optional>
#include <string>
#include <vector>

#include "recur/plan/cover_windows.h"
#include "recur/plan/robot_pricing.h"

namespace recur::plan {

struct PatrolPlan {
  std::optional<std::vector<RobotPath>> paths;  ///< one per robot, when every part worked
  std::vector<int> owner;                       ///< robot of each place (-1: none)
  std::string why;                              ///< why it failed, in the building's words
};

PatrolPlan patrol_schedule(const scenario::PlanProblem& problem, const RoomCover& cover);

}  // namespace recur::plan
