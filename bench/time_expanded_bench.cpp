// The time-expanded MILP (plan/time_expanded.h) alone on a scenario: its size, CBC's answer,
// the energy and bound, and the time, for deciding where the portfolio should use it.
// Usage: recur_time_expanded_bench SCENARIO.yaml [seconds] [feasibility] [nocuts] [threads2] [away]
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "bench_args.h"
#include "recur/plan/time_expanded.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: recur_time_expanded_bench SCENARIO.yaml [seconds] [feasibility] [nocuts] "
                 "[threads2] [away]\n");
    return 2;
  }
  const std::optional<recur::scenario::PlanProblem> read = recur::bench::read_problem(argv[1]);
  if (!read) return 2;
  const recur::scenario::PlanProblem& problem = *read;
  recur::plan::TimeExpandedOptions o;
  o.time_limit_s = argc > 2 ? std::atof(argv[2]) : 60;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "feasibility") o.energy = false;
    if (a == "nocuts") o.visit_cuts = false;
    if (a == "threads2") o.threads = 2;
    if (a == "away") o.away_steps = true;
  }
  const recur::plan::TimeExpandedResult res = recur::plan::solve_time_expanded(problem, o);
  std::printf("%s: %d rows, %d columns, %s (%s), energy %lld, lower bound %lld, %.2f s\n", argv[1],
              res.rows, res.columns, recur::scenario::to_string(res.status), res.reason.c_str(),
              res.schedule ? static_cast<long long>(res.schedule->energy) : -1LL,
              static_cast<long long>(res.lower_bound), res.time_s);
  if (res.schedule)
    for (size_t t = 0; t < res.schedule->place.size(); ++t) {
      std::printf("%3zu", t);
      for (size_t k = 0; k < res.schedule->place[t].size(); ++k)
        std::printf("  %-10s %2d", problem.places[res.schedule->place[t][k]].name.c_str(),
                    res.schedule->charge[t][k]);
      std::printf("\n");
    }
  return 0;
}
