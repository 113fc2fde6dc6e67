// The column generation loop of the large-scale method. Each round solves the restricted
// master LP, adds the occupancy/swap rows its solution violates, prices every robot exactly
// and adds the paths with negative reduced cost; the Lagrangian bound of that round's duals
// is a lower bound on the optimum whatever the state of the LP. Integer schedules come from
// the master as a MILP (CBC over the paths generated so far): early, for a first schedule,
// and at the end for the best one; each is re-simulated by check_schedule before it counts.
#include "recur/plan/large_scale.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "recur/base/error.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/master_problem.h"
#include "recur/plan/neighbourhood.h"
#include "recur/plan/patrol.h"
#include "recur/plan/robot_pricing.h"
#include "recur/plan/subgradient.h"
#include "recur/plan/visit_cuts.h"
#include "recur/plan/warm_start.h"

namespace recur::plan {

using scenario::ExactSchedule;
using scenario::ExactStatus;
using scenario::PlanProblem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Prices every robot, robots spread over `threads` threads (each robot's DP is independent).
std::vector<std::vector<RobotPath>> price_all(const PlanProblem& problem, const StepPrices& prices,
                                              double energy_weight, int threads) {
  const int k = static_cast<int>(problem.robots.size());
  std::vector<std::vector<RobotPath>> out(k);
  const int n = std::max(1, std::min(threads, k));
  std::vector<std::thread> pool;
  pool.reserve(n);
  for (int w = 0; w < n; ++w)
    pool.emplace_back([&, w] {
      for (int r = w; r < k; r += n) out[r] = price_robot(problem, r, prices, energy_weight);
    });
  for (auto& t : pool) t.join();
  return out;
}

std::string steps_text(const std::vector<int>& steps) {
  if (steps.empty()) return "";
  if (steps.size() == 1) return "step " + std::to_string(steps.front());
  return "steps " + std::to_string(steps.front()) + ".." + std::to_string(steps.back());
}

std::string gap_text(int64_t energy, int64_t bound) {
  if (energy <= 0) return "0%";
  const double gap = static_cast<double>(energy - bound) / static_cast<double>(energy);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * gap);
  return buf;
}

}  // namespace

LargeScaleResult solve_large_scale(const PlanProblem& problem, const LargeScaleOptions& options) {
  const auto t0 = Clock::now();
  scenario::validate(problem);
  // The master has a row per room and step and the pricing a table per step, place and
  // charge: beyond these sizes memory, not time, would end the run.
  const double step_places =
      static_cast<double>(problem.period + 1) * static_cast<double>(problem.places.size());
  if (step_places > 2e6)
    throw Error::unsupported("the large-scale method handles up to 2,000,000 steps x places, not " +
                             std::to_string(static_cast<int64_t>(step_places)));
  for (const auto& r : problem.robots)
    if (static_cast<double>(r.capacity + 1) * step_places > 4e8)
      throw Error::unsupported(
          "the large-scale method handles up to 400,000,000 steps x places "
          "x charge levels per robot (" +
          r.name + ")");
  LargeScaleResult out;
  auto elapsed = [&] { return seconds(t0, Clock::now()); };
  auto remaining = [&] {
    return options.time_limit_s > 0 ? options.time_limit_s - elapsed() : 1e18;
  };
  // An LP solve may take what is left of the budget, and at least a moment.
  auto lp_limit = [&] { return std::max(0.05, remaining()); };
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int T = problem.period;
  const int k = static_cast<int>(problem.robots.size());

  RoomCover cover = cover_windows(problem, options.room_recurrence, options.max_contamination);
  if (!cover.impossible.empty()) {
    out.status = ExactStatus::Infeasible;
    out.reason = "a room's omega leaves it no schedule";
    out.blocking = cover.impossible;
    out.blocking_at = cover.impossible_at;
    return out;
  }
  // The price of leaving a window uncovered in the LP: one robot's whole energy for the
  // period, more than re-routing any one robot to cover it can cost. It only steers the LP
  // (uncovered solutions are never schedules, and the bound holds for any duals).
  double penalty = 1;
  for (const auto& r : problem.robots)
    penalty = std::max(penalty, 1.0 + static_cast<double>(T) * r.capacity);
  // Valid inequalities on each room's visits (visit_cuts.h) close most of the covering LP's
  // integrality gap; both bounds below use them.
  std::vector<VisitCut> cuts = visit_cuts(problem, cover);
  MasterProblem master(problem, std::move(cover), penalty, cuts);
  StepPrices prices(problem);

  // Round 0: every robot on its own at no prices; its cheapest schedule bounds its energy.
  auto t_price = Clock::now();
  auto paths = price_all(problem, prices, 1.0, threads);
  out.stats.pricing_s += seconds(t_price, Clock::now());
  int64_t bound = 0;
  for (int r = 0; r < k; ++r) {
    if (paths[r].empty()) {
      out.status = ExactStatus::Infeasible;
      out.reason = "a robot cannot keep BC, UT and FR even on its own";
      out.blocking.push_back(problem.robots[r].name +
                             ": no way to keep its battery above 0, stay out of rooms in use "
                             "and be home at the end of the period");
      out.blocking_at.push_back({});
      return out;
    }
    bound += paths[r].front().energy;
    for (const RobotPath& p : paths[r]) master.add_path(r, p);
  }

  std::optional<ExactSchedule> best;
  // A first schedule from patrols of a partition of the building (patrol.h): instant where
  // it works, and its paths join the master so that the MILP starts from it.
  std::vector<RobotPath> patrol_paths;
  std::vector<int> patrol_owner;  // the patrols' parts, for the subgradient's warm start
  {
    PatrolPlan patrol = patrol_schedule(problem, master.cover());
    patrol_owner = patrol.owner;
    if (patrol.paths)
      patrol_paths = *patrol.paths;
    else
      say("large-scale: no patrol schedule (" + patrol.why + ")");
  }
  auto gap_reached = [&] {
    if (!best) return false;
    if (best->energy <= bound) return true;
    return options.target_gap > 0 && static_cast<double>(best->energy - bound) <=
                                         options.target_gap * static_cast<double>(best->energy);
  };
  // An integer solution of the master: a schedule when it covers every window and has no
  // conflict; conflicts become rows (the caller re-solves the LP before the next MILP).
  // The best schedule as master column values, the MILP's starting point.
  std::vector<double> best_values;
  std::vector<int> best_pick;  // the best schedule's path columns, one per robot
  // One path column per robot: the schedule they make, checked and kept if it is the best.
  // With a start state (replanning from step t0) a schedule's rows are steps t0..T.
  const int first_row = problem.initial ? problem.initial->step : 0;
  auto check_pick = [&](const std::vector<int>& pick) {
    std::vector<std::vector<int>> place(T + 1, std::vector<int>(k));
    std::vector<int> robot_omega(k);
    for (int r = 0; r < k; ++r) {
      const RobotPath& p = master.path(pick[r]);
      for (int t = 0; t <= T; ++t) place[t][r] = p.place[t];
      robot_omega[r] = p.start_charge;
    }
    const auto room_omega = room_omega_of(problem, place, options.room_recurrence);
    place.erase(place.begin(), place.begin() + first_row);
    return scenario::check_schedule(problem, place, robot_omega, room_omega, false,
                                    options.room_recurrence);
  };
  auto accept = [&](const std::vector<int>& pick) -> bool {
    for (int r = 0; r < k; ++r)
      if (pick[r] < 0) return false;
    scenario::ScheduleCheck check = check_pick(pick);
    if (!check.ok)
      throw Error::internal("the large-scale method's schedule fails its own check: " +
                            check.failure);
    if (!best || check.trajectory.energy < best->energy) {
      best = check.trajectory;
      best_pick = pick;
      best_values.assign(master.columns(), 0.0);
      for (int c : pick) best_values[c] = 1.0;
      // The link columns at their best: each visit the schedule makes counts.
      master.complete_links(best_values);
      if (out.stats.first_schedule_s < 0) out.stats.first_schedule_s = elapsed();
      say("large-scale: schedule with energy " + std::to_string(best->energy) + " (lower bound " +
          std::to_string(bound) + ", gap " + gap_text(best->energy, bound) + ")");
    }
    return true;
  };
  // CBC on the master pays off on small masters only: on large ones its root processing
  // alone outlasts any budget we can give it (measured: docs/large-scale-method.md).
  auto small_master = [&] { return master.rows() <= 4000 && master.columns() <= 6000; };
  auto try_mip = [&](double limit_s) -> bool {
    if (limit_s < 0.2) return false;
    auto tm = Clock::now();
    lp::MipOptions mo;
    mo.time_limit_s = limit_s;
    if (best) mo.relative_gap = std::max(options.target_gap, 0.0);
    mo.start = best_values;
    lp::MipSolution mip = lp::solve_mip(master.as_mip(), mo);
    out.stats.mip_s += seconds(tm, Clock::now());
    ++out.stats.mip_solves;
    if (mip.values.empty() || master.uncovered(mip.values) > 1e-6) return false;
    if (master.separate(mip.values, 1e-6) > 0) return false;
    return accept(master.chosen(mip.values));
  };
  // Diving: fix the robot whose path the LP is surest of, re-price the others around it
  // (a few rounds), and repeat until every robot has a path. Cheap and conflict-free by
  // construction; it fails only when the last robots cannot cover what is left.
  auto dive = [&](double until_s) -> bool {
    std::vector<char> done(k, 0);
    bool ok = true;
    for (int fixed = 0; fixed < k && ok; ++fixed) {
      lp::LpSolution lp;
      for (int round = 0; round < 6; ++round) {
        auto tl = Clock::now();
        lp = master.solve_lp(lp_limit());
        out.stats.lp_s += seconds(tl, Clock::now());
        if (lp.status != lp::Status::Optimal) break;
        if (master.separate(lp.primal, 1e-6) > 0) continue;
        if (elapsed() >= until_s) break;
        master.prices(prices);
        master.forbid_fixed(prices);
        auto tp = Clock::now();
        auto more = price_all(problem, prices, 1.0, threads);
        out.stats.pricing_s += seconds(tp, Clock::now());
        int added = 0;
        for (int r = 0; r < k; ++r) {
          if (done[r]) continue;
          int taken = 0;
          for (const RobotPath& p : more[r]) {
            if (p.cost - master.duals()[r] >= -1e-7 || taken >= 2 || p.cost >= 1e8) break;
            if (master.add_path(r, p).added) ++added, ++taken;
          }
        }
        if (!added) break;
      }
      if (lp.status != lp::Status::Optimal ||
          master.columns() != static_cast<int>(lp.primal.size())) {
        auto tl = Clock::now();
        lp = master.solve_lp(lp_limit());
        out.stats.lp_s += seconds(tl, Clock::now());
      }
      if (elapsed() >= until_s) {
        ok = false;
        break;
      }
      int pick = -1;
      double value = -1;
      for (int c = 0; c < static_cast<int>(lp.primal.size()); ++c) {
        const int r = master.path_robot(c);
        if (r < 0 || done[r]) continue;
        if (lp.primal[c] > value + 1e-9) value = lp.primal[c], pick = c;
      }
      if (pick < 0 || value <= 1e-9) {
        ok = false;
        break;
      }
      master.fix(pick);
      done[master.path_robot(pick)] = 1;
    }
    bool found = false;
    if (ok) {
      std::vector<int> pick(k, -1);
      for (int c : master.fixed()) pick[master.path_robot(c)] = c;
      std::vector<double> values(master.columns(), 0.0);
      for (int c : pick)
        if (c >= 0) values[c] = 1;
      // Fixed paths are pairwise compatible; whether they cover every window decides.
      if (master.uncovered_windows(values).empty()) {
        bool covered = true;
        for (const CoverWindow& w : master.cover().windows) {
          const int pj = problem.rooms[w.room].place;
          bool hit = false;
          for (int c : pick)
            for (int t : w.steps) hit = hit || master.path(c).place[t] == pj;
          covered = covered && hit;
          if (!covered) break;
        }
        if (covered) found = accept(pick);
      }
    }
    master.undo_fixing();
    return found;
  };

  // A first integer schedule is tried once the LP has settled a little: at 30 % of the
  // budget when the LP has not converged by then.
  double next_mip = options.time_limit_s > 0 ? 0.3 * options.time_limit_s : 20.0;
  if (!patrol_paths.empty()) {
    std::vector<int> pick(k);
    for (int r = 0; r < k; ++r) pick[r] = master.add_path(r, patrol_paths[r]).column;
    // Replanning patrols walk home through other parts first and may meet there.
    if (problem.initial && !master.conflict_free(pick))
      say("large-scale: the patrols' ways home cross");
    else
      accept(pick);
  }
  // The caller's schedule (replanning: the plan in force from t0 on), when it passes the
  // check; only then do its paths join the master (a column must be a real schedule).
  if (options.candidate && problem.initial) {
    const std::vector<std::vector<int>>& rows = *options.candidate;
    std::vector<int> robot_omega(k), room_omega;
    for (int r = 0; r < k; ++r) robot_omega[r] = problem.robots[r].omega.value_or(1);
    for (const auto& room : problem.rooms) room_omega.push_back(room.omega.value_or(0));
    const scenario::ScheduleCheck check = scenario::check_schedule(
        problem, rows, robot_omega, room_omega, false, options.room_recurrence);
    if (check.ok) {
      std::vector<int> pick(k);
      for (int r = 0; r < k; ++r) {
        RobotPath p;
        p.place.assign(T + 1, rows.front()[r]);
        for (int t = first_row; t <= T; ++t) p.place[t] = rows[t - first_row][r];
        p.start_charge = robot_omega[r];
        const scenario::PlanRobot& robot = problem.robots[r];
        for (int t = first_row; t < T; ++t)
          p.energy += robot.capacity - check.trajectory.charge[t - first_row][r];
        p.cost = static_cast<double>(p.energy);
        pick[r] = master.add_path(r, p).column;
      }
      accept(pick);
    } else {
      say("large-scale: the given schedule does not keep the requirements from this state (" +
          check.failure + ")");
    }
  }
  // On large floors the master LP converges too slowly for a bound in time (a re-solve
  // takes seconds); subgradient steps on the covering Lagrangian give one in milliseconds
  // per step. They get half the budget there (20 s without one), column generation the rest;
  // three quarters when the patrols already gave a schedule, since then the master's rounds
  // only feed the final dive, and on the measured floors neither its bound nor its dive beat
  // the subgradient and the patrols (docs/large-scale-method.md, "Limits").
  if (master.cover().windows.size() > 1500) {
    SubgradientOptions so;
    so.time_limit_s = options.time_limit_s > 0 ? (best ? 0.75 : 0.5) * remaining() : 20.0;
    so.upper_bound = best ? static_cast<double>(best->energy) : 0.0;
    so.threads = threads;
    so.cuts = cuts;
    // Each robot alone with its part's rooms first (warm_start.h): measured on the generated
    // floors, the union of the parts' multipliers is worth most of the bound at once, where
    // from 0 the floor's subgradient needs hundreds of steps to get there.
    if (!patrol_paths.empty() && !problem.initial) {
      WarmStartOptions wo;
      wo.time_limit_s = 0.25 * so.time_limit_s;
      wo.threads = threads;
      std::vector<double> upper;
      upper.reserve(patrol_paths.size());
      for (const RobotPath& p : patrol_paths) upper.push_back(static_cast<double>(p.energy));
      so.start = part_multipliers(problem, master.cover(), cuts, patrol_owner, upper, wo);
      so.time_limit_s = std::max(0.0, so.time_limit_s - wo.time_limit_s);
    }
    int candidates = 0;
    so.on_cover = [&](const std::vector<RobotPath>& cover_paths) {
      if (++candidates > 200) return;  // each costs a conflict check; enough of them
      std::vector<int> pick(k, -1);
      for (int r = 0; r < k; ++r) pick[r] = master.add_path(r, cover_paths[r]).column;
      if (!master.conflict_free(pick)) return;
      accept(pick);
      so.upper_bound = static_cast<double>(best->energy);
    };
    const SubgradientResult sg = subgradient_bound(problem, master.cover(), so);
    out.stats.subgradient_steps = sg.steps;
    out.stats.lp_bound = std::max(out.stats.lp_bound, sg.bound);
    bound = std::max(bound, static_cast<int64_t>(std::ceil(sg.bound - 1e-6)));
    say("large-scale: subgradient bound " + std::to_string(bound) + " after " +
        std::to_string(sg.steps) + " steps");
    // Pairs of neighbouring robots re-planned around the others (neighbourhood.h), from
    // the subgradient's best multipliers: the patrols are each part's best alone, and only a
    // robot doing some of a neighbour's rounds can beat them.
    if (best && !problem.initial && !gap_reached() && options.time_limit_s > 0) {
      NeighbourhoodOptions no;
      no.time_limit_s = 0.6 * remaining();
      no.threads = threads;
      no.owner = patrol_owner;
      no.cuts = cuts;
      no.start = sg.multipliers;
      no.accept = [&](const std::vector<RobotPath>& next) {
        std::vector<int> pick(k);
        for (int r = 0; r < k; ++r) pick[r] = master.add_path(r, next[r]).column;
        if (!master.conflict_free(pick)) return false;
        const int64_t before = best->energy;
        accept(pick);
        return best->energy < before;
      };
      std::vector<RobotPath> start;
      start.reserve(best_pick.size());
      for (int c : best_pick) start.push_back(master.path(c));
      const NeighbourhoodResult nb = improve_by_pairs(problem, master.cover(), start, no);
      say("large-scale: neighbourhood search, " + std::to_string(nb.pairs) + " pairs, " +
          std::to_string(nb.steps) + " steps, " + std::to_string(nb.repairs) + " repairs, " +
          std::to_string(nb.improvements) + " better schedules (energy " +
          std::to_string(best->energy) + ")");
    }
  }
  // The final MILP and verification need time after the loop; keep a share of the budget.
  const double loop_share = options.time_limit_s > 0 ? elapsed() + 0.6 * remaining() : 1e18;
  bool converged = false;
  std::vector<double> last_primal;
  std::vector<double> best_duals;
  double best_lagrange = -1e300;
  while (true) {
    auto tl = Clock::now();
    lp::LpSolution lp = master.solve_lp(lp_limit());
    out.stats.lp_s += seconds(tl, Clock::now());
    if (lp.status == lp::Status::Limit) break;  // the budget ended the LP
    if (lp.status != lp::Status::Optimal)
      throw Error::internal(std::string("the master LP ended ") + lp::to_string(lp.status));
    last_primal = lp.primal;
    if (master.separate(lp.primal, 1e-6) > 0) {
      best_duals.clear();  // new rows: the old duals have the wrong length
      continue;
    }
    ++out.stats.iterations;
    // Dual smoothing (Wentges): price at a mix of the best-bound duals and the LP's, which
    // damps the LP duals' oscillation; when that finds nothing, price at the LP's own
    // duals, so that convergence is decided at the LP's duals only.
    const std::vector<double> lp_duals = master.duals();
    // Rows can also appear outside separation (a new path may bring its own rows); best
    // duals of another length belong to another LP and are dropped.
    if (best_duals.size() != lp_duals.size()) best_duals.clear();
    int added = 0;
    for (int pass = best_duals.empty() ? 1 : 0; pass < 2 && added == 0; ++pass) {
      std::vector<double> at = lp_duals;
      if (pass == 0)
        for (size_t i = 0; i < at.size(); ++i) at[i] = 0.7 * best_duals[i] + 0.3 * lp_duals[i];
      master.set_duals(at);
      master.prices(prices);
      t_price = Clock::now();
      paths = price_all(problem, prices, 1.0, threads);
      out.stats.pricing_s += seconds(t_price, Clock::now());
      std::vector<double> cheapest(k);
      for (int r = 0; r < k; ++r) {
        cheapest[r] = paths[r].front().cost;
        const double mu = at[r];
        int taken = 0;
        for (const RobotPath& p : paths[r]) {
          if (p.cost - mu >= -1e-7 || taken >= 4) break;
          if (master.add_path(r, p).added) ++added, ++taken;
        }
      }
      const double lagrange = master.lagrangian_bound(cheapest);
      if (lagrange > best_lagrange) {
        best_lagrange = lagrange;
        best_duals = at;
      }
    }
    master.set_duals(lp_duals);
    const double lagrange = best_lagrange;
    out.stats.lp_bound = std::max(out.stats.lp_bound, lagrange);
    bound = std::max(bound, static_cast<int64_t>(std::ceil(lagrange - 1e-6)));
    converged = added == 0;
    if (out.stats.iterations % 10 == 0 || converged)
      say("large-scale: round " + std::to_string(out.stats.iterations) + ", " +
          std::to_string(master.columns()) + " columns, master LP " +
          std::to_string(static_cast<int64_t>(std::floor(lp.objective))) + ", lower bound " +
          std::to_string(bound) + (best ? ", best " + std::to_string(best->energy) : ""));
    if (converged || gap_reached() || elapsed() >= loop_share) break;
    if (!best && elapsed() >= next_mip) {
      // Columns were just added; the MILP needs an LP solved over all of them first.
      tl = Clock::now();
      lp = master.solve_lp(lp_limit());
      out.stats.lp_s += seconds(tl, Clock::now());
      if (master.separate(lp.primal, 1e-6) > 0) continue;
      if (!dive(elapsed() + std::min(10.0, 0.3 * remaining())) && small_master())
        try_mip(std::min(5.0, 0.2 * remaining()));
      next_mip =
          elapsed() + std::max(2.0, options.time_limit_s > 0 ? 0.15 * options.time_limit_s : 5.0);
    }
  }
  out.stats.lp_converged = converged;

  // When the converged LP still needs uncovered windows, price for coverage alone: a
  // positive bound of the covering problem proves that no schedule exists.
  if (converged && master.uncovered(last_primal) > 1e-6) {
    paths = price_all(problem, prices, 0.0, threads);
    std::vector<double> cheapest(k);
    for (int r = 0; r < k; ++r) cheapest[r] = paths[r].front().cost;
    if (master.lagrangian_bound(cheapest) > 1e-6) {
      out.status = ExactStatus::Infeasible;
      out.reason = "the relaxation of the covering constraints has no solution";
      for (int w : master.uncovered_windows(last_primal)) {
        const CoverWindow& win = master.cover().windows[w];
        out.blocking.push_back(problem.places[problem.rooms[win.room].place].name + ": " + win.why +
                               " needs a robot in " + steps_text(win.steps));
        out.blocking_at.push_back({win.room, win.why == "omegaC" ? T : win.steps.back(),
                                   win.why == "omegaC" ? "omegaC" : "CT"});
        if (out.blocking.size() >= 10) break;
      }
      out.stats.columns = master.columns();
      out.stats.rows = master.rows();
      out.stats.time_s = elapsed();
      return out;
    }
  }

  if (!gap_reached()) dive(elapsed() + 0.4 * std::min(remaining(), 60.0));
  // The final MILPs: conflicts found in an integer solution become rows and the LP is
  // re-solved before the next attempt.
  for (int attempt = 0; attempt < 8 && !gap_reached(); ++attempt) {
    if (!small_master()) break;
    const double limit = options.time_limit_s > 0 ? 0.5 * remaining() : 60.0;
    if (limit < 0.2) break;
    if (try_mip(limit)) break;
    auto tl = Clock::now();
    master.solve_lp(lp_limit());
    out.stats.lp_s += seconds(tl, Clock::now());
  }

  out.stats.columns = master.columns();
  out.stats.rows = master.rows();
  out.stats.time_s = elapsed();
  out.lower_bound = bound;
  if (best) {
    out.lower_bound = std::min(bound, best->energy);
    out.status = best->energy <= bound ? ExactStatus::Optimal : ExactStatus::Feasible;
    out.reason = out.status == ExactStatus::Optimal
                     ? "the schedule's energy meets the lower bound"
                     : "best schedule found; the lower bound is column generation's "
                       "Lagrangian bound";
    out.schedule = std::move(best);
  } else {
    out.status = ExactStatus::Unknown;
    out.reason = "the budget ran out";
  }
  return out;
}

}  // namespace recur::plan
