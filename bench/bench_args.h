#pragma once
// What the planner's benchmark executables share: reading the scenario a run is given and the
// `name:A:B:C` options that set a few integers at once.
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::bench {

/// The planning problem of the scenario file at `path`; nullopt (after saying so on stderr) when
/// it cannot be read. Benchmarks are run by hand on known scenarios, so no diagnostics beyond.
inline std::optional<scenario::PlanProblem> read_problem(const char* path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const SourceFile file{path, text.str()};
  const scenario::ReadResult r = scenario::read_scenario(file);
  if (!r.scenario) {
    std::fprintf(stderr, "%s: cannot read the scenario\n", path);
    return std::nullopt;
  }
  return scenario::plan_problem_from(*r.scenario);
}

/// Reads the last argument of the form `prefix` + "A:B:C" into a, b and c, leaving any of them
/// that the argument omits (or all, when no argument has the prefix) as they were.
inline void colon_ints(int argc, char** argv, const std::string& prefix, int& a, int& b, int& c) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind(prefix, 0) == 0) std::sscanf(arg.c_str() + prefix.size(), "%d:%d:%d", &a, &b, &c);
  }
}

}  // namespace recur::bench
