// The exact method against the grid method (issue 6: "the exact method's energy is less
// than or equal to the grid method's at every g"), and the exact method's answers through
// the same verification and outputs as the grid method's. Instances are small enough that
// the grid method at g = 1..4 takes well under a second each in a debug build; the bundled
// school buildings at g = 3, 4 take minutes and gigabytes (bench/run.sh measures them).
#include <gtest/gtest.h>

#include "recur/scenario/outputs.h"
#include "recur/scenario/pipeline.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

// A corridor C1 - R1 - R2 - R3 with one robot; R2 in use 04:00-06:00.
std::string corridor(int capacity, int threshold, int r3_threshold) {
  const std::string thr = std::to_string(threshold);
  return "format: 1\nname: corridor\ntime: {step: 1h, period: 12, start: \"00:00\"}\n"
         "building:\n  chargers: [C1]\n  rooms:\n"
         "    R1: {rate: 1, threshold: " + thr + "}\n"
         "    R2: {rate: 1, threshold: " + thr + "}\n"
         "    R3: {rate: 1, threshold: " + std::to_string(r3_threshold) + "}\n"
         "  doors:\n    - [C1, R1]\n    - [R1, R2]\n    - [R2, R3]\n"
         "robots:\n  B1: {start: C1, capacity: " + std::to_string(capacity) +
         ", charge: 3, discharge: 1}\n"
         "timetable:\n  R2: [\"04:00-06:00\"]\n"
         "synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}\n";
}

// C1 - R1 - R2 - R3 - C2 with a robot on each charger; R2 in use 03:00-05:00.
const char* kPair =
    "format: 1\nname: pair\ntime: {step: 1h, period: 10, start: \"00:00\"}\n"
    "building:\n  chargers: [C1, C2]\n  rooms:\n"
    "    R1: {rate: 1, threshold: 6}\n    R2: {rate: 1, threshold: 8}\n"
    "    R3: {rate: 1, threshold: 6}\n"
    "  doors:\n    - [C1, R1]\n    - [R1, R2]\n    - [R2, R3]\n    - [R3, C2]\n"
    "robots:\n  B1: {start: C1, capacity: 4, charge: 2, discharge: 1}\n"
    "  B2: {start: C2, capacity: 4, charge: 2, discharge: 1}\n"
    "timetable:\n  R2: [\"03:00-05:00\"]\n"
    "synthesis: {a_lot: 1e7, a_bit: 316, grid: 2}\n";

SynthResult exact(const Scenario& s, ExactSynthOptions xo = {}) {
  logic::EngineOptions eo;
  return synthesise_exact(s, xo, eo);
}

// Exact energy <= grid energy wherever the grid method gives a recurrent schedule; returns
// how many resolutions were compared.
int compare_with_grid(const Scenario& s, std::initializer_list<uint32_t> grids) {
  const SynthResult x = exact(s);
  EXPECT_TRUE(x.summary.has_schedule()) << s.name;
  if (!x.summary.has_schedule()) return 0;
  EXPECT_EQ(x.summary.simulation.verdict, Verdict::Recurrent);
  EXPECT_EQ(x.summary.exact->status, "optimal");
  int compared = 0;
  for (uint32_t g : grids) {
    logic::EngineOptions eo;
    eo.grid_resolution = g;
    const SynthResult r = synthesise(s, eo);
    if (r.summary.simulation.verdict != Verdict::Recurrent) continue;
    ++compared;
    EXPECT_LE(x.summary.simulation.energy, r.summary.simulation.energy) << s.name << " g=" << g;
  }
  return compared;
}

TEST(ExactVsGrid, HandMadeBuildings) {
  EXPECT_EQ(compare_with_grid(test::from_text(corridor(6, 10, 12)), {1, 2, 3, 4}), 4);
  EXPECT_EQ(compare_with_grid(test::from_text(corridor(10, 16, 16)), {1, 2, 3, 4}), 4);
  EXPECT_EQ(compare_with_grid(test::from_text(kPair), {1, 2, 3, 4}), 4);
}

TEST(ExactVsGrid, ReducedExample) {
  // The grid method's schedules on reduced.yaml are incorrect at every g (CT fails), so
  // nothing is compared; the exact method proves 53 optimal.
  const Scenario s = test::example("reduced");
  compare_with_grid(s, {1, 2, 3, 4});
  EXPECT_EQ(exact(s).summary.simulation.energy, 53);
}

TEST(ExactPipeline, OptimalScheduleIsVerifiedLikeTheGridMethods) {
  const Scenario s = test::example("reduced");
  const SynthResult r = exact(s);
  ASSERT_TRUE(r.summary.has_schedule());
  ASSERT_TRUE(r.summary.model_checked);  // M^sigma built and checked
  EXPECT_FALSE(r.msigma.prism.empty());
  EXPECT_GT(r.summary.msigma_states, 0u);
  EXPECT_FALSE(r.m.prism.empty());
  EXPECT_EQ(r.summary.method, "exact");
  EXPECT_EQ(r.summary.exact->status, "optimal");
  EXPECT_EQ(r.summary.exact->lower_bound, 53);
  EXPECT_EQ(*r.summary.exact->energy, 53);
  const std::string md = report_markdown(s, r.summary);
  EXPECT_NE(md.find("optimal: the search was complete"), std::string::npos) << md;
  EXPECT_NE(summary_json(s, r.summary).find("\"method\": \"exact\""), std::string::npos);
}

TEST(ExactPipeline, InfeasibleIsAProofWithoutSchedule) {
  Scenario s = test::example("reduced");
  s.robots[0].charge = 3;  // the case study's rate: correct schedules, no recurrent one
  const SynthResult r = exact(s);
  EXPECT_FALSE(r.summary.has_schedule());
  EXPECT_TRUE(r.msigma.prism.empty());
  EXPECT_EQ(r.summary.exact->status, "infeasible");
  EXPECT_EQ(run_verdict(r.summary), "infeasible");
  const std::string text = summary_text(s, r.summary);
  EXPECT_NE(text.find("no recurrent schedule exists at these omega values (B1 = 6; rooms auto)"),
            std::string::npos)
      << text;
  EXPECT_NE(verdicts_json(s, r.summary).find("\"verdict\": \"infeasible\""), std::string::npos);
}

TEST(ExactPipeline, ParetoFrontIsVerifiedPointByPoint) {
  const Scenario s = test::from_text(corridor(10, 16, 16));
  ExactSynthOptions xo;
  xo.objective = "pareto";
  const SynthResult r = exact(s, xo);
  const ExactReport& x = *r.summary.exact;
  ASSERT_GE(x.pareto.size(), 3u);
  EXPECT_TRUE(x.pareto_complete);
  for (size_t i = 0; i < x.pareto.size(); ++i) {
    EXPECT_EQ(x.pareto[i].verdict, "recurrent");
    if (i) {
      EXPECT_LT(x.pareto[i].worst_contamination, x.pareto[i - 1].worst_contamination);
      EXPECT_GT(x.pareto[i].energy, x.pareto[i - 1].energy);
    }
  }
  // The schedule shown is the least-energy point; max-contamination shows the cleanest.
  EXPECT_EQ(r.summary.simulation.energy, x.pareto.front().energy);
  xo.objective = "max-contamination";
  const SynthResult c = exact(s, xo);
  EXPECT_EQ(c.summary.simulation.energy, x.pareto.back().energy);
  EXPECT_EQ(c.summary.exact->worst_contamination, x.pareto.back().worst_contamination);
  EXPECT_NE(report_markdown(s, r.summary).find("| worst contamination | energy |"),
            std::string::npos);
}

TEST(ExactPipeline, MinRobots) {
  ExactSynthOptions xo;
  xo.min_robots = true;
  // School building, two robots: one suffices, at the same energy as two (36).
  const Scenario s = test::example("school-two-robots");
  const SynthResult r = exact(s, xo);
  ASSERT_TRUE(r.subset);
  EXPECT_EQ(r.subset->robots.size(), 1u);
  EXPECT_EQ(r.summary.exact->robot_count, 1);
  EXPECT_TRUE(r.summary.exact->min_robots_complete);
  EXPECT_EQ(r.summary.simulation.verdict, Verdict::Recurrent);
  EXPECT_EQ(r.summary.simulation.energy, 36);
  // The pair's corridor needs both robots.
  const SynthResult p = exact(test::from_text(kPair), xo);
  EXPECT_EQ(p.summary.exact->robot_count, 2);
}

TEST(ExactPipeline, BudgetGivesBestFoundAndALowerBound) {
  ExactSynthOptions xo;
  xo.max_states = 30;
  const SynthResult r = exact(test::from_text(kPair), xo);
  const ExactReport& x = *r.summary.exact;
  if (r.summary.has_schedule()) {
    EXPECT_TRUE(x.status == "feasible" || x.status == "optimal") << x.status;
    EXPECT_LE(x.lower_bound, r.summary.simulation.energy);
    EXPECT_EQ(r.summary.simulation.verdict, Verdict::Recurrent);
  } else {
    EXPECT_EQ(x.status, "unknown");
  }
}

}  // namespace
}  // namespace recur::scenario
