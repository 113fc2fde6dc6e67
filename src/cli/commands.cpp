#include "cli/commands.h"

namespace recur::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"check", "model-check a PRISM model (dtmc, mdp, pomdp) against properties", run_check},
  };
  return table;
}

}  // namespace recur::cli
