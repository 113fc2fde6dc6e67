// The (runs, steps) hull of a room's visit patterns by parametric dynamic programming: the
// cheapest pattern for weights (a, b) is a shortest path over the room's occupied steps, and
// the hull's vertices are found by Eisner and Severance's method (query the normal of the
// segment between two known vertices; a point below it is a new vertex, none means a facet).
// Only facets that a query has confirmed are returned, so every cut is valid by construction.
#include "recur/plan/visit_cuts.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace recur::plan {

using scenario::PlanProblem;

namespace {

constexpr int64_t kNone = std::numeric_limits<int64_t>::max();
constexpr int kOpen = std::numeric_limits<int>::max();

struct Cell {
  int64_t value = kNone;
  int runs = 0;
  int steps = 0;
};

// next[l] for l in [f, T - 1]: the least last step of the windows (cut to f..T-1, those
// without f) that begin after l; kOpen when none does. A window whose steps all lie outside
// f..T-1 makes f (and every later first step) impossible: returns false.
bool next_window_ends(const std::vector<const CoverWindow*>& windows, int f, int T,
                      std::vector<int>& next) {
  std::vector<int> least_end_at(T + 1, kOpen);
  for (const CoverWindow* w : windows) {
    int lo = kOpen, hi = -1;
    bool hit = false;
    for (int t : w->steps) {
      if (t == f) hit = true;
      if (t < f || t > T - 1) continue;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    if (hit) continue;
    if (hi < 0) return false;
    // [lo, hi] holds the window's remaining steps (they are contiguous; where they were not,
    // asking for a visit in the whole span would only weaken the cut, never break it).
    least_end_at[lo] = std::min(least_end_at[lo], hi);
  }
  next.assign(T + 1, kOpen);
  for (int l = T - 2; l >= f; --l) next[l] = std::min(next[l + 1], least_end_at[l + 1]);
  return true;
}

}  // namespace

VisitPattern cheapest_visit_pattern(const PlanProblem& problem,
                                    const std::vector<const CoverWindow*>& windows, int room,
                                    int64_t arrivals, int64_t presence) {
  VisitPattern best;
  if (windows.empty()) {
    best.value = 0;
    return best;
  }
  const int T = problem.period;
  std::vector<char> allowed(T + 1, 1);
  allowed[0] = allowed[T] = 0;  // step 0 and T: every robot is at its start (not this room)
  for (int t : problem.rooms[room].blocked_steps)
    if (t >= 0 && t < T) allowed[t == 0 ? T : t] = 0;
  std::vector<int> next;
  std::vector<Cell> g(T + 1);
  // f: the pattern's first step. Each f is a linear problem (steps before f are empty).
  for (int f = 1; f <= T - 1; ++f) {
    if (!allowed[f]) continue;
    if (!next_window_ends(windows, f, T, next)) break;  // later f leave the window unhit too
    std::fill(g.begin(), g.end(), Cell{});
    g[f] = {arrivals + presence, 1, 1};
    for (int t = f + 1; t <= T - 1; ++t) {
      if (!allowed[t]) continue;
      Cell c;
      if (g[t - 1].value != kNone)
        c = {g[t - 1].value + presence, g[t - 1].runs, g[t - 1].steps + 1};
      // A new run after a gap from l: no window may lie within l+1..t-1. next[] grows with
      // l, so the admissible l form a suffix of f..t-2.
      for (int l = t - 2; l >= f && next[l] >= t; --l) {
        if (g[l].value == kNone) continue;
        const int64_t v = g[l].value + arrivals + presence;
        if (v < c.value) c = {v, g[l].runs + 1, g[l].steps + 1};
      }
      g[t] = c;
    }
    for (int l = f; l <= T - 1; ++l)
      if (next[l] == kOpen && g[l].value != kNone &&
          g[l].value < (best.value < 0 ? kNone : best.value))
        best = {g[l].value, g[l].runs, g[l].steps};
  }
  return best;
}

std::vector<VisitCut> visit_cuts(const PlanProblem& problem, const RoomCover& cover) {
  std::vector<VisitCut> out;
  if (problem.initial) return out;
  const int T = problem.period;
  std::vector<std::vector<const CoverWindow*>> of_room(problem.rooms.size());
  for (const CoverWindow& w : cover.windows) of_room[w.room].push_back(&w);
  for (size_t j = 0; j < problem.rooms.size(); ++j) {
    const int room = static_cast<int>(j);
    const int place = problem.rooms[j].place;
    const bool home = std::any_of(problem.robots.begin(), problem.robots.end(),
                                  [&](const scenario::PlanRobot& r) { return r.start == place; });
    if (home || of_room[j].empty()) continue;
    auto query = [&](int64_t a, int64_t b) {
      return cheapest_visit_pattern(problem, of_room[j], room, a, b);
    };
    const int64_t M = T + 1;  // runs and steps are at most T: M makes a weight lexicographic
    const VisitPattern fewest_runs = query(M, 1), fewest_steps = query(1, M);
    if (fewest_runs.value < 0 || fewest_steps.value < 0) continue;  // the LP reports the room
    auto add = [&](int64_t a, int64_t b, int64_t rhs) {
      const int64_t d = std::gcd(std::gcd(a, b), rhs);
      if (rhs > 0 && d > 0) out.push_back({room, a / d, b / d, rhs / d});
    };
    add(1, 0, fewest_runs.runs);
    add(0, 1, fewest_steps.steps);
    // Segments between hull vertices, left (fewer runs, more steps) to right.
    std::vector<std::pair<VisitPattern, VisitPattern>> todo;
    if (fewest_runs.runs < fewest_steps.runs && fewest_runs.steps > fewest_steps.steps)
      todo.emplace_back(fewest_runs, fewest_steps);
    while (!todo.empty()) {
      const auto [p, q] = todo.back();
      todo.pop_back();
      const int64_t a = p.steps - q.steps, b = q.runs - p.runs;
      const int64_t on_line = a * p.runs + b * p.steps;
      const VisitPattern r = query(a, b);
      if (r.value >= on_line) {
        add(a, b, on_line);  // nothing below the segment: it is a facet
      } else if (p.runs < r.runs && r.runs < q.runs && p.steps > r.steps && r.steps > q.steps) {
        todo.emplace_back(p, r);
        todo.emplace_back(r, q);
      }
    }
  }
  return out;
}

}  // namespace recur::plan
