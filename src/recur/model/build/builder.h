#pragma once
// Explicit-state construction of a checked PRISM program: reachable states from the initial
// states, PRISM's synchronisation semantics, deadlock handling, labels, rewards, observations.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "recur/lang/program.h"
#include "recur/model/exact_model.h"
#include "recur/model/model.h"

namespace recur::model::build {

struct BuildOptions {
  bool fix_deadlocks = true;   // PRISM's default: self-loops, with a warning
  uint64_t max_states = 0;     // 0: no limit
  size_t memory_limit = 0;     // bytes; 0: no limit
  double timeout_seconds = 0;  // 0: no limit
  bool sort_states = true;     // PRISM numbers states in lexicographic order of valuations
  /// Exact mode (the program must be checked with exact = true): guards, updates, labels and
  /// rewards are evaluated in rational arithmetic and BuildResult::exact holds the rational
  /// probabilities and rewards; probabilities must sum to exactly 1.
  bool exact = false;
  /// Threads the build may use (0: the machine's cores). With two or more, a build that sorts
  /// its states (not exact, not a POMDP) explores on all of them (parallel.h); otherwise a
  /// second one faults in the big arrays' fresh pages while the first fills them
  /// (base/prefault.h). They evaluate the labels and state rewards of parts of the states.
  /// The model, warnings and errors are the same for any number.
  unsigned threads = 0;
  /// States explored on one thread before a build on several threads hands over to them.
  /// Below about 2^18 states the threads' start-up, their half-empty pages (a thin model such
  /// as egl ends in pages of a few states) and their own row arrays cost more than they save.
  uint32_t parallel_from_states = 1u << 18;
  std::function<void(const std::string&)> progress;
};

struct BuildStats {
  uint32_t states = 0;
  uint32_t choices = 0;
  uint64_t transitions = 0;
  uint32_t initial_states = 0;
  uint32_t deadlocks = 0;
  double seconds = 0;
};

struct BuildResult {
  Model model;
  BuildStats stats;
  std::vector<std::string> warnings;
  /// POMDPs only (empty otherwise): the new id of each state in the order exploration first
  /// met them (PRISM's construction order), which the fixed-grid method follows.
  std::vector<uint32_t> discovery_order;
  std::shared_ptr<const ExactModel> exact;  // exact mode only
};

/// Builds the reachable part of `prog`. Throws Error{Input} with a located message for
/// modelling errors found while exploring (a variable leaving its range, probabilities that do
/// not sum to 1, a deadlock under fix_deadlocks=false), Error{Limit} when a limit is reached.
BuildResult build_model(const lang::CheckedProgram& prog, const BuildOptions& opts);

}  // namespace recur::model::build
