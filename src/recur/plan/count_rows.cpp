#include "recur/plan/count_rows.h"

#include <algorithm>
#include <deque>

namespace recur::plan {

using scenario::PlanProblem;

bool count_family_valid(const RoomCover& cover, const CountFamily& family) {
  if (family.rooms.empty() || family.intervals.empty()) return false;
  for (size_t i = 0; i < family.intervals.size(); ++i) {
    const int first = family.intervals[i].first, last = family.intervals[i].second;
    if (first < 1 || last < first) return false;
    if (i > 0 && first <= family.intervals[i - 1].second) return false;  // disjoint, in order
    for (int room : family.rooms) {
      const bool inside = std::any_of(
          cover.windows.begin(), cover.windows.end(), [&, room = room](const CoverWindow& w) {
            return w.room == room && !w.steps.empty() &&
                   std::all_of(w.steps.begin(), w.steps.end(),
                               [&](int t) { return t >= first && t <= last; });
          });
      if (!inside) return false;
    }
  }
  return true;
}

int count_visits(const PlanProblem& problem, const CountFamily& family, size_t i,
                 const RobotPath& path) {
  const auto [first, last] = family.intervals[i];
  int n = 0;
  for (int room : family.rooms) {
    const int place = problem.rooms[room].place;
    for (int t = first; t <= last && t < static_cast<int>(path.place.size()); ++t)
      if (path.place[t] == place && (t == first || path.place[t - 1] != place)) ++n;
  }
  return n;
}

TrackedCount tracked_count(const PlanProblem& problem, const CountFamily& family,
                           const std::vector<double>& rho) {
  TrackedCount tc;
  const int T = problem.period;
  tc.in_set.assign(problem.places.size(), 0);
  for (int room : family.rooms) tc.in_set[problem.rooms[room].place] = 1;
  tc.interval_of.assign(T + 1, -1);
  tc.interval_start.assign(T + 1, 0);
  for (size_t i = 0; i < family.intervals.size(); ++i) {
    const auto [first, last] = family.intervals[i];
    for (int t = std::max(first, 0); t <= std::min(last, T); ++t)
      tc.interval_of[t] = static_cast<int>(i);
    if (first >= 0 && first <= T) tc.interval_start[first] = 1;
  }
  tc.rho = rho;
  tc.cap = static_cast<int>(family.rooms.size());
  return tc;
}

std::vector<CountFamily> part_count_families(const PlanProblem& problem, const RoomCover& cover,
                                             const std::vector<int>& owner, int size, int offset) {
  std::vector<CountFamily> out;
  const int P = static_cast<int>(problem.places.size());
  std::vector<int> room_of_place(P, -1);
  for (size_t j = 0; j < problem.rooms.size(); ++j)
    room_of_place[problem.rooms[j].place] = static_cast<int>(j);
  for (size_t r = 0; r < problem.robots.size(); ++r) {
    // Distances from the robot's charger inside its part.
    std::vector<int> dist(P, -1);
    std::deque<int> queue{problem.robots[r].start};
    dist[problem.robots[r].start] = 0;
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      for (int q : problem.doors[p])
        if (q < static_cast<int>(owner.size()) && dist[q] < 0 && owner[q] == static_cast<int>(r)) {
          dist[q] = dist[p] + 1;
          queue.push_back(q);
        }
    }
    std::vector<std::pair<int, int>> rooms;  // (-distance, room)
    for (int p = 0; p < P; ++p)
      if (dist[p] > 0 && room_of_place[p] >= 0) rooms.emplace_back(-dist[p], room_of_place[p]);
    std::sort(rooms.begin(), rooms.end());
    CountFamily family;
    for (size_t i = 0; i < rooms.size() && static_cast<int>(i) < size; ++i)
      family.rooms.push_back(rooms[i].second);
    if (family.rooms.empty()) continue;
    int length = 0;
    for (const CoverWindow& w : cover.windows)
      if (std::find(family.rooms.begin(), family.rooms.end(), w.room) != family.rooms.end())
        length = std::max(length, static_cast<int>(w.steps.size()));
    if (length == 0) continue;
    for (int first = 1 + offset; first + length - 1 <= problem.period; first += length)
      family.intervals.emplace_back(first, first + length - 1);
    if (count_family_valid(cover, family)) out.push_back(std::move(family));
  }
  return out;
}

}  // namespace recur::plan
