#include "recur/plan/row_cuts.h"

#include <algorithm>
#include <map>
#include <utility>

namespace recur::plan {

using scenario::PlanProblem;

double window_visits(const CoverWindow& w, int room_place, const RobotPath& path) {
  double n = 0;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const int t = w.steps[i];
    if (path.place[t] != room_place) continue;
    if (i == 0 || path.place[t - 1] != room_place) n += 1;
  }
  return n;
}

int row_cut_coefficient(const PlanProblem& problem, const RoomCover& cover, const RowCut& cut,
                        const RobotPath& path) {
  const int place = problem.rooms[cut.room].place;
  int covered = 0;
  for (int w : cut.windows) {
    const auto& steps = cover.windows[w].steps;
    if (std::any_of(steps.begin(), steps.end(), [&](int t) { return path.place[t] == place; }))
      ++covered;
  }
  return (covered + 1) / 2;
}

double row_cut_relaxed(const PlanProblem& problem, const RoomCover& cover, const RowCut& cut,
                       const RobotPath& path) {
  const int place = problem.rooms[cut.room].place;
  double n = 0;
  for (int w : cut.windows) n += window_visits(cover.windows[w], place, path);
  return n;
}

TrackedCut tracked_cut(const PlanProblem& problem, const RoomCover& cover, const RowCut& cut,
                       double mu) {
  TrackedCut t;
  t.place = problem.rooms[cut.room].place;
  for (int j = 0; j < 3; ++j) t.steps[j] = cover.windows[cut.windows[j]].steps;
  t.mu = mu;
  return t;
}

namespace {

// Each room's windows in the order of their first steps.
std::map<int, std::vector<int>> windows_by_room(const RoomCover& cover) {
  std::map<int, std::vector<int>> by_room;
  for (size_t w = 0; w < cover.windows.size(); ++w)
    by_room[cover.windows[w].room].push_back(static_cast<int>(w));
  for (auto& [room, list] : by_room)
    std::stable_sort(list.begin(), list.end(), [&](int a, int b) {
      return cover.windows[a].steps.front() < cover.windows[b].steps.front();
    });
  return by_room;
}

double average_lhs(const PlanProblem& problem, const RoomCover& cover, const RowCut& cut,
                   const std::vector<std::vector<RobotPath>>& history) {
  double sum = 0;
  for (const auto& step : history)
    for (const RobotPath& p : step) sum += row_cut_coefficient(problem, cover, cut, p);
  return sum / static_cast<double>(history.size());
}

}  // namespace

std::vector<RowCut> separate_row_cuts(const PlanProblem& problem, const RoomCover& cover,
                                      const std::vector<std::vector<RobotPath>>& history,
                                      const std::vector<RowCut>& known, int max_cuts) {
  std::vector<RowCut> out;
  if (history.empty() || problem.initial) return out;
  std::vector<std::pair<double, RowCut>> found;
  for (const auto& [room, list] : windows_by_room(cover)) {
    const int n = static_cast<int>(list.size());
    if (n < 3) continue;
    const bool taken = std::any_of(known.begin(), known.end(),
                                   [&, room = room](const RowCut& c) { return c.room == room; });
    if (taken) continue;
    double best = 2.0 - 0.05;  // violated by more than this, or not at all
    RowCut pick;
    bool any = false;
    for (int i = 0; i < (n + 2) / 3; ++i) {
      RowCut cut;
      cut.room = room;
      cut.windows = {list[i], list[(i + n / 3) % n], list[(i + 2 * n / 3) % n]};
      if (cut.windows[0] == cut.windows[1] || cut.windows[1] == cut.windows[2]) continue;
      const double lhs = average_lhs(problem, cover, cut, history);
      if (lhs < best) best = lhs, pick = cut, any = true;
    }
    if (any) found.emplace_back(best, pick);
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [lhs, cut] : found) {
    if (static_cast<int>(out.size()) >= max_cuts) break;
    out.push_back(cut);
  }
  return out;
}

RowCutSelection select_row_cuts(const PlanProblem& problem, const RoomCover& cover,
                                const std::vector<std::vector<RobotPath>>& history,
                                const std::vector<int>& owner, int per_robot, int max_cuts) {
  RowCutSelection out;
  const size_t k = problem.robots.size();
  out.tracking.assign(k, {});
  for (const RowCut& cut : separate_row_cuts(problem, cover, history, {}, 1 << 20)) {
    if (static_cast<int>(out.cuts.size()) >= max_cuts) break;
    std::vector<size_t> touching;
    const int place = problem.rooms[cut.room].place;
    const int own = place < static_cast<int>(owner.size()) ? owner[place] : -1;
    for (size_t r = 0; r < k; ++r)
      if (static_cast<int>(r) == own ||
          std::any_of(history.begin(), history.end(), [&](const std::vector<RobotPath>& step) {
            return r < step.size() && row_cut_relaxed(problem, cover, cut, step[r]) > 0;
          }))
        touching.push_back(r);
    if (touching.empty() || std::any_of(touching.begin(), touching.end(), [&](size_t r) {
          return static_cast<int>(out.tracking[r].size()) >= per_robot;
        }))
      continue;
    for (size_t r : touching) out.tracking[r].push_back(static_cast<int>(out.cuts.size()));
    out.cuts.push_back(cut);
  }
  return out;
}

}  // namespace recur::plan
