// `recur robustness SCENARIO --schedule FILE [--periods N] [--method exact|monte-carlo|auto]
// [--samples N] [--seed S] [--jobs N] [--max-states N] [--out DIR] [--json]`: the probability
// that a fixed schedule violates each requirement under the scenario's disturbances, within
// one period and within N (docs/robustness.md). Exit 0 when the analysis ran, whatever the
// probabilities; 2 for bad input, 4 when the exact method was asked for and does not fit.
#include <iostream>

#include "cli/commands.h"
#include "cli/scenario_common.h"
#include "cli/sweep_files.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/scenario/robustness.h"

namespace recur::cli {

int run_robustness(const CliOptions& o) {
  scenario::Scenario s = load_scenario(o.scenario_file);
  if (o.schedule_file.empty()) throw Error::usage("error: recur robustness needs --schedule FILE");
  scenario::Schedule sc = load_schedule(s, o.schedule_file);
  scenario::RobustnessOptions ro;
  ro.periods = o.periods;
  ro.method = o.method.empty() ? "auto" : o.method;
  ro.samples = o.samples;
  ro.seed = o.seed;
  ro.threads = o.jobs > 0 ? static_cast<int>(o.jobs) : 2;
  if (o.max_states > 0) ro.max_states = o.max_states;
  // Under auto the exact analysis gets half of --timeout; Monte Carlo the rest.
  if (ro.method == "auto" && o.timeout > 0) ro.time_limit_s = 0.5 * o.timeout;
  const scenario::RobustnessResult r = scenario::analyse_robustness(s, sc, ro);
  if (!o.out_dir.empty()) {
    make_dir(o.out_dir);
    // The scenario and the schedule beside the result, so that `recur report DIR` can draw
    // the schedule with the robustness pictures.
    write_output(o.out_dir, kScenarioCopy, read_file(o.scenario_file));
    write_output(o.out_dir, "schedule.csv", read_file(o.schedule_file));
    write_output(o.out_dir, "robustness.csv", scenario::robustness_csv(r));
    write_output(o.out_dir, "fan.csv", scenario::fan_csv(s, r));
    write_output(o.out_dir, "robustness.txt", scenario::robustness_text(s, r));
    // Last: `recur report` knows a robustness folder by this file.
    write_output(o.out_dir, "robustness.json", scenario::robustness_json(s, r));
  }
  if (o.json)
    std::cout << scenario::robustness_json(s, r);
  else if (!o.quiet)
    std::cout << scenario::robustness_text(s, r);
  return 0;
}

}  // namespace recur::cli
