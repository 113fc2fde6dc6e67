// `recur synth SCENARIO [--out DIR] [--json] [--explain]`: the paper's pipeline. Generate M,
// synthesise with the POMDP engine at grid resolution g, read the schedule off the strategy,
// build M^sigma, check every requirement from the worst state of omega (cross-checked with the
// simulator), classify. Exit 0 only when the schedule is correct and recurrent.
#include <iostream>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/scenario_common.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/schedule.h"

namespace recur::cli {

int run_synth(const CliOptions& o) {
  if (o.explain) {
    std::cout << scenario::defaults_text();
    return 0;
  }
  scenario::Scenario s = load_scenario(o.scenario_file);
  if (!o.method.empty() && o.method != "grid")
    throw Error::unsupported("--method " + o.method + " in recur synth (available: grid)");
  logic::EngineOptions eo = engine_options(o, s);
  Progress progress(o);
  eo.progress = progress.sink();
  scenario::SynthResult r = scenario::synthesise(s, eo);
  if (!o.out_dir.empty()) {
    make_dir(o.out_dir);
    write_output(o.out_dir, "M.prism", r.m.prism);
    write_output(o.out_dir, "M.props", r.m.props);
    write_output(o.out_dir, "strategy", r.strategy);
    if (!r.msigma.prism.empty()) {
      write_output(o.out_dir, "Msigma.prism", r.msigma.prism);
      write_output(o.out_dir, "Msigma.props", r.msigma.props);
    }
    write_output(o.out_dir, "schedule.csv", scenario::write_schedule_csv(s, r.summary.schedule));
    write_output(o.out_dir, "schedule.json", scenario::schedule_json(s, r.summary.schedule) + "\n");
    write_output(o.out_dir, "verdicts.json", scenario::verdicts_json(s, r.summary));
    write_output(o.out_dir, "report.md", scenario::report_markdown(s, r.summary));
    // The scenario beside its results, for `recur report DIR`.
    write_output(o.out_dir, "scenario.yaml", read_file(o.scenario_file));
  }
  if (o.json)
    std::cout << scenario::summary_json(s, r.summary);
  else if (!o.quiet)
    std::cout << scenario::summary_text(s, r.summary);
  return r.summary.simulation.verdict == scenario::Verdict::Recurrent ? 0 : 1;
}

}  // namespace recur::cli
