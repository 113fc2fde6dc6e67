#pragma once
// The command table (ninja's kTools habit): one row per subcommand.
#include <string>
#include <vector>

#include "cli/options.h"

namespace recur::cli {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const CliOptions&);
};

/// Every subcommand, in the order `recur --help` lists them.
const std::vector<Command>& commands();

/// Command handlers, one file each (cmd_<name>.cpp). They return the process exit code and
/// throw recur::Error for bad input, unsupported features and limits.
int run_check(const CliOptions&);
int run_model(const CliOptions&);
int run_verify(const CliOptions&);
int run_robustness(const CliOptions&);
int run_replan(const CliOptions&);
int run_synth(const CliOptions&);
int run_sweep(const CliOptions&);
int run_sweep_merge(const CliOptions&);
int run_report(const CliOptions&);
int run_import(const CliOptions&);

}  // namespace recur::cli
