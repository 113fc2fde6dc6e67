// Construction helpers and validation for PlanProblem (plain data, no algorithm).
#include "recur/scenario/exact/plan_problem.h"

#include <algorithm>
#include <string>

#include "recur/base/error.h"

namespace recur::scenario {

int PlanProblem::place_index(const std::string& place_name) const {
  for (size_t i = 0; i < places.size(); ++i)
    if (places[i].name == place_name) return static_cast<int>(i);
  return -1;
}

int PlanProblem::add_place(const std::string& place_name, bool is_charger) {
  places.push_back({place_name, is_charger});
  doors.emplace_back();
  return static_cast<int>(places.size()) - 1;
}

void PlanProblem::add_door(const std::string& a, const std::string& b) {
  const int ia = place_index(a);
  const int ib = place_index(b);
  if (ia < 0 || ib < 0) throw Error::input("door " + a + "-" + b + ": unknown place");
  if (std::find(doors[ia].begin(), doors[ia].end(), ib) == doors[ia].end()) {
    doors[ia].push_back(ib);
    doors[ib].push_back(ia);
  }
}

PlanRoom& PlanProblem::add_room(const std::string& place_name, int rate, int threshold,
                                std::optional<int> omega) {
  int p = place_index(place_name);
  if (p < 0) p = add_place(place_name, false);
  PlanRoom room;
  room.place = p;
  room.rate = rate;
  room.threshold = threshold;
  room.omega = omega;
  rooms.push_back(room);
  return rooms.back();
}

PlanRobot& PlanProblem::add_robot(const std::string& robot_name, const std::string& start,
                                  int capacity, int charge, int discharge,
                                  std::optional<int> omega) {
  const int p = place_index(start);
  if (p < 0) throw Error::input("robot " + robot_name + ": unknown start place " + start);
  PlanRobot robot;
  robot.name = robot_name;
  robot.start = p;
  robot.capacity = capacity;
  robot.charge = charge;
  robot.discharge = discharge;
  robot.omega = omega;
  robots.push_back(robot);
  return robots.back();
}

void validate(const PlanProblem& problem) {
  const int n = static_cast<int>(problem.places.size());
  auto fail = [&](const std::string& what) {
    throw Error::input("plan problem" + (problem.name.empty() ? "" : " " + problem.name) + ": " +
                       what);
  };
  if (problem.period < 1 || problem.period > 250) fail("period must be in 1..250");
  if (n < 1 || n > 250) fail("the number of places must be in 1..250");
  if (static_cast<int>(problem.doors.size()) != n) fail("doors must have one list per place");
  for (int p = 0; p < n; ++p) {
    if (problem.doors[p].size() > 31) fail("place " + problem.places[p].name + " has more than 31 doors");
    for (int q : problem.doors[p]) {
      if (q < 0 || q >= n || q == p) fail("bad door at place " + problem.places[p].name);
      const auto& back = problem.doors[q];
      if (std::find(back.begin(), back.end(), p) == back.end())
        fail("door " + problem.places[p].name + "-" + problem.places[q].name + " is one-way");
    }
  }
  std::vector<int> room_count(n, 0);
  for (const PlanRoom& room : problem.rooms) {
    if (room.place < 0 || room.place >= n) fail("room with a bad place index");
    const std::string& name = problem.places[room.place].name;
    if (problem.places[room.place].is_charger) fail("room " + name + " is a charger");
    if (++room_count[room.place] > 1) fail("room " + name + " is given twice");
    if (room.rate < 0 || room.rate > 250) fail("room " + name + ": rate must be in 0..250");
    if (room.threshold < 1 || room.threshold > 250)
      fail("room " + name + ": threshold must be in 1..250");
    if (room.omega && (*room.omega < 0 || *room.omega >= room.threshold))
      fail("room " + name + ": omega must be in 0..threshold-1");
    for (int t : room.blocked_steps)
      if (t < 0 || t >= problem.period) fail("room " + name + ": blocked step out of 0..T-1");
  }
  for (int p = 0; p < n; ++p)
    if (!problem.places[p].is_charger && room_count[p] == 0)
      fail("place " + problem.places[p].name + " is neither a charger nor a room");
  if (problem.robots.empty()) fail("no robots");
  if (problem.robots.size() > 8) fail("at most 8 robots are supported");
  std::vector<int> starts;
  for (const PlanRobot& robot : problem.robots) {
    if (robot.start < 0 || robot.start >= n) fail("robot " + robot.name + ": bad start");
    if (std::find(starts.begin(), starts.end(), robot.start) != starts.end())
      fail("robot " + robot.name + " shares its start with another robot");
    starts.push_back(robot.start);
    if (robot.capacity < 1 || robot.capacity > 250)
      fail("robot " + robot.name + ": capacity must be in 1..250");
    if (robot.charge < 0 || robot.discharge < 0)
      fail("robot " + robot.name + ": charge and discharge must be non-negative");
    if (robot.omega && (*robot.omega < 1 || *robot.omega > robot.capacity))
      fail("robot " + robot.name + ": omega must be in 1..capacity");
  }
}

PlanProblem with_robots(const PlanProblem& problem, const std::vector<int>& robot_indices) {
  PlanProblem sub = problem;
  sub.robots.clear();
  for (int i : robot_indices) {
    RECUR_REQUIRE(i >= 0 && i < static_cast<int>(problem.robots.size()), "robot index");
    sub.robots.push_back(problem.robots[i]);
  }
  return sub;
}

}  // namespace recur::scenario
