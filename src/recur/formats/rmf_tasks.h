#pragma once
// A schedule as Open-RMF task requests (rmf_api_msgs' robot_task_request, whose request is
// a task_request with the fleet adapter's clean or patrol description), for a fleet to run
// the plan: one clean task per visit of a robot to a room, and one patrol task per trip of a
// robot (its rooms in order, from leaving its charger to coming back). Start times are the
// scenario's clock on a calendar day (docs/open-rmf.md).
#include <cstdint>
#include <string>

#include "recur/scenario/exports.h"
#include "recur/scenario/scenario.h"

namespace recur::formats {

struct TaskOptions {
  std::string fleet;           ///< the fleet of every robot (robot_task_request.fleet)
  scenario::CalendarDate day;  ///< the first period's day
};

/// The Unix time in milliseconds of minute `minute` after midnight of `day`, the building's
/// clock read as UTC.
int64_t unix_millis(const scenario::CalendarDate& day, int64_t minute);

/// A JSON array of robot_task_request: one "clean" task ({"zone": room}) per stay of a robot
/// in a room, in time order per robot, robots in file order.
std::string rmf_clean_tasks(const scenario::Scenario& s, const scenario::Schedule& schedule,
                            const TaskOptions& o);

/// A JSON array of robot_task_request: one "patrol" task per trip ({"places": [{"waypoint":
/// room, "hold_for": seconds}, ...], "rounds": 1}), a trip being a robot's stays between
/// two stays on chargers.
std::string rmf_patrol_tasks(const scenario::Scenario& s, const scenario::Schedule& schedule,
                             const TaskOptions& o);

}  // namespace recur::formats
