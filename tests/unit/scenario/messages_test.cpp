// The simulator's messages for people (issue 15 item 5): failures in the order things go
// wrong, the verdict words, the omega that fell back, frozen robots in the table, and the
// worst contamination as a share of each room's threshold.
#include <gtest/gtest.h>

#include "recur/scenario/schedule.h"
#include "recur/scenario/simulate.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

// C1 - Hall - Kitchen, the kitchen in use 10:00-11:00 (step 2), one robot of 3 units.
const char* kBuilding = R"(format: 1
name: messages
time: {step: 1h, period: 6, start: "08:00"}
building:
  chargers: [C1]
  rooms:
    Hall: {rate: 1, threshold: 10}
    Kitchen: {rate: 1, threshold: 8}
  doors:
    - [C1, Hall]
    - [Hall, Kitchen]
robots:
  B1: {start: C1, capacity: 3, charge: 2, discharge: 1, omega: 3}
timetable:
  Kitchen: ["10:00-11:00"]
)";

Schedule one_robot(const Scenario& s, std::initializer_list<const char*> places) {
  Schedule sc;
  for (const char* p : places) sc.place.push_back({*s.find_place(p)});
  return sc;
}

TEST(Messages, FailuresComeInTimeOrderCauseFirst) {
  const Scenario s = test::from_text(kBuilding);
  // Into the kitchen in use (UT, step 2), battery empty in the hall (BC, step 3), never home.
  const SimulationResult r =
      simulate(s, one_robot(s, {"C1", "Hall", "Kitchen", "Hall", "Kitchen", "Hall", "C1"}));
  const std::vector<RequirementResult> f = failures_in_time_order(r.requirements);
  std::vector<std::string> ids;
  ids.reserve(f.size());
  for (const auto& q : f) ids.push_back(q.id + "@" + std::to_string(*q.first_step));
  EXPECT_EQ(ids, (std::vector<std::string>{"UT@2", "BC@3", "FR@6", "omegaR@6"}));
  // The report order (by requirement) is unchanged: FR before UT.
  EXPECT_EQ(r.requirements[1].id, "FR");
  ASSERT_TRUE(r.trace.stopped.has_value());
  EXPECT_EQ(*r.trace.stopped, 3u);
}

TEST(Messages, AtOneStepTheCauseComesBeforeTheEndOfPeriod) {
  std::vector<RequirementResult> in = {{"FR", "B1", false, 6u, ""},
                                       {"CT", "Hall", false, 6u, ""},
                                       {"BC", "B1", false, 6u, ""},
                                       {"MOVE", "B1", false, 6u, ""},
                                       {"UT", "Hall", true, std::nullopt, ""}};
  std::vector<std::string> ids;
  for (const auto& q : failures_in_time_order(in)) ids.push_back(q.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"MOVE", "BC", "CT", "FR"}));
}

TEST(Messages, TheTableShowsFrozenRobotsInBrackets) {
  const Scenario s = test::from_text(kBuilding);
  const Schedule sc = one_robot(s, {"C1", "Hall", "Kitchen", "Hall", "Kitchen", "Hall", "C1"});
  const std::string table = schedule_table(s, sc, 3u);
  EXPECT_NE(table.find("B1 | C1 Hall Kitchen Hall (Hall) (Hall) (Hall)"), std::string::npos)
      << table;
  EXPECT_EQ(schedule_table(s, sc).find('('), std::string::npos);
}

TEST(Messages, VerdictWordsDoNotReadAsAPass) {
  EXPECT_EQ(verdict_name(Verdict::Correct), "correct");  // the JSON value stays
  EXPECT_EQ(verdict_label(Verdict::Correct), "not recurrent");
  EXPECT_EQ(verdict_label(Verdict::Incorrect), "unsafe");
  EXPECT_NE(verdict_text(Verdict::Correct).find("cannot repeat"), std::string::npos);
  EXPECT_NE(verdict_text(Verdict::Correct).find("\"correct\""), std::string::npos);
  EXPECT_EQ(verdict_text(Verdict::Recurrent).rfind("recurrent", 0), 0u);
}

TEST(Messages, AnOmegaThatFellBackSaysSo) {
  // The kitchen is never cleaned: no contamination repeats below its threshold, so its auto
  // omega falls back to 0 (a clean start) and omegaC fails; the message must say why.
  const Scenario s = test::from_text(kBuilding);
  const SimulationResult r =
      simulate(s, one_robot(s, {"C1", "Hall", "C1", "Hall", "C1", "C1", "C1"}));
  EXPECT_EQ(r.verdict, Verdict::Correct);
  bool found = false;
  for (const auto& q : r.requirements)
    if (q.id == "omegaC" && q.subject == "Kitchen") {
      found = true;
      EXPECT_FALSE(q.holds);
      EXPECT_NE(q.detail.find("above its omega 0 (omega fell back to 0"), std::string::npos)
          << q.detail;
    }
  EXPECT_TRUE(found);
  // With that omega given (not resolved), nothing fell back: the bare value.
  const SimulationResult given =
      simulate(s, one_robot(s, {"C1", "Hall", "C1", "Hall", "C1", "C1", "C1"}), r.omega);
  for (const auto& q : given.requirements) {
    if (q.id == "omegaC" && q.subject == "Kitchen") {
      EXPECT_EQ(q.detail.find("fell back"), std::string::npos);
    }
  }
}

TEST(Messages, WorstShareIsRelativeToEachRoomsThreshold) {
  const Scenario s = test::from_text(kBuilding);
  Trace tr;
  // Hall reaches 6 of 10 (60%), the kitchen 5 of 8 (62.5%): the kitchen is the worse.
  tr.contamination = {{0, 0}, {6, 2}, {3, 5}};
  const WorstShare w = worst_share(s, tr);
  EXPECT_EQ(s.rooms[w.room].name, "Kitchen");
  EXPECT_EQ(w.peak, 5);
  EXPECT_DOUBLE_EQ(w.share, 0.625);
}

}  // namespace
}  // namespace recur::scenario
