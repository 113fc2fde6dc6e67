// The exact method against the grid method (issue 6: "the exact method's energy is less
// than or equal to the grid method's at every g"), and the exact method's answers through
// the same verification and outputs as the grid method's. Instances are small enough that
// the grid method at g = 1..4 takes well under a second each in a debug build; the bundled
// school buildings at g = 3, 4 take minutes and gigabytes (bench/run.sh measures them).
#include <gtest/gtest.h>

#include <map>

#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_from_scenario.h"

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
  // What the grid method gives on reduced.yaml (charge rate 4), as `recur synth --method grid
  // --gridresolution g` prints it: at g = 1 an incorrect schedule (CT fails), at g = 2..4 a
  // correct one (BC, CT, UT, FR, omegaR hold) that is not recurrent (omegaC fails: some room
  // ends dirtier than any omega it could start from), energy 52. No recurrent schedule to
  // compare with, so the comparison is with the exact method's least-energy *correct*
  // schedule, which may use no more energy than any correct one; the exact method's
  // recurrent optimum is 53.
  const Scenario s = test::example("reduced");
  const std::map<uint32_t, std::pair<Verdict, int64_t>> want = {
      {1, {Verdict::Incorrect, 48}},
      {2, {Verdict::Correct, 52}},
      {3, {Verdict::Correct, 52}},
      {4, {Verdict::Correct, 52}}};
  ExactOptions correct_only;
  correct_only.room_recurrence = false;
  const ExactResult least_correct = solve_exact(plan_problem_from(s), correct_only);
  ASSERT_EQ(least_correct.status, ExactStatus::Optimal);
  ASSERT_TRUE(least_correct.schedule);
  for (const auto& [g, verdict_energy] : want) {
    logic::EngineOptions eo;
    eo.grid_resolution = g;
    const SynthResult r = synthesise(s, eo);
    EXPECT_EQ(verdict_name(r.summary.simulation.verdict), verdict_name(verdict_energy.first))
        << "g=" << g;
    EXPECT_EQ(r.summary.simulation.energy, verdict_energy.second) << "g=" << g;
    ASSERT_TRUE(r.summary.model_checked) << "g=" << g;
    if (r.summary.simulation.verdict == Verdict::Correct) {
      int omega_c_fails = 0;
      for (const auto& q : r.summary.simulation.requirements) {
        if (q.id == "omegaC") omega_c_fails += !q.holds;
        else EXPECT_TRUE(q.holds) << q.id << " " << q.subject << " g=" << g;
      }
      EXPECT_GT(omega_c_fails, 0) << "g=" << g;
      EXPECT_LE(least_correct.schedule->energy, r.summary.simulation.energy) << "g=" << g;
    }
  }
  EXPECT_EQ(compare_with_grid(s, {1, 2, 3, 4}), 0);  // no recurrent grid schedule
  EXPECT_EQ(exact(s).summary.simulation.energy, 53);
  EXPECT_LE(least_correct.schedule->energy, 53);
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

TEST(ExactPipeline, InfeasibleIsACompleteSearchWithoutSchedule) {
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
  // What backs the answer is the complete search; recur writes no certificate, so its words
  // claim no proof (issue 11).
  EXPECT_NE(text.find("the search over every schedule was complete"), std::string::npos) << text;
  for (const std::string& out : {text, report_markdown(s, r.summary), verdicts_json(s, r.summary)})
    for (const char* word : {"proof", "proven", "certificate"})
      EXPECT_EQ(out.find(word), std::string::npos) << word << " in " << out;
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
  EXPECT_NE(report_markdown(s, r.summary)
                .find("| worst contamination | share of threshold | energy | status | verdict | "
                      "schedule |"),
            std::string::npos);
  // One schedule per point, each verifying with the point's energy and contamination; the
  // share is the worst contamination over the threshold (every room of the corridor has 16).
  ASSERT_EQ(r.pareto_schedules.size(), x.pareto.size());
  for (size_t i = 0; i < x.pareto.size(); ++i) {
    const SimulationResult v = simulate(s, r.pareto_schedules[i]);
    EXPECT_EQ(v.verdict, Verdict::Recurrent);
    EXPECT_EQ(v.energy, x.pareto[i].energy);
    EXPECT_EQ(worst_share(s, v.trace).peak, x.pareto[i].worst_contamination);
    EXPECT_DOUBLE_EQ(x.pareto[i].worst_share,
                     static_cast<double>(x.pareto[i].worst_contamination) / 16.0);
    EXPECT_EQ(pareto_file_name(x.pareto[i]),
              "pareto-worst-" + std::to_string(x.pareto[i].worst_contamination) + "-energy-" +
                  std::to_string(x.pareto[i].energy) + ".csv");
  }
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
  EXPECT_TRUE(r.summary.exact->min_robots_cheapest);
  EXPECT_NE(report_markdown(*r.subset, r.summary)
                .find("; no other subset of this size has a recurrent schedule with less energy"),
            std::string::npos);
  EXPECT_NE(summary_json(*r.subset, r.summary).find("\"complete\": true, \"cheapest\": true"),
            std::string::npos);
  // The pair's corridor needs both robots.
  const SynthResult p = exact(test::from_text(kPair), xo);
  EXPECT_EQ(p.summary.exact->robot_count, 2);
}

TEST(ExactPipeline, BudgetGivesBestFoundAndALowerBound) {
  // The pair's optimum is 16. A budget of 30 states stops the exact pass after the beam pass
  // found that schedule: status feasible, the schedule verified recurrent, a lower bound
  // below the optimum. On reduced.yaml at charge rate 3, which has no recurrent schedule
  // (infeasible without a budget, ExactPipeline.InfeasibleIsACompleteSearchWithoutSchedule), the
  // beam pass finds nothing and the same budget stops the search before any schedule.
  const Scenario pair = test::from_text(kPair);
  const SynthResult full = exact(pair);
  ASSERT_EQ(full.summary.exact->status, "optimal");
  const int64_t optimum = full.summary.simulation.energy;
  EXPECT_EQ(optimum, 16);
  // The budget holds in every pass, the beam pass included: the least budget (of a doubling
  // sequence) that leaves the beam pass its schedule but stops the exact pass.
  ExactSynthOptions xo;
  SynthResult r;
  for (uint64_t budget = 30; budget <= 30 * 1024; budget *= 2) {
    xo.max_states = budget;
    r = exact(pair, xo);
    if (r.summary.has_schedule()) break;
  }
  const ExactReport& x = *r.summary.exact;
  ASSERT_TRUE(r.summary.has_schedule());
  EXPECT_EQ(x.status, "feasible");
  EXPECT_EQ(r.summary.simulation.verdict, Verdict::Recurrent);
  EXPECT_GE(r.summary.simulation.energy, optimum);
  EXPECT_LE(x.lower_bound, optimum);
  EXPECT_LT(x.lower_bound, r.summary.simulation.energy);  // the budget left a gap
  EXPECT_NE(summary_text(pair, r.summary).find("best found within the budget"), std::string::npos);
  Scenario none = test::example("reduced");
  none.robots[0].charge = 3;
  xo.max_states = 30;
  const SynthResult u = exact(none, xo);
  EXPECT_FALSE(u.summary.has_schedule());
  EXPECT_EQ(u.summary.exact->status, "unknown");
  EXPECT_EQ(run_verdict(u.summary), "unknown");
}

}  // namespace
}  // namespace recur::scenario
