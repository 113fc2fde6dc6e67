// The simulator and the model checker on M^sigma must agree on every requirement: on the
// case-study schedule and on random schedules of every small example.
#include "recur/scenario/pipeline.h"

#include <gtest/gtest.h>

#include <random>

#include "recur/scenario/simulate.h"
#include "support/recur_test.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

Schedule random_walk(const Scenario& s, std::mt19937& rng, bool home) {
  const uint32_t T = s.period();
  Schedule sc;
  sc.place.assign(T + 1, std::vector<PlaceId>(s.robots.size()));
  for (size_t r = 0; r < s.robots.size(); ++r) sc.place[0][r] = s.robots[r].start;
  for (uint32_t t = 1; t <= T; ++t) {
    for (size_t r = 0; r < s.robots.size(); ++r) {
      // Stay or move, avoiding the places earlier robots take and swaps.
      auto mv = s.moves_from(sc.place[t - 1][r]);
      std::shuffle(mv.begin(), mv.end(), rng);
      PlaceId pick = sc.place[t - 1][r];
      for (PlaceId p : mv) {
        bool ok = true;
        for (size_t q = 0; q < r; ++q)
          ok = ok && sc.place[t][q] != p &&
               !(sc.place[t - 1][q] == p && sc.place[t][q] == sc.place[t - 1][r]);
        for (size_t q = r + 1; q < s.robots.size(); ++q) ok = ok && sc.place[t - 1][q] != p;
        if (ok) {
          pick = p;
          break;
        }
      }
      sc.place[t][r] = pick;
    }
  }
  if (home) sc.place[T] = sc.place[0];  // may be illegal; then only the simulator judges it
  return sc;
}

TEST(Pipeline, CaseStudyScheduleModelCheckedAndSimulatedAlike) {
  Scenario s = test::example("reduced");
  const char* places =
      "C1 R1 C1 R1 R4 R1 R3 R1 C1 C1 R1 R2 R1 C1 C1 R1 R4 R1 R3 R1 C1 C1 R1 C1 C1";
  Schedule sc;
  std::string p = places;
  for (size_t pos = 0; pos < p.size();) {
    size_t e = p.find(' ', pos);
    if (e == std::string::npos) e = p.size();
    sc.place.push_back({*s.find_place(p.substr(pos, e - pos))});
    pos = e + 1;
  }
  logic::EngineOptions opts;
  RunSummary r = verify_schedule(s, sc, opts, true);
  ASSERT_TRUE(r.model_checked);
  EXPECT_GT(r.msigma_states, 0u);
  EXPECT_EQ(r.simulation.verdict, Verdict::Incorrect);  // CT fails for R2 (case-study README)
}

class Agreement : public testing::TestWithParam<const char*> {};

TEST_P(Agreement, RandomSchedules) {
  Scenario s = test::example(GetParam());
  std::mt19937 rng(11);
  logic::EngineOptions opts;
  int checked = 0;
  for (int i = 0; i < 12; ++i) {
    Schedule sc = random_walk(s, rng, i % 2 == 0);
    RunSummary r = verify_schedule(s, sc, opts, true);  // throws on disagreement
    if (r.model_checked) ++checked;
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Examples, Agreement,
                         testing::Values("reduced", "school-one-robot", "school-two-robots"));

}  // namespace
}  // namespace recur::scenario
