// The large-scale method's Lagrangian bound alone (subgradient.h) on a scenario: the bound
// after each improvement, with its step and time, for tuning the dual method.
// Usage: recur_bound_bench SCENARIO.yaml [seconds] [upper-bound] [warm [share]]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "recur/plan/cover_windows.h"
#include "recur/plan/patrol.h"
#include "recur/plan/subgradient.h"
#include "recur/plan/visit_cuts.h"
#include "recur/plan/warm_start.h"
#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/yaml_reader.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: recur_bound_bench SCENARIO.yaml [seconds] [upper-bound] [warm [share]]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  recur::SourceFile file{argv[1], text.str()};
  recur::scenario::ReadResult r = recur::scenario::read_scenario(file);
  if (!r.scenario) {
    std::fprintf(stderr, "%s: cannot read the scenario\n", argv[1]);
    return 2;
  }
  const recur::scenario::PlanProblem problem = recur::scenario::plan_problem_from(*r.scenario);
  const recur::plan::RoomCover cover = recur::plan::cover_windows(problem);
  recur::plan::SubgradientOptions so;
  so.time_limit_s = argc > 2 ? std::atof(argv[2]) : 20;
  so.upper_bound = argc > 3 ? std::atof(argv[3]) : 0;
  so.threads = 2;
  so.cuts = recur::plan::visit_cuts(problem, cover);
  const auto t0 = std::chrono::steady_clock::now();
  // "warm": start from each robot alone with its patrol part's rooms (warm_start.h).
  if (argc > 4 && std::string(argv[4]) == "warm") {
    const recur::plan::PatrolPlan patrol = recur::plan::patrol_schedule(problem, cover);
    if (patrol.paths) {
      std::vector<double> upper;
      for (const auto& p : *patrol.paths) upper.push_back(static_cast<double>(p.energy));
      recur::plan::WarmStartOptions wo;
      wo.time_limit_s = (argc > 5 ? std::atof(argv[5]) : 0.25) * so.time_limit_s;
      wo.threads = so.threads;
      so.start = recur::plan::part_multipliers(problem, cover, so.cuts, patrol.owner, upper, wo);
      so.time_limit_s -= wo.time_limit_s;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("warm start from the patrols' parts in %.2f s\n", s);
    }
  }
  so.on_better = [&](int step, double bound) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("step %5d  %7.2f s  bound %.2f\n", step, s, bound);
  };
  const recur::plan::SubgradientResult sg = recur::plan::subgradient_bound(problem, cover, so);
  // What the relaxation does at the best multipliers: each robot's excursions off the
  // chargers (first step, length, the charger it ends on, the part of the building it visits).
  for (size_t b = 0; b < sg.paths.size(); ++b) {
    const auto& place = sg.paths[b].place;
    std::printf("%s (energy %lld):", problem.robots[b].name.c_str(),
                static_cast<long long>(sg.paths[b].energy));
    for (int t = 0; t <= problem.period; ++t) {
      if (problem.places[place[t]].is_charger) continue;
      int e = t;
      while (e <= problem.period && !problem.places[place[e]].is_charger) ++e;
      std::printf(" [%d+%d %s..%s->%s]", t, e - t, problem.places[place[t]].name.c_str(),
                  problem.places[place[e - 1]].name.c_str(),
                  e <= problem.period ? problem.places[place[e]].name.c_str() : "?");
      t = e;
    }
    std::printf("\n");
  }
  std::printf("final: %d steps, bound %.2f (%zu windows, %zu cuts)\n", sg.steps, sg.bound,
              cover.windows.size(), so.cuts.size());
  return 0;
}
