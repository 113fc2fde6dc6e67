#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "recur/solve/solution.h"

namespace recur::logic {

/// Everything the engine needs to know from the user, as a plain struct (the CLI fills it).
struct EngineOptions {
  solve::SolveOptions solve;
  uint32_t grid_resolution = 10;
  bool fix_deadlocks = true;
  uint64_t max_states = 0;   // 0: no limit
  size_t memory_limit = 0;   // bytes; 0: no limit
  double timeout_seconds = 0;
  bool want_strategy = false;  // keep MDP strategies of optimising queries
  /// Exact rational arithmetic throughout (check --exact, PRISM's -exact; exact_checker.h).
  bool exact = false;
  std::function<void(const std::string&)> progress;
};

}  // namespace recur::logic
