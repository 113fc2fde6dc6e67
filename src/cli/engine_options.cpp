#include "cli/engine_options.h"

namespace recur::cli {

logic::EngineOptions engine_options(const CliOptions& o) {
  logic::EngineOptions eo;
  eo.solve.epsilon = o.epsilon;
  eo.solve.relative = !o.absolute;
  eo.solve.max_iterations = o.max_iters;
  eo.solve.sound = !o.plain_vi;
  eo.solve.gauss_seidel = o.gauss_seidel;
  eo.grid_resolution = o.grid_resolution;
  eo.fix_deadlocks = !o.no_fix_deadlocks;
  eo.max_states = o.max_states;
  eo.memory_limit = parse_memory(o.memory_limit);
  eo.timeout_seconds = o.timeout;
  eo.exact = o.exact;
  return eo;
}

}  // namespace recur::cli
