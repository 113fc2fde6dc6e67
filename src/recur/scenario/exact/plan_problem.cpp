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

namespace {

// The start state of a replanning problem: one place and charge per robot, one contamination
// per room, all within range, no two robots in one place or in a closed one, every ω fixed.
template <class Fail>
void validate_start(const PlanProblem& problem, Fail&& fail) {
  const PlanStart& s = *problem.initial;
  const int n = static_cast<int>(problem.places.size());
  if (s.step < 0 || s.step >= problem.period) fail("start step must be in 0..T-1");
  if (s.place.size() != problem.robots.size() || s.charge.size() != problem.robots.size())
    fail("start state needs one place and one charge per robot");
  if (s.contamination.size() != problem.rooms.size())
    fail("start state needs one contamination per room");
  for (int p : s.closed)
    if (p < 0 || p >= n) fail("closed place with a bad index");
  for (size_t r = 0; r < problem.robots.size(); ++r) {
    const PlanRobot& robot = problem.robots[r];
    if (s.place[r] < 0 || s.place[r] >= n) fail("robot " + robot.name + ": bad start-state place");
    for (size_t o = 0; o < r; ++o)
      if (s.place[o] == s.place[r]) fail("robot " + robot.name + " shares its place with another");
    if (std::find(s.closed.begin(), s.closed.end(), s.place[r]) != s.closed.end())
      fail("robot " + robot.name + " stands in a closed place");
    if (s.charge[r] < 1 || s.charge[r] > robot.capacity)
      fail("robot " + robot.name + ": start-state charge must be in 1..capacity");
    if (!robot.omega) fail("robot " + robot.name + ": a start state needs a fixed omega");
  }
  for (size_t j = 0; j < problem.rooms.size(); ++j) {
    const PlanRoom& room = problem.rooms[j];
    const std::string& name = problem.places[room.place].name;
    if (s.contamination[j] < 0 || s.contamination[j] >= room.threshold)
      fail("room " + name + ": start-state contamination must be in 0..threshold-1");
    if (!room.omega) fail("room " + name + ": a start state needs a fixed omega");
  }
}

}  // namespace

void validate(const PlanProblem& problem) {
  const int n = static_cast<int>(problem.places.size());
  auto fail = [&](const std::string& what) {
    throw Error::input("plan problem" + (problem.name.empty() ? "" : " " + problem.name) + ": " +
                       what);
  };
  if (problem.period < 1) fail("period must be at least 1");
  if (n < 1) fail("no places");
  if (static_cast<int>(problem.doors.size()) != n) fail("doors must have one list per place");
  for (int p = 0; p < n; ++p) {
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
    if (room.rate < 0) fail("room " + name + ": rate must be non-negative");
    if (room.threshold < 1) fail("room " + name + ": threshold must be at least 1");
    if (room.omega && (*room.omega < 0 || *room.omega >= room.threshold))
      fail("room " + name + ": omega must be in 0..threshold-1");
    for (int t : room.blocked_steps)
      if (t < 0 || t >= problem.period) fail("room " + name + ": blocked step out of 0..T-1");
  }
  for (int p = 0; p < n; ++p)
    if (!problem.places[p].is_charger && room_count[p] == 0)
      fail("place " + problem.places[p].name + " is neither a charger nor a room");
  if (problem.robots.empty()) fail("no robots");
  std::vector<int> starts;
  for (const PlanRobot& robot : problem.robots) {
    if (robot.start < 0 || robot.start >= n) fail("robot " + robot.name + ": bad start");
    if (std::find(starts.begin(), starts.end(), robot.start) != starts.end())
      fail("robot " + robot.name + " shares its start with another robot");
    starts.push_back(robot.start);
    if (robot.capacity < 1) fail("robot " + robot.name + ": capacity must be at least 1");
    if (robot.charge < 0 || robot.discharge < 0)
      fail("robot " + robot.name + ": charge and discharge must be non-negative");
    if (robot.omega && (*robot.omega < 1 || *robot.omega > robot.capacity))
      fail("robot " + robot.name + ": omega must be in 1..capacity");
  }
  if (problem.initial) validate_start(problem, fail);
}

void check_exact_limits(const PlanProblem& problem) {
  // The exact search packs a state into bytes: larger values are valid problems it does not
  // handle (exit 3), never bad input.
  constexpr int kMax = 250;
  auto beyond = [](const std::string& what) {
    throw Error::unsupported("the exact method handles " + what +
                             " (--method large-scale and grid have no such limit)");
  };
  auto small = [&](int v, const std::string& what) {
    if (v < 0 || v > kMax)
      beyond(what + " up to " + std::to_string(kMax) + ", not " + std::to_string(v));
  };
  small(problem.period, "a period (steps)");
  if (problem.places.size() > static_cast<size_t>(kMax))
    beyond("up to " + std::to_string(kMax) + " places (rooms and chargers), not " +
           std::to_string(problem.places.size()));
  if (problem.robots.size() > 8) beyond("up to 8 robots, not " + std::to_string(problem.robots.size()));
  for (size_t q = 0; q < problem.doors.size(); ++q)
    if (problem.doors[q].size() > 31)
      beyond("up to 31 doors at a place, not " + std::to_string(problem.doors[q].size()) + " (at " +
             problem.places[q].name + ")");
  for (const PlanRoom& room : problem.rooms) {
    const std::string& name = problem.places[room.place].name;
    small(room.rate, "a room rate (" + name + ")");
    small(room.threshold, "a room threshold (" + name + ")");
    if (room.omega) small(*room.omega, "a room omega (" + name + ")");
  }
  for (const PlanRobot& robot : problem.robots) {
    small(robot.capacity, "a robot capacity (" + robot.name + ")");
    small(robot.charge, "a robot charge (" + robot.name + ")");
    small(robot.discharge, "a robot discharge (" + robot.name + ")");
    if (robot.omega) small(*robot.omega, "a robot omega (" + robot.name + ")");
  }
}

bool within_exact_limits(const PlanProblem& problem) {
  try {
    check_exact_limits(problem);
    return true;
  } catch (const Error&) {
    return false;
  }
}

PlanProblem with_robots(const PlanProblem& problem, const std::vector<int>& robot_indices) {
  PlanProblem sub = problem;
  sub.robots.clear();
  for (int i : robot_indices) {
    RECUR_REQUIRE(i >= 0 && i < static_cast<int>(problem.robots.size()), "robot index");
    sub.robots.push_back(problem.robots[i]);
  }
  if (problem.initial) {
    sub.initial->place.clear();
    sub.initial->charge.clear();
    for (int i : robot_indices) {
      sub.initial->place.push_back(problem.initial->place[i]);
      sub.initial->charge.push_back(problem.initial->charge[i]);
    }
  }
  return sub;
}

}  // namespace recur::scenario
