// Conversion between Scenario (the YAML's domain data) and PlanProblem; no algorithm.
#include "recur/scenario/exact/plan_from_scenario.h"

#include <string>
#include <vector>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

// The exact search packs a state into bytes: the scenario reader accepts larger values, which
// the exact method does not handle (exit 3), never bad input (the file is fine).
constexpr int64_t kMax = 250;

[[noreturn]] void beyond(const std::string& what) {
  throw Error::unsupported("the exact method handles " + what +
                           " (--method grid has no such limit)");
}

int small(int64_t v, const std::string& what) {
  if (v < 0 || v > kMax)
    beyond(what + " up to " + std::to_string(kMax) + ", not " + std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace

PlanProblem plan_problem_from(const Scenario& s) {
  PlanProblem p;
  p.name = s.name;
  p.period = small(s.period(), "a period (steps)");
  if (s.places.size() > static_cast<size_t>(kMax))
    beyond("up to " + std::to_string(kMax) + " places (rooms and chargers), not " +
           std::to_string(s.places.size()));
  if (s.robots.size() > 8) beyond("up to 8 robots, not " + std::to_string(s.robots.size()));
  {
    std::vector<size_t> doors(s.places.size(), 0);
    for (const Door& d : s.doors) ++doors[d.a], ++doors[d.b];
    for (size_t q = 0; q < doors.size(); ++q)
      if (doors[q] > 31)
        beyond("up to 31 doors at a place, not " + std::to_string(doors[q]) + " (at " +
               s.places[q].name + ")");
  }
  for (const Place& place : s.places) p.add_place(place.name, place.kind == PlaceKind::Charger);
  for (const Door& d : s.doors) p.add_door(s.places[d.a].name, s.places[d.b].name);
  for (const Room& room : s.rooms) {
    PlanRoom r;
    r.place = static_cast<int>(room.place);
    r.rate = small(room.rate, "a room rate (" + room.name + ")");
    r.threshold = small(room.threshold, "a room threshold (" + room.name + ")");
    if (room.omega) r.omega = small(*room.omega, "a room omega (" + room.name + ")");
    for (uint32_t t : room.blocked_steps) r.blocked_steps.push_back(static_cast<int>(t));
    p.rooms.push_back(r);
  }
  for (const Robot& robot : s.robots) {
    PlanRobot r;
    r.name = robot.name;
    r.start = static_cast<int>(robot.start);
    r.capacity = small(robot.capacity, "a robot capacity (" + robot.name + ")");
    r.charge = small(robot.charge, "a robot charge (" + robot.name + ")");
    r.discharge = small(robot.discharge, "a robot discharge (" + robot.name + ")");
    if (robot.omega) r.omega = small(*robot.omega, "a robot omega (" + robot.name + ")");
    p.robots.push_back(r);
  }
  validate(p);
  return p;
}

Schedule to_schedule(const ExactSchedule& schedule) {
  Schedule out;
  for (const auto& row : schedule.place) {
    out.place.emplace_back();
    for (int p : row) out.place.back().push_back(static_cast<PlaceId>(p));
  }
  return out;
}

Omega to_omega(const ExactSchedule& schedule) {
  Omega o;
  for (int w : schedule.robot_omega) o.robot_charge.push_back(w);
  for (int w : schedule.room_omega) o.room_contamination.push_back(w);
  return o;
}

}  // namespace recur::scenario
