// check_schedule: an independent re-simulation of a schedule in the integer model.
//
// It applies scenario-format.md's "Meaning" literally (moves along doors, no shared place,
// no swap through a door, charge and contamination updates, BC, CT, UT, FR, ωR, ωC and the
// energy sum) without any of the search's encodings, so every schedule the exact search
// returns is verified by code that shares nothing with the search but the problem.
#include <algorithm>
#include <string>

#include "recur/scenario/exact/exact_search.h"

namespace recur::scenario {

ScheduleCheck check_schedule(const PlanProblem& problem,
                             const std::vector<std::vector<int>>& place,
                             const std::vector<int>& robot_omega,
                             const std::vector<int>& room_omega, bool interchangeable,
                             bool room_recurrence) {
  ScheduleCheck out;
  const int T = problem.period;
  const size_t k = problem.robots.size(), m = problem.rooms.size();
  ExactSchedule& tr = out.trajectory;
  tr.place = place;
  tr.robot_omega = robot_omega;
  tr.room_omega = room_omega;
  auto fail = [&](const std::string& why) {
    out.ok = false;
    out.failure = why;
    return out;
  };
  // Replanning: rows are steps t0..T, from the observed state instead of the worst of ω.
  const PlanStart* start = problem.initial ? &*problem.initial : nullptr;
  const int t0 = start ? start->step : 0;
  if (static_cast<int>(place.size()) != T - t0 + 1 || robot_omega.size() != k ||
      room_omega.size() != m)
    return fail("schedule has the wrong shape");
  auto closed = [&](int p) {
    return start && std::find(start->closed.begin(), start->closed.end(), p) != start->closed.end();
  };
  std::vector<int> room_at(problem.places.size(), -1);
  for (size_t j = 0; j < m; ++j) room_at[problem.rooms[j].place] = static_cast<int>(j);
  auto blocked = [&](int p, int t) {
    const int j = room_at[p];
    if (j < 0) return false;
    const auto& b = problem.rooms[j].blocked_steps;
    return std::find(b.begin(), b.end(), t % T) != b.end();
  };
  auto name = [&](int p) { return problem.places[p].name; };
  std::vector<int> charge(k), cont(m);
  for (size_t r = 0; r < k; ++r) charge[r] = start ? start->charge[r] : robot_omega[r];
  for (size_t j = 0; j < m; ++j) cont[j] = start ? start->contamination[j] : room_omega[j];
  for (int t = t0; t <= T; ++t) {
    const int i = t - t0;  // row of step t
    if (place[i].size() != k)
      return fail("schedule has the wrong shape at step " + std::to_string(t));
    for (size_t r = 0; r < k; ++r) {
      const int p = place[i][r];
      if (p < 0 || p >= static_cast<int>(problem.places.size())) return fail("bad place index");
      for (size_t o = 0; o < r; ++o)
        if (place[i][o] == p)
          return fail("two robots in " + name(p) + " at step " + std::to_string(t));
      if (t == t0 && p != (start ? start->place[r] : problem.robots[r].start))
        return fail(problem.robots[r].name + " does not start at its start place");
      if (t > t0 && closed(p))
        return fail(problem.robots[r].name + " enters the closed place " + name(p) + " at step " +
                    std::to_string(t));
      if (t > t0) {
        const int q = place[i - 1][r];
        const auto& doors = problem.doors[q];
        if (p != q && std::find(doors.begin(), doors.end(), p) == doors.end())
          return fail(problem.robots[r].name + " jumps from " + name(q) + " to " + name(p) +
                      " at step " + std::to_string(t));
        for (size_t o = 0; o < k; ++o)
          if (o != r && p != q && place[i - 1][o] == p && place[i][o] == q)
            return fail("robots swap through a door at step " + std::to_string(t));
        const PlanRobot& robot = problem.robots[r];
        charge[r] = problem.places[p].is_charger ? std::min(charge[r] + robot.charge, robot.capacity)
                                                 : std::max(charge[r] - robot.discharge, 0);
      }
      if (charge[r] <= 0) return fail("BC " + problem.robots[r].name + " at step " + std::to_string(t));
      if (blocked(p, t)) return fail("UT " + name(p) + " at step " + std::to_string(t));
    }
    if (t > t0)
      for (size_t j = 0; j < m; ++j) {
        const bool occupied =
            std::find(place[i].begin(), place[i].end(), problem.rooms[j].place) != place[i].end();
        cont[j] = occupied ? 0 : cont[j] + problem.rooms[j].rate;
      }
    for (size_t j = 0; j < m; ++j) {
      if (cont[j] >= problem.rooms[j].threshold)
        return fail("CT " + name(problem.rooms[j].place) + " at step " + std::to_string(t));
      tr.worst_contamination = std::max(tr.worst_contamination, cont[j]);
    }
    if (t < T)
      for (size_t r = 0; r < k; ++r) tr.energy += problem.robots[r].capacity - charge[r];
    tr.charge.push_back(charge);
    tr.contamination.push_back(cont);
  }
  // The ω belongs to the home: the robot ending on a home needs the charge the home's robot
  // started with (with interchangeable robots, a robot of the same class may take its place).
  for (size_t r = 0; r < k; ++r) {
    const int end = place[T - t0][r];
    size_t owner = r;
    if (end != problem.robots[r].start) {
      owner = k;
      if (interchangeable)
        for (size_t o = 0; o < k; ++o) {
          const PlanRobot &a = problem.robots[r], &b = problem.robots[o];
          if (b.start == end && a.capacity == b.capacity && a.charge == b.charge &&
              a.discharge == b.discharge && a.omega == b.omega)
            owner = o;
        }
    }
    if (owner == k) return fail("FR " + problem.robots[r].name + " is not back at its start");
    if (charge[r] < robot_omega[owner]) return fail("omegaR " + problem.robots[r].name);
  }
  for (size_t j = 0; j < m; ++j)
    if (room_recurrence && cont[j] > room_omega[j]) return fail("omegaC " + name(problem.rooms[j].place));
  out.ok = true;
  return out;
}

}  // namespace recur::scenario
