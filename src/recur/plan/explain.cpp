#include "recur/plan/explain.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>

#include "recur/plan/large_scale.h"
#include "recur/plan/time_expanded.h"

namespace recur::plan {

using scenario::PlanProblem;

namespace {

using Clock = std::chrono::steady_clock;

// The size of a time-expanded MILP (time_expanded_size) worth a re-solve: the clinic's 2,000
// decides within seconds; far larger ones rarely finish within a re-solve's budget.
constexpr int64_t kSmallMilp = 6000;

// The least value in (from, limit] for which `works` holds, assuming it is monotone; by
// doubling the step, then bisection. nullopt when even `limit` fails (or time ran out).
std::optional<int> least_that_works(int from, int limit, const std::function<bool(int)>& works) {
  int lo = from, hi = -1;  // lo fails; hi works
  for (int step = 1; lo < limit; step *= 2) {
    const int v = std::min(limit, from + step);
    if (works(v)) {
      hi = v;
      break;
    }
    lo = v;
  }
  if (hi < 0) return std::nullopt;
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (works(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

std::vector<std::string> smallest_changes(const PlanProblem& problem,
                                          const ExplainOptions& options) {
  const auto t0 = Clock::now();
  auto left = [&] {
    return options.time_limit_s - std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto has_schedule = [&](const PlanProblem& changed) {
    if (left() <= 0.05) return false;
    LargeScaleOptions lo;
    lo.time_limit_s = std::min(options.per_solve_s, left());
    lo.threads = 1;
    try {
      const LargeScaleResult r = solve_large_scale(changed, lo);
      if (r.schedule) return true;
      if (changed.initial || time_expanded_size(changed) > kSmallMilp || left() <= 0.05)
        return false;
      TimeExpandedOptions to;
      to.time_limit_s = std::min(options.milp_per_solve_s, left());
      to.energy = false;
      to.threads = options.threads;
      return solve_time_expanded(changed, to).schedule.has_value();
    } catch (const std::exception&) {
      return false;  // a change the planner refuses (e.g. out of range) is no suggestion
    }
  };
  std::vector<std::string> out;
  const int T = problem.period;
  std::vector<int> rooms = options.rooms;
  for (int j = 0; j < static_cast<int>(problem.rooms.size()); ++j)
    if (std::find(rooms.begin(), rooms.end(), j) == rooms.end()) rooms.push_back(j);
  auto name = [&](int j) { return problem.places[problem.rooms[j].place].name; };

  // A robot's charge rate: what it can spend away from the charger grows with it.
  auto charges = [&] {
    for (size_t r = 0; r < problem.robots.size() && left() > 0 && out.size() < 6; ++r) {
      const auto& robot = problem.robots[r];
      auto with_charge = [&](int charge) {
        PlanProblem p = problem;
        p.robots[r].charge = charge;
        return has_schedule(p);
      };
      if (auto c = least_that_works(robot.charge, std::max(robot.charge + 1, robot.capacity),
                                    with_charge))
        out.push_back("raise " + robot.name + "'s charge rate from " +
                      std::to_string(robot.charge) + " to " + std::to_string(*c) + " per step");
    }
  };
  if (options.batteries_first) charges();
  for (int j : rooms) {
    if (left() <= 0) break;
    const auto& room = problem.rooms[j];
    if (room.rate <= 0) continue;
    const int limit = room.rate * (T + 1) + room.omega.value_or(0) + 1;
    auto with_threshold = [&](int thr) {
      PlanProblem p = problem;
      p.rooms[j].threshold = thr;
      return has_schedule(p);
    };
    if (auto thr = least_that_works(room.threshold, limit, with_threshold))
      out.push_back("raise " + name(j) + "'s threshold from " + std::to_string(room.threshold) +
                    " to " + std::to_string(*thr));
    if (!room.blocked_steps.empty() && left() > 0) {
      PlanProblem p = problem;
      p.rooms[j].blocked_steps.clear();
      if (has_schedule(p)) out.push_back("drop " + name(j) + "'s use windows");
    }
    if (out.size() >= 4) break;
  }
  for (size_t r = 0; r < problem.robots.size() && left() > 0 && out.size() < 6; ++r) {
    const auto& robot = problem.robots[r];
    auto with_capacity = [&](int cap) {
      PlanProblem p = problem;
      p.robots[r].capacity = cap;
      return has_schedule(p);
    };
    if (auto cap = least_that_works(robot.capacity, robot.capacity + T * robot.discharge + 1,
                                    with_capacity))
      out.push_back("raise " + robot.name + "'s capacity from " + std::to_string(robot.capacity) +
                    " to " + std::to_string(*cap));
  }
  if (!options.batteries_first) charges();
  if (!problem.robots.empty() && left() > 0) {
    for (size_t c = 0; c < problem.places.size(); ++c) {
      if (!problem.places[c].is_charger) continue;
      const bool taken = std::any_of(problem.robots.begin(), problem.robots.end(),
                                     [&](const auto& b) { return b.start == static_cast<int>(c); });
      if (taken) continue;
      PlanProblem p = problem;
      scenario::PlanRobot extra = problem.robots.front();
      extra.name = "a robot like " + extra.name;
      extra.start = static_cast<int>(c);
      p.robots.push_back(extra);
      if (has_schedule(p)) {
        out.push_back("add one robot like " + problem.robots.front().name + " on charger " +
                      problem.places[c].name);
        break;
      }
    }
  }
  return out;
}

}  // namespace recur::plan
