# args: --help
# exit: 0
--- stdout
recur: synthesise and verify schedules for robot collectives with recurrent tasks; a PRISM-language model checker (dtmc, mdp, pomdp)
Usage: recur [OPTIONS] SUBCOMMAND

Options:
  -h,--help                   Print this help message and exit
  --version                   Display program version information and exit

Subcommands:
  check                       model-check a PRISM model (dtmc, mdp, pomdp) against properties
  model                       write the PRISM models M and M' of a scenario (--out DIR)
  synth                       synthesise a schedule for a scenario and verify it (the paper's pipeline)
  verify                      check a schedule (--schedule FILE) against a scenario
  robustness                  the probability that a schedule (--schedule FILE) violates each requirement under the scenario's disturbances
  replan                      a new schedule from a step of the period (--at), e.g. with a robot down (--down), that rejoins the recurrent cycle by the end of the period
  sweep                       the parameter study: synthesise and verify over a_bit x pr x grid (RQ2)
  sweep-merge                 join the folders of sharded sweeps into one result (--out DIR)
  report                      an HTML page with the pictures of a synth, robustness, sweep or check folder
  import                      write a scenario from a building map: `recur import rmf MAP.building.yaml`

Exit codes: 0 done (synth/verify: every requirement holds), 1 a requirement does not hold, 2 bad input or usage, 3 unsupported feature, 4 a limit was reached, 70 internal error.
--- stderr

