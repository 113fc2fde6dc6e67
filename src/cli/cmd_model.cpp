// `recur model SCENARIO --out DIR`: writes the PRISM models of a scenario (M, M') and their
// properties, so that anyone can check them in PRISM or Storm.
#include <iostream>

#include "cli/commands.h"
#include "cli/scenario_common.h"
#include "recur/base/error.h"
#include "recur/scenario/generate.h"

namespace recur::cli {

int run_model(const CliOptions& o) {
  scenario::Scenario s = load_scenario(o.scenario_file);
  require_pr_distribution(s, o.scenario_file, "recur model (which writes the POMDP M)");
  if (o.out_dir.empty()) throw Error::usage("error: recur model needs --out DIR");
  // The text is held in memory before it is written: --memory-limit bounds it.
  const size_t max_bytes = parse_memory(o.memory_limit);
  scenario::GeneratedModel m = scenario::generate_m(s, max_bytes);
  scenario::GeneratedModel mp = scenario::generate_mprime(s, max_bytes);
  make_dir(o.out_dir);
  write_output(o.out_dir, "M.prism", m.prism);
  write_output(o.out_dir, "M.props", m.props);
  write_output(o.out_dir, "Mprime.prism", mp.prism);
  write_output(o.out_dir, "Mprime.props", mp.props);
  if (o.json)
    std::cout << "{\"files\": [\"M.prism\", \"M.props\", \"Mprime.prism\", \"Mprime.props\"]}\n";
  else if (!o.quiet)
    std::cout << "wrote M.prism, M.props, Mprime.prism, Mprime.props to " << o.out_dir << "\n";
  return 0;
}

}  // namespace recur::cli
