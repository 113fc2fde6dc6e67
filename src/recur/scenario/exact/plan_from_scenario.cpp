// Conversion between Scenario (the YAML's domain data) and PlanProblem; no algorithm.
#include "recur/scenario/exact/plan_from_scenario.h"

#include <cstdint>
#include <string>
#include <vector>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

// The reader caps numbers at 10^9, so they fit an int; anything else is a bug.
int as_int(int64_t v) {
  RECUR_REQUIRE(v >= INT32_MIN && v <= INT32_MAX, "scenario value beyond int");
  return static_cast<int>(v);
}

}  // namespace

PlanProblem plan_problem_from(const Scenario& s) {
  PlanProblem p;
  p.name = s.name;
  p.period = as_int(s.period());
  for (const Place& place : s.places) p.add_place(place.name, place.kind == PlaceKind::Charger);
  for (const Door& d : s.doors) p.add_door(s.places[d.a].name, s.places[d.b].name);
  for (const Room& room : s.rooms) {
    PlanRoom r;
    r.place = static_cast<int>(room.place);
    r.rate = as_int(room.rate);
    r.threshold = as_int(room.threshold);
    if (room.omega) r.omega = as_int(*room.omega);
    for (uint32_t t : room.blocked_steps) r.blocked_steps.push_back(static_cast<int>(t));
    p.rooms.push_back(r);
  }
  for (const Robot& robot : s.robots) {
    PlanRobot r;
    r.name = robot.name;
    r.start = static_cast<int>(robot.start);
    r.capacity = as_int(robot.capacity);
    r.charge = as_int(robot.charge);
    r.discharge = as_int(robot.discharge);
    if (robot.omega) r.omega = as_int(*robot.omega);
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
