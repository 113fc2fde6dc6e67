#include "cli/commands.h"

namespace recur::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"check", "model-check a PRISM model (dtmc, mdp, pomdp) against properties", run_check},
      {"model", "write the PRISM models M and M' of a scenario (--out DIR)", run_model},
      {"synth", "synthesise a schedule for a scenario and verify it (the paper's pipeline)",
       run_synth},
      {"verify", "check a schedule (--schedule FILE) against a scenario", run_verify},
      {"robustness",
       "the probability that a schedule (--schedule FILE) violates each requirement under the "
       "scenario's disturbances",
       run_robustness},
      {"replan",
       "a new schedule from a step of the period (--at), e.g. with a robot down (--down), that "
       "rejoins the recurrent cycle by the end of the period",
       run_replan},
      {"sweep", "the parameter study: synthesise and verify over a_bit x pr x grid (RQ2)",
       run_sweep},
      {"sweep-merge", "join the folders of sharded sweeps into one result (--out DIR)",
       run_sweep_merge},
      {"report", "an HTML page with the pictures of a synth, robustness, sweep or check folder",
       run_report},
      {"import", "write a scenario from a building map: `recur import rmf MAP.building.yaml`",
       run_import},
  };
  return table;
}

}  // namespace recur::cli
