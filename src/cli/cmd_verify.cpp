// `recur verify SCENARIO --schedule FILE [--out DIR] [--json]`: judges a schedule a person
// wrote or edited, with the simulator and, when its moves are legal, the model checker on
// M^sigma. Exit 0 only when the schedule is correct and recurrent.
#include <iostream>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/scenario_common.h"
#include "recur/base/error.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/schedule.h"

namespace recur::cli {

int run_verify(const CliOptions& o) {
  scenario::Scenario s = load_scenario(o.scenario_file);
  if (o.schedule_file.empty()) throw Error::usage("error: recur verify needs --schedule FILE");
  scenario::Schedule sc = load_schedule(s, o.schedule_file);
  logic::EngineOptions eo = engine_options(o, s);
  Progress progress(o);
  eo.progress = progress.sink();
  scenario::GeneratedModel ms;
  scenario::RunSummary r = scenario::verify_schedule(s, sc, eo, true, &ms);
  if (!o.out_dir.empty()) {
    make_dir(o.out_dir);
    if (!ms.prism.empty()) {
      write_output(o.out_dir, "Msigma.prism", ms.prism);
      write_output(o.out_dir, "Msigma.props", ms.props);
    }
    write_output(o.out_dir, "verdicts.json", scenario::verdicts_json(s, r));
    write_output(o.out_dir, "report.md", scenario::report_markdown(s, r));
  }
  if (o.json)
    std::cout << scenario::summary_json(s, r);
  else if (!o.quiet)
    std::cout << scenario::summary_text(s, r);
  return r.simulation.verdict == scenario::Verdict::Recurrent ? 0 : 1;
}

}  // namespace recur::cli
