#include "recur/plan/patrol.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <optional>

namespace recur::plan {

using scenario::PlanProblem;
using scenario::PlanRobot;

namespace {

// Places closed by robots that are down (replanning): nobody's part, nobody's way.
std::vector<char> closed_places(const PlanProblem& problem) {
  std::vector<char> closed(problem.places.size(), 0);
  if (problem.initial)
    for (int p : problem.initial->closed) closed[p] = 1;
  return closed;
}

std::vector<int> nearest_start_owner(const PlanProblem& problem) {
  const int P = static_cast<int>(problem.places.size());
  const std::vector<char> closed = closed_places(problem);
  std::vector<int> owner(P, -1);
  std::deque<int> queue;
  for (size_t r = 0; r < problem.robots.size(); ++r) {
    if (closed[problem.robots[r].start]) continue;
    owner[problem.robots[r].start] = static_cast<int>(r);
    queue.push_back(problem.robots[r].start);
  }
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    for (int q : problem.doors[p])
      if (owner[q] < 0 && !closed[q]) {
        owner[q] = owner[p];
        queue.push_back(q);
      }
  }
  return owner;
}

// Shortest path inside the part (places with owner == r), from `from` to `to`, excluding
// `from`; empty when unreachable.
std::vector<int> path_within(const PlanProblem& problem, const std::vector<int>& owner, int r,
                             int from, int to) {
  const int P = static_cast<int>(problem.places.size());
  std::vector<int> parent(P, -2);
  std::deque<int> queue{from};
  parent[from] = -1;
  while (!queue.empty() && parent[to] == -2) {
    const int p = queue.front();
    queue.pop_front();
    for (int q : problem.doors[p])
      if (owner[q] == r && parent[q] == -2) {
        parent[q] = p;
        queue.push_back(q);
      }
  }
  std::vector<int> out;
  if (parent[to] == -2) return out;
  for (int p = to; p != from; p = parent[p]) out.push_back(p);
  std::reverse(out.begin(), out.end());
  return out;
}

// Closed walk from the robot's start through every room of its part, nearest room first,
// back home after every `chunk` rooms (0: only at the end). Energy grows with the square of
// an excursion's length (charge drops every step off the charger), so several short trips can
// beat one long tour though they walk further.
std::vector<int> patrol_walk(const PlanProblem& problem, const std::vector<int>& owner, int r,
                             const std::vector<int>& rooms, size_t chunk) {
  const int start = problem.robots[r].start;
  std::vector<int> walk{start};
  std::vector<char> seen(problem.places.size(), 0);
  size_t left = rooms.size();
  std::vector<char> wanted(problem.places.size(), 0);
  for (int p : rooms) wanted[p] = 1;
  size_t in_trip = 0;
  while (left > 0) {
    std::vector<int> best;
    for (int p : rooms) {
      if (seen[p]) continue;
      std::vector<int> leg = path_within(problem, owner, r, walk.back(), p);
      if (!leg.empty() && (best.empty() || leg.size() < best.size())) best = std::move(leg);
    }
    if (best.empty()) return {};
    for (int p : best) {
      walk.push_back(p);
      if (wanted[p] && !seen[p]) {
        seen[p] = 1;
        --left;
        ++in_trip;
      }
    }
    if (chunk > 0 && in_trip >= chunk && left > 0) {
      std::vector<int> home = path_within(problem, owner, r, walk.back(), start);
      if (home.empty()) return {};
      walk.insert(walk.end(), home.begin(), home.end());
      in_trip = 0;
    }
  }
  if (walk.back() != start) {
    std::vector<int> home = path_within(problem, owner, r, walk.back(), start);
    if (home.empty()) return {};
    walk.insert(walk.end(), home.begin(), home.end());
  }
  return walk;
}

// Replanning: the shortest way from the robot's observed place to its home outside the
// closed places (through any part), excluding the place itself; empty when it is home.
// nullopt when no way exists.
std::optional<std::vector<int>> way_home(const PlanProblem& problem, int r) {
  const int from = problem.initial->place[r], home = problem.robots[r].start;
  if (from == home) return std::vector<int>{};
  const std::vector<char> closed = closed_places(problem);
  std::vector<int> everyone(problem.places.size(), 0);
  for (size_t p = 0; p < closed.size(); ++p)
    if (closed[p]) everyone[p] = -1;
  std::vector<int> way = path_within(problem, everyone, 0, from, home);
  if (way.empty()) return std::nullopt;
  return way;
}

struct Trial {
  bool ok = false;
  int64_t energy = 0;
  int start_charge = 0;
};

// The robot alone on `place`: BC, UT, home at T, its part's windows; the greatest start
// charge it repeats from (auto ω) or its ω. With a start state it runs from the observed
// charge at t0, stays out of closed places after t0 and ends with at least its ω.
Trial judge(const PlanProblem& problem, int r, const std::vector<int>& place,
            const std::vector<const CoverWindow*>& windows,
            const std::vector<std::vector<char>>& blocked, const std::vector<char>& closed) {
  const PlanRobot& robot = problem.robots[r];
  const int T = problem.period;
  const int t0 = problem.initial ? problem.initial->step : 0;
  Trial out;
  for (int t = t0; t <= T; ++t)
    if (blocked[place[t]][t % T] || (t > t0 && closed[place[t]])) return out;
  for (const CoverWindow* w : windows) {
    const int pj = problem.rooms[w->room].place;
    bool hit = false;
    for (int t : w->steps) hit = hit || place[t] == pj;
    if (!hit) return out;
  }
  auto run = [&](int c0, int64_t& energy) {
    int c = c0;
    energy = robot.capacity - c0;
    for (int t = t0 + 1; t <= T; ++t) {
      c = problem.places[place[t]].is_charger ? std::min(c + robot.charge, robot.capacity)
                                              : c - robot.discharge;
      if (c < 1) return -1;
      if (t < T) energy += robot.capacity - c;
    }
    return c;
  };
  if (problem.initial) {
    int64_t energy = 0;
    if (run(problem.initial->charge[r], energy) >= *robot.omega) out = {true, energy, *robot.omega};
    return out;
  }
  const int hi = robot.omega ? *robot.omega : robot.capacity;
  const int lo = robot.omega ? *robot.omega : 1;
  for (int c0 = hi; c0 >= lo; --c0) {
    int64_t energy = 0;
    const int end = run(c0, energy);
    if (end >= c0) {
      out = {true, energy, c0};
      return out;
    }
  }
  return out;
}

}  // namespace

PatrolPlan patrol_schedule(const PlanProblem& problem, const RoomCover& cover) {
  PatrolPlan out;
  const int T = problem.period;
  const int P = static_cast<int>(problem.places.size());
  const int k = static_cast<int>(problem.robots.size());
  out.owner = nearest_start_owner(problem);
  const std::vector<char> closed = closed_places(problem);
  // Replanning: each robot first walks home from where it is, then patrols from there.
  const int t0 = problem.initial ? problem.initial->step : 0;
  std::vector<std::vector<char>> blocked(P, std::vector<char>(T, 0));
  for (const auto& room : problem.rooms)
    for (int t : room.blocked_steps)
      if (t >= 0 && t < T) blocked[room.place][t] = 1;
  std::vector<RobotPath> paths(k);
  for (int r = 0; r < k; ++r) {
    std::vector<int> rooms;
    std::vector<const CoverWindow*> windows;
    for (const CoverWindow& w : cover.windows) {
      const int pj = problem.rooms[w.room].place;
      if (out.owner[pj] != r) continue;
      windows.push_back(&w);
      if (std::find(rooms.begin(), rooms.end(), pj) == rooms.end()) rooms.push_back(pj);
    }
    for (const CoverWindow& w : cover.windows)
      if (out.owner[problem.rooms[w.room].place] < 0) {
        out.why = problem.places[problem.rooms[w.room].place].name +
                  " is not reachable from "
                  "any robot's start";
        return out;
      }
    const int home = problem.robots[r].start;
    std::vector<int> prefix;
    if (problem.initial) {
      const auto way = way_home(problem, r);
      if (!way) {
        out.why = problem.robots[r].name + " has no way home around the robots that are down";
        return out;
      }
      prefix = *way;
    }
    const int begin = t0 + static_cast<int>(prefix.size());  // home from this step on
    if (begin > T) {
      out.why = problem.robots[r].name + " cannot walk home by the end of the period";
      return out;
    }
    const int span = T - begin;  // steps left for patrols
    Trial best;
    std::vector<int> best_place;
    int longest = 0;
    for (size_t chunk : {size_t{0}, size_t{1}, size_t{2}, size_t{3}, size_t{4}, size_t{6}}) {
      if (chunk >= rooms.size() && chunk > 0) break;
      const std::vector<int> walk = rooms.empty()
                                        ? std::vector<int>{home, home}
                                        : patrol_walk(problem, out.owner, r, rooms, chunk);
      if (walk.empty()) {
        out.why = problem.robots[r].name + "'s part has a room it cannot reach";
        return out;
      }
      const int L = static_cast<int>(walk.size()) - 1;  // steps of one patrol
      longest = std::max(longest, L);
      bool found = false;
      for (int n = rooms.empty() ? 0 : 1; n * L <= span && !found; ++n) {
        const int spacing = n ? span / n : span;
        for (int shift = 0; shift < std::max(1, spacing); ++shift) {
          std::vector<int> place(T + 1, home);
          for (int t = 0; t <= t0 && problem.initial; ++t) place[t] = problem.initial->place[r];
          for (size_t i = 0; i < prefix.size(); ++i) place[t0 + 1 + i] = prefix[i];
          bool fits = true;
          for (int i = 0; i < n && fits; ++i) {
            const int s = begin + shift + static_cast<int>(static_cast<int64_t>(i) * span / n);
            if (s + L > T) fits = false;
            for (int j = 0; j <= L && fits; ++j) place[s + j] = walk[j];
          }
          if (!fits) continue;
          Trial trial = judge(problem, r, place, windows, blocked, closed);
          if (trial.ok) found = true;
          if (trial.ok && (!best.ok || trial.energy < best.energy)) {
            best = trial;
            best_place = place;
          }
        }
      }
      if (rooms.empty()) break;
    }
    if (!best.ok) {
      out.why = problem.robots[r].name + " cannot keep its part (" + std::to_string(rooms.size()) +
                " rooms, patrols of up to " + std::to_string(longest) +
                " steps) by evenly spaced patrols";
      return out;
    }
    paths[r].place = best_place;
    paths[r].start_charge = best.start_charge;
    paths[r].energy = best.energy;
  }
  out.paths = std::move(paths);
  return out;
}

}  // namespace recur::plan
