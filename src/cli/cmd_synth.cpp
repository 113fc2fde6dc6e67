// `recur synth SCENARIO [--method auto|exact|large-scale|grid] [--objective ...] [--min-robots]
// [--out DIR] [--json] [--explain]`: synthesise a schedule and verify it. The exact method
// searches for the optimal recurrent schedule (docs/exact-method.md), the large-scale method
// (docs/large-scale-method.md) finds schedules with a lower bound on big buildings, auto (the
// default) runs the first and then the second where the first does not finish; the grid method is
// the paper's pipeline (generate M, synthesise with the POMDP engine at grid resolution g,
// read the schedule off the strategy). Both schedules then go through the same
// verification: M^sigma built and model-checked from the worst state of omega,
// cross-checked with the simulator, classified.
//
// Exit 0 only when the schedule is correct and recurrent; 1 when it is not, or when the
// exact method's complete search found no recurrent schedule; 4 when a budget (--timeout,
// --max-states) stopped the exact method before it found any schedule.
#include <algorithm>
#include <climits>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <system_error>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/scenario_common.h"
#include "cli/synth_robust.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/formats/rmf_tasks.h"
#include "recur/scenario/explain_values.h"
#include "recur/scenario/exports.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/robustness.h"
#include "recur/scenario/schedule.h"

namespace recur::cli {

namespace {

// Removes the files PREFIX*SUFFIX in `dir` that are not in `keep` (a previous run's
// per-robot calendars or Pareto points would contradict this one).
void drop_stale(const std::string& dir, const std::string& prefix, const std::string& suffix,
                const std::set<std::string>& keep) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > prefix.size() + suffix.size() && n.rfind(prefix, 0) == 0 &&
        n.substr(n.size() - suffix.size()) == suffix && !keep.count(n))
      fs::remove(e.path(), ec);
  }
}

void drop_stale_calendars(const std::string& dir, const std::set<std::string>& keep) {
  drop_stale(dir, "schedule-", ".ics", keep);
}

// One schedule per point of the front, in schedule.csv's format.
void write_pareto_points(const std::string& dir, const scenario::Scenario& s,
                         const scenario::SynthResult& r) {
  std::set<std::string> written;
  const auto& points =
      r.summary.exact ? r.summary.exact->pareto : std::vector<scenario::ParetoRow>{};
  for (size_t i = 0; i < points.size() && i < r.pareto_schedules.size(); ++i) {
    const std::string name = scenario::pareto_file_name(points[i]);
    write_output(dir, name, scenario::write_schedule_csv(s, r.pareto_schedules[i]));
    written.insert(name);
  }
  drop_stale(dir, "pareto-worst-", ".csv", written);
}

scenario::CalendarDate calendar_date(const CliOptions& o) {
  scenario::CalendarDate d;
  if (!o.calendar_date.empty() && scenario::parse_calendar_date(o.calendar_date, d)) return d;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  return {utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday};
}

// The schedule in the formats of fleets and calendars (exports.h): a clock-time CSV, one
// calendar for the collective and one per robot, waypoints. Per-robot calendars of an
// earlier run with other robots are removed.
void write_exports(const std::string& dir, const scenario::Scenario& s,
                   const scenario::Schedule& schedule, const formats::TaskOptions& tasks) {
  const scenario::CalendarDate& day = tasks.day;
  write_output(dir, "schedule-clock.csv", scenario::clock_csv(s, schedule));
  write_output(dir, "rmf-clean-tasks.json", formats::rmf_clean_tasks(s, schedule, tasks));
  write_output(dir, "rmf-patrol-tasks.json", formats::rmf_patrol_tasks(s, schedule, tasks));
  write_output(dir, "schedule.ics", scenario::icalendar(s, schedule, day));
  write_output(dir, "waypoints.json", scenario::waypoints_json(s, schedule));
  std::set<std::string> written;
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    std::string name = "schedule-" + scenario::file_name_part(s.robots[r].name) + ".ics";
    if (written.count(name)) name = "schedule-" + std::to_string(r + 1) + "-" + name.substr(9);
    written.insert(name);
    write_output(dir, name, scenario::icalendar(s, schedule, day, {r}));
  }
  drop_stale_calendars(dir, written);
}

void write_outputs(const std::string& dir, const scenario::Scenario& s,
                   const scenario::SynthResult& r, const formats::TaskOptions& tasks) {
  make_dir(dir);
  // Files of a previous run that this one does not produce would contradict its verdict.
  auto drop = [&](const char* name) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(dir) / name, ec);
  };
  if (!r.m.prism.empty()) {
    write_output(dir, "M.prism", r.m.prism);
    write_output(dir, "M.props", r.m.props);
  } else {  // no M: too many joint actions, or rooms whose pr are no distribution
    for (const char* name : {"M.prism", "M.props"}) drop(name);
  }
  if (r.summary.has_schedule()) {
    write_output(dir, "strategy", r.strategy);
    write_output(dir, "schedule.csv", scenario::write_schedule_csv(s, r.summary.schedule));
    write_output(dir, "schedule.json", scenario::schedule_json(s, r.summary.schedule) + "\n");
    write_exports(dir, s, r.summary.schedule, tasks);
  } else {
    for (const char* name :
         {"strategy", "schedule.csv", "schedule.json", "schedule-clock.csv", "schedule.ics",
          "waypoints.json", "rmf-clean-tasks.json", "rmf-patrol-tasks.json"})
      drop(name);
    drop_stale_calendars(dir, {});
  }
  if (!r.msigma.prism.empty()) {
    write_output(dir, "Msigma.prism", r.msigma.prism);
    write_output(dir, "Msigma.props", r.msigma.props);
  } else {
    for (const char* name : {"Msigma.prism", "Msigma.props"}) drop(name);
  }
  write_pareto_points(dir, s, r);
  write_output(dir, "verdicts.json", scenario::verdicts_json(s, r.summary));
  write_output(dir, "report.md", scenario::report_markdown(s, r.summary));
}

// The robustness of the synthesised schedule (docs/robustness.md, "Robust synthesis"): its
// nominal slack, and under the scenario's disturbances, when it has any, the probability
// of a violation within one period. Notes for the text and report.md, and a JSON object.
std::string robustness_of(const scenario::Scenario& s, int64_t margin,
                          scenario::RunSummary& summary) {
  scenario::RobustnessResult r;
  scenario::nominal_slack(s, summary.schedule, r);
  int64_t room_slack = INT64_MAX, robot_slack = INT64_MAX;
  for (const auto& q : r.rooms) room_slack = std::min(room_slack, q.slack_steps);
  for (const auto& q : r.robots) robot_slack = std::min(robot_slack, q.slack_steps);
  summary.notes.push_back("margin " + std::to_string(margin) + ": every room keeps at least " +
                          std::to_string(room_slack) +
                          " steps below its threshold and every battery at least " +
                          std::to_string(robot_slack) + " steps above empty on the nominal day");
  std::string json = "{\"margin\": " + std::to_string(margin) +
                     ", \"room_slack\": " + std::to_string(room_slack) +
                     ", \"battery_slack\": " + std::to_string(robot_slack);
  if (s.disturbances.present && !s.disturbances.none() &&
      summary.simulation.verdict == scenario::Verdict::Recurrent) {
    scenario::RobustnessOptions ro;
    ro.samples = 20000;
    ro.time_limit_s = 30;
    const scenario::RobustnessResult d = scenario::analyse_robustness(s, summary.schedule, ro);
    const scenario::Estimate& safety = d.requirements[d.requirements.size() - 2].first_period;
    const scenario::Estimate& any = d.requirements.back().first_period;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.6g (%s: [%.6g, %.6g])", any.value,
                  d.method == "exact" ? "exact, rounding bounds" : "Monte Carlo, 99 %", any.lower,
                  any.upper);
    std::string any_text = buf;
    std::snprintf(buf, sizeof buf, "%.6g (%s: [%.6g, %.6g])", safety.value,
                  d.method == "exact" ? "exact, rounding bounds" : "Monte Carlo, 99 %",
                  safety.lower, safety.upper);
    summary.notes.push_back(std::string("under the scenario's disturbances, the probability "
                                        "within one period of a safety violation (MOVE, BC, "
                                        "CT, UT) is ") +
                            buf + ", of any violation " + any_text +
                            " (recur robustness gives each requirement)");
    auto estimate = [](const scenario::Estimate& e) {
      char b[160];
      std::snprintf(b, sizeof b, "{\"value\": %.17g, \"lower\": %.17g, \"upper\": %.17g}", e.value,
                    e.lower, e.upper);
      return std::string(b);
    };
    json += ", \"method\": \"" + d.method +
            "\", \"safety_violation_first_period\": " + estimate(safety) +
            ", \"violation_first_period\": " + estimate(any);
  }
  return json + "}";
}

}  // namespace

int run_synth(const CliOptions& o) {
  if (o.explain) {
    const scenario::Scenario s = load_scenario(o.scenario_file);
    std::cout << scenario::explain_values(SourceFile{o.scenario_file, read_file(o.scenario_file)},
                                          s);
    return 0;
  }
  const std::string method = o.method.empty() ? "auto" : o.method;
  if (method != "auto" && method != "exact" && method != "large-scale" && method != "grid")
    throw Error::usage("error: --method " + method +
                       ": unknown method (auto, exact, large-scale or grid)");
  const std::string objective = o.objective.empty() ? "energy" : o.objective;
  if (objective != "energy" && objective != "max-contamination" && objective != "pareto" &&
      objective != "robust")
    throw Error::usage("error: --objective " + objective +
                       ": unknown objective (energy, max-contamination, pareto or robust)");
  if (objective == "robust" && (o.margin != 0 || o.min_robots))
    throw Error::usage(std::string("error: --objective robust chooses the margin itself, ") +
                       (o.margin != 0 ? "without --margin" : "without --min-robots"));
  if (objective != "robust" && !o.max_extra_energy.empty())
    throw Error::usage("error: --max-extra-energy needs --objective robust");
  if (method == "grid" && (objective != "energy" || o.min_robots))
    throw Error::usage(std::string("error: ") +
                       (o.min_robots ? "--min-robots" : "--objective " + objective) +
                       " needs --method auto or exact (the grid method minimises the paper's "
                       "combined reward)");
  if (o.margin < 0 || o.margin > 1000000)
    throw Error::usage("error: --margin must lie in [0, 1000000], not " + std::to_string(o.margin));
  if (method == "grid" && !o.max_contamination.empty())
    throw Error::unsupported(
        "--max-contamination with --method grid (the POMDP M has no cap; use "
        "--method auto, exact or large-scale)");
  if (method == "grid" && o.margin > 0)
    throw Error::unsupported(
        "--margin with --method grid (the POMDP M has no margin; use "
        "--method auto, exact or large-scale)");
  scenario::Scenario s = load_scenario(o.scenario_file);
  logic::EngineOptions eo = engine_options(o, s);
  Progress progress(o);
  eo.progress = progress.sink();
  scenario::SynthResult r;
  std::optional<RobustSearch> robust;
  int64_t margin = o.margin;
  if (objective == "robust") {
    robust = robust_search(s, o, eo, method);
    r = std::move(robust->chosen);
    margin = robust->margin;
    for (std::string& n : robust_notes(*robust)) r.summary.notes.push_back(std::move(n));
  } else if (method == "grid") {
    require_pr_distribution(s, o.scenario_file, "the grid method");
    r = scenario::synthesise(s, eo);
    r.summary.method = "grid";
  } else {
    scenario::ExactSynthOptions xo;
    xo.method = method;
    xo.objective = objective;
    xo.min_robots = o.min_robots;
    // --timeout's watchdog (app.cpp) ends the process at o.timeout; the search stops well
    // before, so that its best schedule is still verified and written.
    xo.time_limit_s = o.timeout > 0 ? 0.75 * o.timeout : 0;
    xo.max_states = o.max_states;
    xo.margin = static_cast<int>(o.margin);
    if (!o.max_contamination.empty())
      xo.cap = scenario::parse_contamination_cap(o.max_contamination);
    r = scenario::synthesise_exact(s, xo, eo);
  }
  const scenario::Scenario& used = r.subset ? *r.subset : s;
  std::string robustness;
  if (r.summary.has_schedule() && (margin > 0 || robust || used.disturbances.present))
    robustness = robustness_of(used, margin, r.summary);
  if (robust && !robustness.empty()) {  // the search's table beside the schedule's robustness
    robustness.erase(robustness.find_last_of('}'));
    robustness += ", \"robust\": " + robust_json(*robust) + "}";
  }
  if (!o.out_dir.empty()) {
    write_outputs(o.out_dir, used, r,
                  {o.rmf_fleet.empty() ? used.name : o.rmf_fleet, calendar_date(o)});
    // The scenario beside its results, for `recur report DIR`.
    write_output(o.out_dir, "scenario.yaml", read_file(o.scenario_file));
  }
  if (o.json && !robustness.empty()) {
    std::string j = scenario::summary_json(used, r.summary);  // "{...}\n"
    j.erase(j.find_last_of('}'));
    std::cout << j << ", \"robustness\": " << robustness << "}\n";
  } else if (o.json)
    std::cout << scenario::summary_json(used, r.summary);
  else if (!o.quiet) {
    std::cout << scenario::summary_text(used, r.summary);
    if (robust)  // the margins tried, which report.md lists too
      for (const std::string& n : robust_notes(*robust)) std::cout << n << "\n";
  }
  if (!r.summary.has_schedule()) {
    const bool unknown = r.summary.exact && r.summary.exact->status == "unknown";
    if (!o.json && !o.max_contamination.empty() && !unknown)
      std::cerr << "recur: no recurrent schedule exists for this scenario at its omega values "
                   "with every room at most "
                << o.max_contamination
                << (o.max_contamination.back() == '%' ? " of its threshold" : "")
                << " (--max-contamination)\n";
    else if (!o.json)
      std::cerr << (unknown ? "recur: a limit was reached before any schedule was found\n"
                    : r.summary.exact && r.summary.exact->method == "large-scale"
                        ? "recur: no recurrent schedule exists for this scenario at its "
                          "omega values (the large-scale method's relaxation has no "
                          "solution)\n"
                    : r.summary.exact && r.summary.exact->method == "milp" &&
                            r.summary.exact->milp_bound_only
                        ? "recur: no recurrent schedule exists for this scenario at its "
                          "omega values (CBC showed on the MILP without batteries that the rooms "
                          "need more robot-steps off the chargers than the batteries allow)\n"
                    : r.summary.exact && r.summary.exact->method == "milp"
                        ? "recur: no recurrent schedule exists for this scenario at its "
                          "omega values (CBC proved that the time-expanded MILP has no "
                          "solution)\n"
                        : "recur: no recurrent schedule exists for this scenario at its "
                          "omega values (the exact search was complete)\n");
    return unknown ? exit_code(ErrorKind::Limit) : 1;
  }
  return r.summary.simulation.verdict == scenario::Verdict::Recurrent ? 0 : 1;
}

}  // namespace recur::cli
