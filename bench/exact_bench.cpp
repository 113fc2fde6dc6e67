// Exact method on the case-study buildings and the bundled examples: status, energy,
// lower bound, states, time and peak memory per instance (issue 6's table).
// Usage: recur_exact_bench [time-limit-seconds]   (run from the repository root)
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "recur/scenario/exact/example_problems.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/yaml_reader.h"

using namespace recur::scenario;

namespace {

void row(const std::string& name, const PlanProblem& p, ExactOptions opt) {
  const ExactResult r = solve_exact(p, opt);
  std::printf("| %-26s | %-10s | %6s | %6lld | %10llu | %10llu | %8.2f | %7.1f |\n", name.c_str(),
              to_string(r.status),
              r.schedule ? std::to_string(r.schedule->energy).c_str() : "-",
              static_cast<long long>(r.lower_bound),
              static_cast<unsigned long long>(r.stats.states_expanded),
              static_cast<unsigned long long>(r.stats.states_kept), r.stats.time_s,
              r.stats.peak_memory_bytes / 1048576.0);
  std::fflush(stdout);
}

bool load(const std::string& path, PlanProblem& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  recur::SourceFile file{path, text.str()};
  ReadResult r = read_scenario(file);
  if (!r.scenario) return false;
  out = plan_problem_from(*r.scenario);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  ExactOptions opt;
  opt.time_limit_s = argc > 1 ? std::atof(argv[1]) : 60;
  std::printf("| instance | status | energy | lower bound | expanded | kept | time s | peak RSS MB |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (int cr : {2, 3, 4}) row("reduced cr" + std::to_string(cr), reduced_building(cr), opt);
  ExactOptions correct = opt;
  correct.room_recurrence = false;
  for (int cr : {2, 3}) row("reduced cr" + std::to_string(cr) + " (correct only)", reduced_building(cr), correct);
  row("two robots (paper building)", two_robot_building(), opt);
  row("3r11, omega 6", scaled_3r11(), opt);
  for (const char* name : {"school-one-robot", "school-two-robots", "reduced", "eleven-rooms"}) {
    PlanProblem p;
    if (load(std::string("examples/") + name + ".yaml", p)) row(std::string(name) + ".yaml", p, opt);
  }
  return 0;
}
