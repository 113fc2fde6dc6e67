// `recur synth --method exact`: the exact search (scenario/exact, docs/exact-method.md) in
// place of the grid method, followed by exactly the grid method's verification: the
// schedule goes through verify_schedule (the simulator, M^sigma generated and
// model-checked, the two cross-checked), and the search's own answer (optimal, infeasible,
// best found with a lower bound) is kept beside the verdict for the report.
#include <chrono>
#include <thread>

#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/plan/explain.h"
#include "recur/plan/large_scale.h"
#include "recur/plan/time_expanded.h"
#include "recur/scenario/exact/contamination_cap.h"
#include "recur/scenario/exact/exact_extras.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/margin.h"
#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/pipeline.h"

namespace recur::scenario {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void absorb(ExactReport& x, const ExactResult& r) {
  x.status = to_string(r.status);
  x.reason = r.reason;
  x.lower_bound = r.lower_bound;
  x.states_expanded += r.stats.states_expanded;
  x.states_kept += r.stats.states_kept;
}

// The scenario restricted to the listed robots (in that order).
Scenario subset_of(const Scenario& s, const std::vector<int>& robots) {
  Scenario out = s;
  out.robots.clear();
  for (int r : robots) out.robots.push_back(s.robots[r]);
  return out;
}

// Verifies one schedule of the search exactly as the grid method's schedules are verified.
// The search re-simulated it already (check_schedule); the scenario layer must agree.
RunSummary verify_exact(const Scenario& s, const ExactSchedule& x, ExactStatus status,
                        const logic::EngineOptions& opts, GeneratedModel* msigma) {
  RunSummary r = verify_schedule(s, to_schedule(x), opts, true, msigma);
  if (r.simulation.verdict != Verdict::Recurrent) {
    std::string failing;
    for (const auto& q : r.simulation.requirements)
      if (!q.holds) failing += " " + q.id + " " + q.subject;
    throw Error::internal("the exact method's schedule is not recurrent in verification:" +
                          failing);
  }
  // With auto robot ω the simulator takes the greatest fixed point, which can only lower
  // the energy of a schedule that is not optimal; an optimal one must match exactly.
  if (r.simulation.energy > x.energy ||
      (status == ExactStatus::Optimal && r.simulation.energy != x.energy))
    throw Error::internal("the exact method's energy " + std::to_string(x.energy) +
                          " differs from the simulator's " + std::to_string(r.simulation.energy));
  if (r.simulation.energy != x.energy)
    r.notes.push_back("the search's energy " + std::to_string(x.energy) + " drops to " +
                      std::to_string(r.simulation.energy) +
                      " with the tightest omega of its schedule");
  return r;
}

// "B1 = 6, B2 auto; rooms auto" (or each room's value when some are fixed).
std::string omega_settings(const Scenario& s) {
  std::string o;
  for (size_t i = 0; i < s.robots.size(); ++i)
    o += (i ? ", " : "") + s.robots[i].name +
         (s.robots[i].omega ? " = " + std::to_string(*s.robots[i].omega) : " auto");
  bool any_fixed = false;
  for (const Room& room : s.rooms) any_fixed = any_fixed || room.omega.has_value();
  if (!any_fixed) return o + "; rooms auto";
  o += ";";
  for (const Room& room : s.rooms)
    o += " " + room.name + (room.omega ? " = " + std::to_string(*room.omega) : " auto");
  return o;
}

// The time-expanded MILP's size (time_expanded_size) up to which auto runs it: the clinic
// (2 robots, 10 places, T = 24) is 2,000; its root LP and cuts stay well under a second there.
constexpr int64_t kMilpSize = 6000;

// The exact search's share of --method auto's budget: enough to finish on the paper's
// buildings (well under a second) and on small floors, little enough to leave the
// large-scale method most of the time where the search cannot finish.
double exact_share(double time_limit_s) {
  if (time_limit_s <= 0) return 10.0;
  return std::min(0.25 * time_limit_s, 10.0);
}

struct EnergySolve {
  std::optional<ExactSchedule> schedule;
  ExactStatus status = ExactStatus::Unknown;
};

// The large-scale method's run, its statistics into the report.
plan::LargeScaleResult run_large_scale(const PlanProblem& problem, double limit_s,
                                       const ExactSynthOptions& xo,
                                       const logic::EngineOptions& opts, ExactReport& x) {
  plan::LargeScaleOptions lo;
  lo.time_limit_s = limit_s;
  lo.threads = xo.threads;
  lo.progress = opts.progress;
  plan::LargeScaleResult ls = plan::solve_large_scale(problem, lo);
  x.large_scale_ran = true;
  x.large_scale_rounds += ls.stats.iterations;
  x.large_scale_columns = std::max(x.large_scale_columns, ls.stats.columns);
  x.large_scale_converged = ls.stats.lp_converged;
  if (x.first_schedule_s < 0) x.first_schedule_s = ls.stats.first_schedule_s;
  x.lp_s += ls.stats.lp_s;
  x.pricing_s += ls.stats.pricing_s;
  x.mip_s += ls.stats.mip_s;
  x.mip_solves += ls.stats.mip_solves;
  return ls;
}

// The least-energy schedule by the chosen method ("exact", "large-scale", "auto"). Auto on a
// small problem: a short large-scale run first (it proves many small floors optimal in a
// fraction of a second), then the exact search on its share, then the large-scale method
// on the rest; on a large problem the large-scale method alone. The best schedule of all
// runs is kept, with the best lower bound of all.
EnergySolve solve_energy(const PlanProblem& problem, const ExactSynthOptions& xo,
                         const ExactOptions& eo, const logic::EngineOptions& opts, ExactReport& x) {
  auto say = [&](const std::string& line) {
    if (opts.progress) opts.progress(line);
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto left = [&] {
    return xo.time_limit_s > 0 ? std::max(0.5, xo.time_limit_s - seconds_since(t0)) : 0.0;
  };
  EnergySolve out;
  int64_t bound = 0;
  std::string bound_by;
  auto consider = [&](const std::optional<ExactSchedule>& schedule, int64_t lower,
                      const char* method) {
    if (schedule && (!out.schedule || schedule->energy < out.schedule->energy)) {
      out.schedule = schedule;
      x.method = method;
    }
    if (lower > bound || bound_by.empty()) {
      bound = std::max(bound, lower);
      bound_by = method;
    }
  };
  auto infeasible = [&](const plan::LargeScaleResult& ls) {
    x.method = "large-scale";
    x.status = to_string(ExactStatus::Infeasible);
    x.reason = ls.reason;
    x.blocking = ls.blocking;
    out.schedule.reset();
    out.status = ExactStatus::Infeasible;
    return out;
  };
  auto cbc_threads = [&] {
    return xo.threads > 0 ? xo.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  };
  const bool small = auto_tries_exact(problem);
  if (xo.method == "auto" && small) {
    const double quick = xo.time_limit_s > 0 ? std::min(0.5, 0.1 * xo.time_limit_s) : 0.5;
    say("auto: the large-scale method for at most " + std::to_string(quick) + " s");
    plan::LargeScaleResult ls = run_large_scale(problem, quick, xo, opts, x);
    if (ls.status == ExactStatus::Infeasible) return infeasible(ls);
    consider(ls.schedule, ls.lower_bound, "large-scale");
    if (ls.status == ExactStatus::Optimal) {
      x.status = to_string(ExactStatus::Optimal);
      x.lower_bound = ls.lower_bound;
      x.reason = ls.reason;
      out.status = ExactStatus::Optimal;
      return out;
    }
    // Where not even the patrols keep the rooms, the batteries may be what forbids every
    // schedule: the MILP without batteries bounds the robot-steps off the chargers that the
    // rooms need, and a bound above what the batteries allow proves that no schedule exists
    // before the exact search and the whole MILP are tried (examples/clinic.yaml: 6 s, where
    // those two took 27 s).
    if (!ls.schedule && plan::time_expanded_size(problem) <= kMilpSize) {
      const double budget = xo.time_limit_s > 0 ? std::min(10.0, 0.15 * xo.time_limit_s) : 20.0;
      say("auto: the robot-steps off the chargers that the rooms need (the MILP without "
          "batteries, CBC), for at most " +
          std::to_string(static_cast<int>(budget)) + " s");
      const auto started = std::chrono::steady_clock::now();
      std::vector<std::string> why = plan::battery_budget(problem, budget, cbc_threads());
      if (!why.empty()) {
        x.milp_ran = true;
        x.milp_s = seconds_since(started);
        x.milp_bound_only = true;
        x.method = "milp";
        x.status = to_string(ExactStatus::Infeasible);
        x.reason = "the time-expanded MILP without batteries (CBC) bounds the robot-steps off "
                   "the chargers that keeping the rooms needs";
        x.blocking = std::move(why);
        out.schedule.reset();
        out.status = ExactStatus::Infeasible;
        return out;
      }
    }
  }
  if (xo.method == "exact" || (xo.method == "auto" && small)) {
    ExactOptions first = eo;
    if (xo.method == "auto")
      first.time_limit_s = std::min(exact_share(xo.time_limit_s), left() > 0 ? left() : 1e18);
    say(xo.method == "auto" ? "auto: the exact search, for at most " +
                                  std::to_string(static_cast<int>(first.time_limit_s)) + " s"
                            : "exact: searching for the least-energy recurrent schedule");
    ExactResult r = solve_exact(problem, first);
    if (xo.method == "exact" || r.status == ExactStatus::Optimal ||
        r.status == ExactStatus::Infeasible || !out.schedule) {
      absorb(x, r);
      x.method = "exact";
      out.schedule = r.schedule;
      out.status = r.status;
      if (xo.method == "exact" || r.status == ExactStatus::Optimal ||
          r.status == ExactStatus::Infeasible)
        return out;
    } else {
      x.states_expanded += r.stats.states_expanded;
      x.states_kept += r.stats.states_kept;
    }
    consider(r.schedule, r.lower_bound, "exact");
  }
  // Small awkward buildings (robots sharing a hub corridor, tight use windows, auto ω): the
  // exact search's layers are too wide to finish and column generation's covering relaxation
  // too weak to decide, but the whole problem as one MILP is small, and CBC either finds a
  // schedule with a bound or proves that none exists (measured: docs/large-scale-method.md).
  if (xo.method == "auto" && small && plan::time_expanded_size(problem) <= kMilpSize) {
    plan::TimeExpandedOptions to;
    to.time_limit_s = xo.time_limit_s > 0 ? 0.6 * left() : 60.0;
    to.threads = cbc_threads();
    say("auto: the time-expanded MILP on CBC, for at most " +
        std::to_string(static_cast<int>(to.time_limit_s)) + " s");
    const plan::TimeExpandedResult te = plan::solve_time_expanded(problem, to);
    x.milp_ran = true;
    x.milp_s = te.time_s;
    if (te.status == ExactStatus::Infeasible) {
      x.method = "milp";
      x.status = to_string(ExactStatus::Infeasible);
      x.reason = te.reason;
      // The reason in the building's words, when the batteries are it.
      x.blocking =
          plan::battery_budget(problem, xo.time_limit_s > 0 ? 0.5 * left() : 20.0, to.threads);
      out.schedule.reset();
      out.status = ExactStatus::Infeasible;
      return out;
    }
    consider(te.schedule, te.lower_bound, "milp");
    if (te.status == ExactStatus::Optimal) {
      x.status = to_string(ExactStatus::Optimal);
      x.lower_bound = te.lower_bound;
      x.reason = "CBC proved the time-expanded MILP (every robot, place and step) optimal";
      out.status = ExactStatus::Optimal;
      return out;
    }
    // With a schedule in hand the exact search skips its first-schedule passes and prunes
    // at its energy: a completed pass proves the best schedule optimal, a stopped one gives
    // the least bound of its unexpanded layer.
    if (out.schedule) {
      ExactOptions again = eo;
      again.incumbent = out.schedule;
      again.time_limit_s = xo.time_limit_s > 0 ? 0.5 * left() : 30.0;
      say("auto: the exact search below energy " + std::to_string(out.schedule->energy) +
          ", for at most " + std::to_string(static_cast<int>(again.time_limit_s)) + " s");
      const ExactResult r = solve_exact(problem, again);
      x.states_expanded += r.stats.states_expanded;
      x.states_kept += r.stats.states_kept;
      const std::string before = x.method;
      consider(r.schedule, r.lower_bound, "exact");
      if (r.status == ExactStatus::Optimal) {
        x.status = to_string(ExactStatus::Optimal);
        x.lower_bound = r.lower_bound;
        x.reason = "the exact search below the " + before + "'s schedule's energy was complete";
        out.status = ExactStatus::Optimal;
        return out;
      }
    }
  }
  say("large-scale: column generation over single-robot schedules (CLP, CBC)");
  plan::LargeScaleResult ls = run_large_scale(problem, left(), xo, opts, x);
  if (ls.status == ExactStatus::Infeasible) return infeasible(ls);
  consider(ls.schedule, ls.lower_bound, "large-scale");
  if (!out.schedule) {
    // The answer is the large-scale method's (the last to run), whichever was asked for.
    x.method = "large-scale";
    x.status = to_string(ExactStatus::Unknown);
    x.reason = ls.reason;
    x.lower_bound = bound;
    out.status = ExactStatus::Unknown;
    return out;
  }
  out.status = out.schedule->energy <= bound ? ExactStatus::Optimal : ExactStatus::Feasible;
  x.status = to_string(out.status);
  x.lower_bound = std::min(bound, out.schedule->energy);
  x.reason = out.status == ExactStatus::Optimal
                 ? "the schedule's energy meets the lower bound of the " +
                       std::string(bound_by == "exact"  ? "search"
                                   : bound_by == "milp" ? "time-expanded MILP"
                                                        : "large-scale method")
                 : (xo.time_limit_s > 0 ? "the time budget ended the methods"
                                        : "the methods' own limits ended them");
  return out;
}

}  // namespace

// Its layers grow like places^robots, so beyond about 45 robot-places (the eleven-room example
// has 3 x 14 = 42, solved in seconds; a 40-room floor with 4 robots has 4 x 48 and filled
// gigabytes in seconds) the exact search's share of a budget is better spent on the
// large-scale method.
bool auto_tries_exact(const PlanProblem& problem) {
  return problem.robots.size() * problem.places.size() <= 45 && within_exact_limits(problem);
}

SynthResult synthesise_exact(const Scenario& s, const ExactSynthOptions& xo,
                             const logic::EngineOptions& opts) {
  if (xo.objective != "energy" && xo.objective != "max-contamination" && xo.objective != "pareto")
    throw Error::usage("error: unknown objective \"" + xo.objective +
                       "\" (energy, max-contamination or pareto)");
  if (xo.method != "exact" && xo.method != "large-scale" && xo.method != "auto")
    throw Error::usage("error: unknown method \"" + xo.method + "\"");
  if (xo.method == "large-scale" && (xo.objective != "energy" || xo.min_robots))
    throw Error::usage(std::string("error: ") +
                       (xo.min_robots ? "--min-robots" : "--objective " + xo.objective) +
                       " needs --method exact or auto (the large-scale method minimises energy)");
  auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (opts.progress) opts.progress(line);
  };
  SynthResult out;
  ExactReport x;
  x.objective = xo.objective;
  x.time_limit_s = xo.time_limit_s;
  x.omega_settings = omega_settings(s);
  ExactOptions eo;
  eo.time_limit_s = xo.time_limit_s;
  eo.max_states = xo.max_states;
  eo.threads = xo.threads;
  // The margin tightens the planning problem only: verification below is against the
  // scenario's own thresholds and capacities.
  PlanProblem problem = with_margin(plan_problem_from(s), xo.margin);
  if (xo.cap) {
    problem = with_contamination_cap(problem, *xo.cap);
    x.max_contamination = xo.cap->text;
  }

  std::optional<ExactSchedule> best;
  ExactStatus best_status = ExactStatus::Unknown;
  if (xo.min_robots) {
    say("exact: the least number of robots");
    MinRobotsResult m = min_robots(problem, eo);
    x.min_robots = true;
    x.min_robots_complete = m.complete;
    x.solves = m.subsets_solved;
    if (m.found) {
      x.robot_count = m.count;
      x.min_robots_cheapest = m.cheapest;
      for (int r : m.robots) x.robots_used.push_back(s.robots[r].name);
      out.subset = subset_of(s, m.robots);
      problem = with_robots(problem, m.robots);
      absorb(x, m.best);
      best = m.best.schedule;
      best_status = m.best.status;
    } else {
      x.status = m.complete ? "infeasible" : "unknown";
      x.reason = m.complete ? "every subset of the robots was searched completely, all of "
                              "them included"
                            : "a budget stopped a solve before a schedule was found";
    }
  }
  const Scenario& used = out.subset ? *out.subset : s;
  const bool front = xo.objective != "energy";
  if (front && (best || !xo.min_robots)) {
    say("exact: the Pareto front of energy and worst contamination");
    ParetoFront f = pareto_front(problem, eo);
    x.pareto_complete = f.complete;
    x.solves += static_cast<int>(f.points.size()) + 1;
    best.reset();
    for (const ParetoPoint& p : f.points) {
      RunSummary v = verify_exact(used, p.schedule, p.status, opts, nullptr);
      ParetoRow row;
      row.worst_contamination = p.worst_contamination;
      row.energy = p.energy;
      row.status = to_string(p.status);
      row.verdict = verdict_name(v.simulation.verdict);
      if (!used.rooms.empty()) {
        const WorstShare w = worst_share(used, v.simulation.trace);
        row.worst_share = w.share;
        row.worst_share_room = used.rooms[w.room].name;
      }
      x.pareto.push_back(row);
      out.pareto_schedules.push_back(to_schedule(p.schedule));
    }
    if (!f.points.empty()) {
      const ParetoPoint& p = xo.objective == "pareto" ? f.points.front() : f.points.back();
      best = p.schedule;
      best_status = p.status;
      x.status = to_string(p.status);
      x.lower_bound = p.status == ExactStatus::Optimal ? p.energy : 0;
      x.reason = f.complete ? "every solve of the front was complete"
                            : "a budget cut a solve of the front";
    } else {
      x.status = f.complete ? "infeasible" : "unknown";
      x.reason = f.complete ? "the complete search found no schedule keeping BC, CT, UT that "
                              "ends in omega"
                            : "a budget stopped the first solve before a schedule was found";
    }
  } else if (!xo.min_robots) {
    EnergySolve e = solve_energy(problem, xo, eo, opts, x);
    best = e.schedule;
    best_status = e.status;
    if (e.status == ExactStatus::Infeasible) {
      // What would make a schedule exist: single changes, each confirmed by a re-solve.
      say("infeasible: looking for the smallest single change that admits a schedule");
      plan::ExplainOptions po;
      po.time_limit_s = xo.time_limit_s > 0
                            ? std::min(20.0, std::max(0.0, xo.time_limit_s - seconds_since(t0)))
                            : 20.0;
      po.batteries_first = x.method == "milp" && !x.blocking.empty();
      po.threads = xo.threads > 0 ? xo.threads : 2;
      x.changes = plan::smallest_changes(problem, po);
    }
  }
  x.peak_memory_bytes = peak_memory_bytes();
  // M is written beside the plan for PRISM users; the planning methods never use pr, so
  // rooms whose pr are no distribution (their defaults rate/threshold can add up to more
  // than 1) are fine here, and only M is left out, as it is for buildings too large for M.
  if (!pr_distribution_error(used, "M") && joint_action_count(used) <= kMaxJointActionsForM)
    out.m = generate_m(used, opts.memory_limit);
  out.summary.method = x.method;
  if (!best) {
    out.summary.synthesis_seconds = seconds_since(t0);
    out.summary.exact = x;
    return out;
  }
  x.energy = best->energy;
  x.worst_contamination = best->worst_contamination;
  const double synth_s = seconds_since(t0);
  const Schedule schedule = to_schedule(*best);
  // strategy_text's header speaks of M's strategy; this one is the search's plan, which is
  // a strategy of M too (one joint action per step, whatever the hidden contamination).
  out.strategy = strategy_text(used, schedule);
  const std::string header = "// The synthesised strategy on M";
  if (out.strategy.rfind(header, 0) == 0)
    out.strategy.replace(0, header.size(), "// The exact method's plan, as a strategy of M");
  say("verifying the schedule on M^sigma");
  out.summary = verify_exact(used, *best, best_status, opts, &out.msigma);
  out.summary.method = x.method;
  if (!used.rooms.empty()) {
    const WorstShare w = worst_share(used, out.summary.simulation.trace);
    x.worst_share = w.share;
    x.worst_share_room = used.rooms[w.room].name;
  }
  if (out.m.prism.empty())
    out.summary.notes.push_back(
        pr_distribution_error(used, "M")
            ? "M is not written: the rooms' pr are no distribution (only the grid method needs one)"
            : "M is not written: its " + std::to_string(joint_action_count(used)) +
                  " joint actions are beyond what a PRISM file can hold usefully");
  out.summary.exact = x;
  out.summary.synthesis_seconds = synth_s;
  return out;
}

}  // namespace recur::scenario
