// `recur replan SCENARIO --schedule FILE --at HH:MM|step:N [--state NOW.json] [--down ROBOT ...]
// [--method auto|exact|large-scale] [--out DIR] [--json]`: the least-energy schedule from the
// replanning step to the end of the period that keeps every requirement and rejoins a recurrent
// cycle, verified like every schedule, or which rooms cannot be kept and from when
// (docs/replan.md). Exit 0 with a schedule, 1 when none exists, 2 for bad input, 4 when a budget
// stopped a method undecided.
#include <filesystem>
#include <iostream>
#include <system_error>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/scenario_common.h"
#include "recur/base/atomic_file.h"
#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/scenario/replan.h"
#include "recur/scenario/replan_state.h"
#include "recur/scenario/schedule.h"

namespace recur::cli {

namespace {

std::vector<uint32_t> down_robots(const scenario::Scenario& s,
                                  const std::vector<std::string>& names) {
  std::vector<std::string> all;
  for (const scenario::Robot& r : s.robots) all.push_back(r.name);
  std::vector<uint32_t> out;
  for (const std::string& name : names) {
    const auto r = s.find_robot(name);
    if (!r)
      throw Error::usage("error: --down " + name + ": no such robot" + did_you_mean(name, all));
    if (std::find(out.begin(), out.end(), *r) == out.end()) out.push_back(*r);
  }
  return out;
}

}  // namespace

int run_replan(const CliOptions& o) {
  scenario::Scenario s = load_scenario(o.scenario_file);
  if (o.schedule_file.empty())
    throw Error::usage("error: recur replan needs --schedule FILE (the schedule in force)");
  if (o.replan_at.empty())
    throw Error::usage("error: recur replan needs --at HH:MM or --at step:N");
  const scenario::Schedule plan = load_schedule(s, o.schedule_file);
  const uint32_t step = scenario::replan_step(s, o.replan_at);
  scenario::ReplanState state;
  if (o.state_file.empty()) {
    state = scenario::state_reached(s, plan, step);
  } else {
    const SourceFile f{o.state_file, read_file(o.state_file)};
    auto r = scenario::read_replan_state(s, f, step);
    if (!r.state) throw Error::input(r.diagnostics.render_all(f));
    state = *r.state;
  }
  scenario::ReplanOptions ro;
  ro.down = down_robots(s, o.down);
  // One search thread unless --jobs says otherwise (the schedule is the same with any number).
  ro.threads = o.jobs > 0 ? static_cast<int>(o.jobs) : 1;
  ro.max_states = o.max_states;
  ro.method = o.method.empty() ? "auto" : o.method;
  if (ro.method != "auto" && ro.method != "exact" && ro.method != "large-scale")
    throw Error::usage("error: --method " + ro.method +
                       ": unknown method for replan (auto, exact or large-scale)");
  if (o.timeout > 0) ro.time_limit_s = 0.75 * o.timeout;  // the rest verifies and writes
  logic::EngineOptions eo = engine_options(o, s);
  Progress progress(o);
  eo.progress = progress.sink();
  const scenario::ReplanResult r = scenario::replan(s, plan, state, ro, eo);
  const bool ok = r.status == scenario::ReplanStatus::Replanned;
  if (!o.out_dir.empty()) {
    make_dir(o.out_dir);
    write_output(o.out_dir, "replan.json", scenario::replan_json(s, r));
    write_output(o.out_dir, "replan.txt", scenario::replan_text(s, r));
    // A run without a schedule leaves none of an earlier run behind.
    for (const char* name : {"schedule.csv", "next-schedule.csv", "next-schedule.json"}) {
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path(o.out_dir) / name, ec);
    }
    if (ok) write_output(o.out_dir, "schedule.csv", scenario::replan_csv(s, r));
    if (ok && r.next && r.next_scenario) {
      write_output(o.out_dir, "next-schedule.csv",
                   scenario::write_schedule_csv(*r.next_scenario, r.next->summary.schedule));
      write_output(o.out_dir, "next-schedule.json",
                   scenario::schedule_json(*r.next_scenario, r.next->summary.schedule) + "\n");
    }
  }
  if (o.json)
    std::cout << scenario::replan_json(s, r);
  else if (!o.quiet)
    std::cout << scenario::replan_text(s, r);
  return ok ? 0 : 1;
}

}  // namespace recur::cli
