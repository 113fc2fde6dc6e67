// The bundled example scenarios through the exact method and back through the scenario
// layer's own simulator: every schedule the search returns must be judged recurrent there,
// at the same energy, with the same auto ω as the simulator's resolve_omega.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/simulate.h"
#include "recur/scenario/yaml_reader.h"
#include "support/recur_test.h"

namespace recur::scenario {
namespace {

Scenario load(const std::string& name) {
  const std::string path = recur::test::source_path("examples/" + name);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  SourceFile file{path, text.str()};
  ReadResult r = read_scenario(file);
  if (!r.scenario) ADD_FAILURE() << r.diagnostics.render_all(file);
  return r.scenario ? *r.scenario : Scenario{};
}

void expect_recurrent_in_simulator(const Scenario& s, const ExactResult& r) {
  ASSERT_TRUE(r.schedule);
  const Schedule schedule = to_schedule(*r.schedule);
  const SimulationResult given = simulate(s, schedule, to_omega(*r.schedule));
  EXPECT_EQ(given.verdict, Verdict::Recurrent);
  EXPECT_EQ(given.energy, r.schedule->energy);
  const SimulationResult resolved = simulate(s, schedule);  // the simulator's own auto ω
  EXPECT_EQ(resolved.verdict, Verdict::Recurrent);
  EXPECT_EQ(resolved.omega.robot_charge, to_omega(*r.schedule).robot_charge);
  EXPECT_EQ(resolved.omega.room_contamination, to_omega(*r.schedule).room_contamination);
  EXPECT_EQ(resolved.energy, r.schedule->energy);
}

// (school-two-robots.yaml, with auto ω for two robots, takes seconds in a release build:
// bench/exact_bench.cpp covers it.)
TEST(ExactScenario, SchoolExampleIsSolvedAndRecurrent) {
  for (const char* name : {"school-one-robot.yaml"}) {
    SCOPED_TRACE(name);
    const Scenario s = load(name);
    ExactOptions opt;
    opt.time_limit_s = 30;
    const ExactResult r = solve_exact(plan_problem_from(s), opt);
    ASSERT_EQ(r.status, ExactStatus::Optimal) << r.reason;
    expect_recurrent_in_simulator(s, r);
  }
}

TEST(ExactScenario, ReducedExampleIsRecurrentAtRateFour) {
  const Scenario s = load("reduced.yaml");
  const ExactResult r = solve_exact(plan_problem_from(s));
  ASSERT_EQ(r.status, ExactStatus::Optimal) << r.reason;
  EXPECT_EQ(r.schedule->energy, 53);
  expect_recurrent_in_simulator(s, r);
}

TEST(ExactScenario, ReducedAtRateThreeIsCorrectButNeverRecurrent) {
  Scenario s = load("reduced.yaml");
  ASSERT_EQ(s.robots.size(), 1u);
  s.robots[0].charge = 3;  // the case study's rate; reduced.yaml charges at 4
  const PlanProblem p = plan_problem_from(s);
  EXPECT_EQ(solve_exact(p).status, ExactStatus::Infeasible);
  ExactOptions opt;
  opt.room_recurrence = false;
  const ExactResult r = solve_exact(p, opt);
  ASSERT_EQ(r.status, ExactStatus::Optimal);
  const SimulationResult sim = simulate(s, to_schedule(*r.schedule), to_omega(*r.schedule));
  EXPECT_NE(sim.verdict, Verdict::Incorrect);
}

}  // namespace
}  // namespace recur::scenario
