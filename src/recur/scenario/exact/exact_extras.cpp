// min_robots and pareto_front: sequences of exact solves.
//
// min_robots enumerates robot subsets by increasing size; the first size with a feasible
// subset is the least number (every smaller subset was found infeasible by a complete
// search, unless a budget interrupted a solve, which the result reports); the subset kept is
// the least-energy one of that size only when every other solve of that size established it
// (`cheapest`). pareto_front is the epsilon-constraint
// method on the worst contamination: solving "least energy subject to contamination <= K
// everywhere" for K = (largest threshold - 1), then K = (worst reached - 1), and so on,
// gives exactly the Pareto-optimal (worst contamination, energy) pairs, because each solve
// is exact: no schedule with contamination <= K costs less, and a point whose successor
// has equal energy is replaced by it.
#include "recur/scenario/exact/exact_extras.h"

#include <algorithm>
#include <utility>

#include "recur/base/timer.h"

namespace recur::scenario {

namespace {

// options.time_limit_s is the budget of the whole sequence: each solve gets what is left.
ExactOptions remaining(const ExactOptions& options, const Timer& timer) {
  ExactOptions o = options;
  if (o.time_limit_s > 0) o.time_limit_s = std::max(0.01, options.time_limit_s - timer.seconds());
  return o;
}

}  // namespace

MinRobotsResult min_robots(const PlanProblem& problem, const ExactOptions& options) {
  const Timer timer;
  MinRobotsResult out;
  const int k = static_cast<int>(problem.robots.size());
  for (int size = 1; size <= k && !out.found; ++size) {
    std::vector<int> pick(size);
    for (int i = 0; i < size; ++i) pick[i] = i;
    // What each solve of this size established about its subset's least energy: nothing
    // below `lower_bound` (infeasible: nothing at all).
    std::vector<std::pair<bool, int64_t>> infeasible_or_bound;
    bool undecided = false;
    size_t best_index = 0;
    while (true) {
      ExactResult r = solve_exact(with_robots(problem, pick), remaining(options, timer));
      ++out.subsets_solved;
      undecided |= r.status == ExactStatus::Unknown;
      infeasible_or_bound.emplace_back(r.status == ExactStatus::Infeasible, r.lower_bound);
      if (r.schedule && (!out.found || r.schedule->energy < out.best.schedule->energy)) {
        out.found = true;
        out.count = size;
        out.robots = pick;
        out.best = std::move(r);
        best_index = infeasible_or_bound.size() - 1;
      }
      int i = size - 1;
      while (i >= 0 && pick[i] == k - size + i) --i;
      if (i < 0) break;
      ++pick[i];
      for (int j = i + 1; j < size; ++j) pick[j] = pick[j - 1] + 1;
    }
    if (!out.found) {
      if (undecided) out.complete = false;
      continue;
    }
    // The subset found is a least-energy one of its size when no other subset can do better:
    // each is infeasible or has a lower bound (its optimum when optimal) at least the energy
    // found (which is at least the found subset's own optimum). A budget that cut another
    // subset's solve leaves that open.
    const int64_t energy = out.best.schedule->energy;
    out.cheapest = true;
    for (size_t i = 0; i < infeasible_or_bound.size(); ++i)
      if (i != best_index && !infeasible_or_bound[i].first && infeasible_or_bound[i].second < energy)
        out.cheapest = false;
  }
  return out;
}

ParetoFront pareto_front(const PlanProblem& problem, const ExactOptions& options) {
  const Timer timer;
  ParetoFront front;
  int limit = 0;
  for (const PlanRoom& room : problem.rooms) limit = std::max(limit, room.threshold - 1);
  while (limit >= 0) {
    ExactOptions opt = remaining(options, timer);
    opt.max_contamination = limit;
    ExactResult r = solve_exact(problem, opt);
    if (r.status == ExactStatus::Unknown) front.complete = false;
    if (!r.schedule) break;
    if (r.status != ExactStatus::Optimal) front.complete = false;
    ParetoPoint point;
    point.worst_contamination = r.schedule->worst_contamination;
    point.energy = r.schedule->energy;
    point.status = r.status;
    point.schedule = std::move(*r.schedule);
    if (!front.points.empty() && front.points.back().energy >= point.energy)
      front.points.back() = std::move(point);
    else
      front.points.push_back(std::move(point));
    limit = front.points.back().worst_contamination - 1;
  }
  return front;
}

}  // namespace recur::scenario
