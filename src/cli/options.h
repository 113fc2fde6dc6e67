#pragma once
// Every value a flag can set, in one plain struct. Only options_table.cpp knows flag names;
// command handlers read this struct and pass layer-specific option structs on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace recur::cli {

struct CliOptions {
  // Input files (positional).
  std::string model_file;     // check: the PRISM model
  std::string scenario_file;  // model/synth/verify/sweep: the YAML scenario
  std::vector<std::string> dirs;  // report/sweep-merge: folders

  // Properties.
  std::string props_file;
  std::vector<std::string> prop_texts;  // --prop, may repeat
  std::vector<int> property_indices;    // --property N (1-based), may repeat
  std::string constants;                // --const a=1,b=2:4

  // Engine.
  double epsilon = 1e-6;
  bool absolute = false;        // --absolute: absolute convergence criterion
  uint32_t max_iters = 100000;
  bool sound = false;     // accepted for compatibility: sound is the default
  bool plain_vi = false;  // PRISM's value iteration without certified bounds
  bool exact = false;     // check --exact: rational arithmetic (logic/exact_checker.h)
  bool gauss_seidel = false;
  uint32_t grid_resolution = 10;
  bool no_fix_deadlocks = false;

  // Limits (0 = none).
  uint64_t max_states = 0;
  std::string memory_limit;  // "8g", "512m", bytes
  double timeout = 0;

  // Outputs.
  bool json = false;
  bool quiet = false;
  bool progress = false;  // --progress: progress lines even when stderr is no terminal
  std::string export_model;
  std::string export_strategy;
  std::string out_dir;

  // Scenario pipeline.
  std::string schedule_file;
  std::string method;     // synth: exact | grid ("" = default: exact)
  std::string objective;  // synth --method exact: energy | max-contamination | pareto
  bool min_robots = false;  // synth --method exact: least number of robots first
  std::string calendar_date;  // synth: first day of schedule.ics (YYYY-MM-DD; "" = today, UTC)
  bool explain = false;
  int64_t margin = 0;  // synth: keep every room and battery this many steps from its limit
  std::string max_contamination;  // synth: "4" or "80%" (of each room's threshold); "" = none
  std::string max_extra_energy;   // synth --objective robust: "10%" or an energy ("" = 10%)

  // Import (`recur import rmf MAP`): the flags as given; cmd_import.cpp checks them.
  std::string import_kind;  // "rmf"
  std::string map_file;
  std::string level, graph, robots, speed, step, period;
  std::string rate, threshold, capacity, charge, discharge;

  // Exports: the fleet named in rmf-*-tasks.json ("" = the scenario's name).
  std::string rmf_fleet;

  // Robustness (recur robustness).
  uint32_t periods = 1;       // --periods n
  uint64_t samples = 100000;  // --samples: Monte Carlo runs
  uint64_t seed = 1;          // --seed

  // Replanning (recur replan).
  std::string replan_at;          // --at HH:MM or step:N
  std::string state_file;         // --state: the observed state (JSON)
  std::vector<std::string> down;  // --down ROBOT, may repeat

  // Parameter study (sweep).
  std::string a_bit_values;          // --a-bit 1,3,6 or from:to:step
  std::string pr_values;             // --pr: per-room probabilities
  std::string cumulative_pr_values;  // --cumulative-pr: spread evenly over the rooms
  std::string grid_values;           // --grid 1:4
  uint32_t jobs = 0;                 // 0 = every core
  std::string shard;                 // "i/n"
};

/// Bytes from "8g", "512m", "100k" or a plain number; throws Error{Usage} when malformed.
size_t parse_memory(const std::string& text);

}  // namespace recur::cli
