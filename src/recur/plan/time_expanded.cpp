// solve_time_expanded: the time-expanded MILP of the whole problem on CBC (time_expanded.h).
//
// Variables, for robot r, place p and step t: x[r][p][t] (r stands in p at t, t = 0..T),
// y[r][p][q][t] (r moves from p at t to q at t + 1, q = p staying; q a door's other end) and
// c[r][t] in [1, capacity] (its charge; >= 1 is BC). Rows:
// - flow: sum_q y[r][p][q][t] = x[r][p][t] and sum_p y[r][p][q][t] = x[r][q][t+1]; x at step
//   0 and T fixed to the start place (FR), x fixed to 0 where a room is in use (UT);
// - no shared place: sum_r x[r][p][t] <= 1; no swap: each door carries at most one robot per
//   step, in either direction (two robots through one door at one step either meet in a
//   place or swap);
// - charge: c[r][t] <= c[r][t-1] + charge on a charger, <= c[r][t-1] - discharge elsewhere,
//   written as c[r][t] - c[r][t-1] - (charge + discharge) * on[r][t] <= -discharge with on the
//   sum of x over chargers, and the cap as the column's bound; the floor at 0 never binds
//   because c >= 1. ωR: c[r][T] >= c[r][0] (auto; c[r][0] is the chosen start charge) or
//   c[r][0] = ω <= c[r][T] (fixed);
// - CT and ωC: every window of cover_windows holds a robot.
// The charges are upper bounds on the integer model's, so any integer x with feasible c is a
// schedule (from the start charge rounded up the true charges stay at or above c, the update
// being monotone and commuting with rounding up), and maximising sum c gives the true charges:
// the MILP's optimum is the problem's least energy, and CBC's bound bounds it.
#include "recur/plan/time_expanded.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "recur/base/error.h"
#include "recur/lp/linear_program.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/visit_cuts.h"

namespace recur::plan {

using scenario::ExactStatus;
using scenario::PlanProblem;

namespace {

// The moves from each place: staying, then through each door.
std::vector<std::vector<int>> moves_of(const PlanProblem& problem) {
  std::vector<std::vector<int>> moves(problem.places.size());
  for (size_t p = 0; p < problem.places.size(); ++p) {
    moves[p].push_back(static_cast<int>(p));
    for (int q : problem.doors[p]) moves[p].push_back(q);
  }
  return moves;
}

// The greatest start charge robot r's walk repeats from (the auto ω), or 0 when none does.
int greatest_omega(const PlanProblem& problem, int r, const std::vector<std::vector<int>>& place) {
  const scenario::PlanRobot& robot = problem.robots[r];
  for (int c0 = robot.capacity; c0 >= 1; --c0) {
    int c = c0;
    bool ok = true;
    for (int t = 1; t <= problem.period && ok; ++t) {
      c = problem.places[place[t][r]].is_charger ? std::min(c + robot.charge, robot.capacity)
                                                 : std::max(c - robot.discharge, 0);
      ok = c > 0;
    }
    if (ok && c >= c0) return c0;
  }
  return 0;
}

}  // namespace

std::vector<std::string> battery_budget(const PlanProblem& problem, double time_limit_s,
                                        int threads) {
  const int T = problem.period;
  int64_t total = 0;
  std::string each;
  for (const scenario::PlanRobot& robot : problem.robots) {
    const int away = robot.charge + robot.discharge > 0
                         ? T * robot.charge / (robot.charge + robot.discharge)
                         : T;
    total += away;
    each += (each.empty() ? "" : ", ") + robot.name + " " + std::to_string(away);
  }
  TimeExpandedOptions o;
  o.time_limit_s = time_limit_s;
  o.away_steps = true;
  o.threads = threads;
  const TimeExpandedResult r = solve_time_expanded(problem, o);
  if (r.status == ExactStatus::Infeasible) return {r.reason};
  if (r.lower_bound <= total) return {};
  return {"keeping every room needs at least " + std::to_string(r.lower_bound) +
          " robot-steps off the chargers per period, but the robots can be away at most " +
          std::to_string(total) + " together (" + each + " of " + std::to_string(T) +
          " steps: what a robot uses away it must charge back before the period repeats)"};
}

int64_t time_expanded_size(const PlanProblem& problem) {
  int64_t per_step = 0;
  for (size_t p = 0; p < problem.places.size(); ++p)
    per_step += 2 + static_cast<int64_t>(problem.doors[p].size());
  return per_step * static_cast<int64_t>(problem.robots.size()) * (problem.period + 1);
}

TimeExpandedResult solve_time_expanded(const PlanProblem& problem,
                                       const TimeExpandedOptions& options) {
  if (problem.initial)
    throw Error::unsupported("the time-expanded MILP of a problem with a start state");
  scenario::validate(problem);
  const auto clock_start = std::chrono::steady_clock::now();
  TimeExpandedResult out;
  auto finish = [&](ExactStatus status, std::string reason) {
    out.status = status;
    out.reason = std::move(reason);
    out.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    return out;
  };
  const RoomCover cover =
      cover_windows(problem, options.room_recurrence, options.max_contamination);
  if (!cover.impossible.empty()) return finish(ExactStatus::Infeasible, cover.impossible.front());

  const int T = problem.period, k = static_cast<int>(problem.robots.size());
  const int n = static_cast<int>(problem.places.size());
  const auto moves = moves_of(problem);
  std::vector<std::vector<char>> blocked(n, std::vector<char>(T + 1, 0));
  for (const scenario::PlanRoom& room : problem.rooms)
    for (int t : room.blocked_steps) {
      blocked[room.place][t % T] = 1;
      if (t % T == 0) blocked[room.place][T] = 1;
    }

  lp::LinearProgram lp;
  auto column = [&](double cost, double lower, double upper, bool integer) {
    lp::Column c;
    c.cost = cost;
    c.lower = lower;
    c.upper = upper;
    c.integer = integer;
    return lp.add_column(std::move(c));
  };
  auto entry = [&](int col, int row, double value) {
    lp.columns[col].rows.push_back(row);
    lp.columns[col].values.push_back(value);
  };
  // x[r][t][p], c[r][t]
  std::vector<std::vector<std::vector<int>>> x(k, std::vector<std::vector<int>>(T + 1));
  std::vector<std::vector<int>> c(k, std::vector<int>(T + 1));
  for (int r = 0; r < k; ++r) {
    const scenario::PlanRobot& robot = problem.robots[r];
    for (int t = 0; t <= T; ++t) {
      for (int p = 0; p < n; ++p) {
        const bool fixed_home = t == 0 || t == T;
        const double upper = blocked[p][t] || (fixed_home && p != robot.start) ? 0 : 1;
        const double lower = fixed_home && p == robot.start ? 1 : 0;
        x[r][t].push_back(column(0, lower, upper, true));
      }
      // Energy counts steps 0..T-1: capacity - c, i.e. the constant minus c.
      const bool fixed0 = t == 0 && robot.omega;
      const double lo = fixed0 ? *robot.omega : 1, hi = fixed0 ? *robot.omega : robot.capacity;
      c[r][t] = column(options.energy && !options.away_steps && t < T ? -1.0 : 0.0, lo, hi, false);
      if (options.away_steps && t > 0)
        for (int p = 0; p < n; ++p)
          if (!problem.places[p].is_charger) lp.columns[x[r][t][p]].cost = 1;
    }
  }
  // Flow through each move; crossing[t][door] lists the move columns through a door.
  std::vector<std::vector<std::vector<int>>> crossing(T);
  std::vector<std::vector<int>> door_id(n, std::vector<int>(n, -1));
  int doors = 0;
  for (int p = 0; p < n; ++p)
    for (int q : problem.doors[p])
      if (p < q) door_id[p][q] = door_id[q][p] = doors++;
  for (auto& per_step : crossing) per_step.resize(doors);
  std::vector<std::vector<int>> arrivals(n);  // move columns into a place from another

  for (int r = 0; r < k; ++r)
    for (int t = 0; t < T; ++t) {
      std::vector<int> out_row(n), in_row(n);
      for (int p = 0; p < n; ++p) {
        out_row[p] = lp.add_row(0, 0);
        entry(x[r][t][p], out_row[p], -1);
        in_row[p] = lp.add_row(0, 0);
        entry(x[r][t + 1][p], in_row[p], -1);
      }
      for (int p = 0; p < n; ++p)
        for (int q : moves[p]) {
          if (lp.columns[x[r][t][p]].upper == 0 || lp.columns[x[r][t + 1][q]].upper == 0) continue;
          const int y = column(0, 0, 1, true);
          entry(y, out_row[p], 1);
          entry(y, in_row[q], 1);
          if (q != p) crossing[t][door_id[p][q]].push_back(y);
          if (q != p) arrivals[q].push_back(y);
        }
    }
  // No shared place, no swap.
  if (k > 1) {
    for (int t = 1; t < T; ++t)
      for (int p = 0; p < n; ++p) {
        const int row = lp.add_row(-lp::kInfinity, 1);
        for (int r = 0; r < k; ++r) entry(x[r][t][p], row, 1);
      }
    for (int t = 0; t < T; ++t)
      for (const std::vector<int>& through : crossing[t]) {
        if (through.size() < 2) continue;
        const int row = lp.add_row(-lp::kInfinity, 1);
        for (int y : through) entry(y, row, 1);
      }
  }
  // Charge rows and ωR.
  for (int r = 0; r < k && !options.away_steps; ++r) {
    const scenario::PlanRobot& robot = problem.robots[r];
    for (int t = 1; t <= T; ++t) {
      const int row = lp.add_row(-lp::kInfinity, -robot.discharge);
      entry(c[r][t], row, 1);
      entry(c[r][t - 1], row, -1);
      for (int p = 0; p < n; ++p)
        if (problem.places[p].is_charger)
          entry(x[r][t][p], row, -static_cast<double>(robot.charge + robot.discharge));
    }
    const int row = lp.add_row(0, lp::kInfinity);
    entry(c[r][T], row, 1);
    entry(c[r][0], row, -1);
  }
  // CT and ωC windows.
  for (const CoverWindow& win : cover.windows) {
    const int row = lp.add_row(1, lp::kInfinity);
    const int place = problem.rooms[win.room].place;
    for (int t : win.steps)
      for (int r = 0; r < k; ++r) entry(x[r][t][place], row, 1);
  }
  // Visit cuts (visit_cuts.h): a * arrivals + b * robot-steps in a room >= c; they close
  // much of the LP's gap on rooms that need several visits, and CBC's proofs get shorter.
  if (options.visit_cuts)
    for (const VisitCut& cut : visit_cuts(problem, cover)) {
      const int row = lp.add_row(static_cast<double>(cut.rhs), lp::kInfinity);
      const int place = problem.rooms[cut.room].place;
      if (cut.arrivals != 0)
        for (int y : arrivals[place]) entry(y, row, static_cast<double>(cut.arrivals));
      if (cut.presence != 0)
        for (int r = 0; r < k; ++r)
          for (int t = 1; t <= T; ++t)
            entry(x[r][t][place], row, static_cast<double>(cut.presence));
    }
  out.rows = static_cast<int>(lp.rows.size());
  out.columns = static_cast<int>(lp.columns.size());
  (void)options.start;
  lp::MipOptions mo;
  mo.time_limit_s = options.time_limit_s;
  mo.threads = options.threads;
  const lp::MipSolution mip = lp::solve_mip(lp, mo);
  int64_t constant = 0;
  for (const scenario::PlanRobot& robot : problem.robots)
    constant += options.away_steps ? 0 : static_cast<int64_t>(robot.capacity) * T;
  if (options.away_steps) {
    // Only the bound is wanted (a schedule without batteries is no schedule).
    if (mip.status == lp::Status::Infeasible)
      return finish(ExactStatus::Infeasible,
                    "the rooms cannot be kept even with endless batteries");
    if (std::isfinite(mip.best_bound) && mip.best_bound > -lp::kInfinity / 2)
      out.lower_bound = static_cast<int64_t>(std::ceil(mip.best_bound - 1e-6));
    return finish(mip.status == lp::Status::Optimal ? ExactStatus::Optimal : ExactStatus::Unknown,
                  "robot-steps off a charger");
  }
  if (options.energy && std::isfinite(mip.best_bound) && mip.best_bound > -lp::kInfinity / 2)
    out.lower_bound =
        std::max<int64_t>(0, static_cast<int64_t>(std::ceil(constant + mip.best_bound - 1e-6)));
  if (mip.status == lp::Status::Infeasible)
    return finish(ExactStatus::Infeasible, "the time-expanded MILP has no solution (CBC)");
  if (mip.values.empty())
    return finish(ExactStatus::Unknown, "no schedule within the MILP's budget");
  std::vector<std::vector<int>> place(T + 1, std::vector<int>(k, -1));
  for (int r = 0; r < k; ++r)
    for (int t = 0; t <= T; ++t)
      for (int p = 0; p < n; ++p)
        if (mip.values[x[r][t][p]] > 0.5) place[t][r] = p;
  std::vector<int> robot_omega(k);
  for (int r = 0; r < k; ++r)
    robot_omega[r] =
        problem.robots[r].omega ? *problem.robots[r].omega : greatest_omega(problem, r, place);
  const auto room_omega = room_omega_of(problem, place, options.room_recurrence);
  scenario::ScheduleCheck check = scenario::check_schedule(problem, place, robot_omega, room_omega,
                                                           false, options.room_recurrence);
  if (!check.ok)
    throw Error::internal("the time-expanded MILP's schedule fails its own check: " +
                          check.failure);
  out.schedule = std::move(check.trajectory);
  if (options.energy) out.lower_bound = std::min(out.lower_bound, out.schedule->energy);
  const bool proven = mip.status == lp::Status::Optimal;
  if (!options.energy) return finish(ExactStatus::Feasible, "a schedule (feasibility only)");
  if (proven || out.lower_bound >= out.schedule->energy) {
    out.lower_bound = out.schedule->energy;
    return finish(ExactStatus::Optimal, "CBC proved the MILP optimal");
  }
  return finish(ExactStatus::Feasible, "the MILP's budget stopped the proof");
}

}  // namespace recur::plan
