// Conversion between Scenario (the YAML's domain data) and PlanProblem; no algorithm.
#include "recur/scenario/exact/plan_from_scenario.h"

#include <string>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

int small(int64_t v, const std::string& what) {
  if (v < 0 || v > 250) throw Error::input(what + " = " + std::to_string(v) +
                                           " is outside 0..250, the exact method's range");
  return static_cast<int>(v);
}

}  // namespace

PlanProblem plan_problem_from(const Scenario& s) {
  PlanProblem p;
  p.name = s.name;
  p.period = small(s.period(), "period");
  for (const Place& place : s.places) p.add_place(place.name, place.kind == PlaceKind::Charger);
  for (const Door& d : s.doors) p.add_door(s.places[d.a].name, s.places[d.b].name);
  for (const Room& room : s.rooms) {
    PlanRoom r;
    r.place = static_cast<int>(room.place);
    r.rate = small(room.rate, "room " + room.name + " rate");
    r.threshold = small(room.threshold, "room " + room.name + " threshold");
    if (room.omega) r.omega = small(*room.omega, "room " + room.name + " omega");
    for (uint32_t t : room.blocked_steps) r.blocked_steps.push_back(static_cast<int>(t));
    p.rooms.push_back(r);
  }
  for (const Robot& robot : s.robots) {
    PlanRobot r;
    r.name = robot.name;
    r.start = static_cast<int>(robot.start);
    r.capacity = small(robot.capacity, "robot " + robot.name + " capacity");
    r.charge = small(robot.charge, "robot " + robot.name + " charge");
    r.discharge = small(robot.discharge, "robot " + robot.name + " discharge");
    if (robot.omega) r.omega = small(*robot.omega, "robot " + robot.name + " omega");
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
