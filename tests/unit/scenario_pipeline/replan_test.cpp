// recur replan's library: the --at rule, the state file reader's located errors, and replan()
// on the school: the state the schedule reaches, a down robot, a state that already breaks CT.
#include "recur/scenario/replan.h"

#include <gtest/gtest.h>

#include <string>

#include "recur/base/error.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/replan_state.h"
#include "recur/scenario/simulate.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

Schedule school_schedule(const Scenario& s) {
  ExactSynthOptions xo;
  logic::EngineOptions eo;
  SynthResult r = synthesise_exact(s, xo, eo);
  EXPECT_TRUE(r.summary.has_schedule());
  return r.summary.schedule;
}

TEST(ReplanStep, ClockTimesOnTheGridAndSteps) {
  const Scenario s = test::example("school-two-robots");
  EXPECT_EQ(replan_step(s, "10:00"), 10u);
  EXPECT_EQ(replan_step(s, "00:00"), 0u);
  EXPECT_EQ(replan_step(s, "step:23"), 23u);
  try {
    replan_step(s, "10:30");
    FAIL() << "10:30 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("10:00 (step:10) and 11:00 (step:11)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(replan_step(s, "step:24"), Error);
  EXPECT_THROW(replan_step(s, "25:00"), Error);
  EXPECT_THROW(replan_step(s, "step:x"), Error);
}

TEST(ReplanState, ReadsAValidFile) {
  const Scenario s = test::example("school-two-robots");
  const SourceFile f{
      "now.json",
      R"({"robots": {"B1": {"place": "R1", "charge": 3}, "B2": {"place": "C2", "charge": 4}},
 "rooms": {"R1": 0, "R2": 5, "R3": 1, "R4": 2, "R5": 30}})"};
  const ReplanStateReadResult r = read_replan_state(s, f, 10);
  ASSERT_TRUE(r.state) << r.diagnostics.render_all(f);
  EXPECT_EQ(r.state->step, 10u);
  EXPECT_EQ(s.places[r.state->place[0]].name, "R1");
  EXPECT_EQ(r.state->charge[0], 3);
  EXPECT_EQ(r.state->contamination[1], 5);
  EXPECT_EQ(r.state->contamination[4], 24);  // counted up to the threshold, as M^sigma does
}

TEST(ReplanState, ErrorsAreLocated) {
  const Scenario s = test::example("school-two-robots");
  const SourceFile f{"now.json",
                     "{\"robots\": {\"B1\": {\"place\": \"R9\", \"charge\": 3},\n"
                     "            \"B2\": {\"place\": \"C2\", \"charge\": 4, \"speed\": 1}},\n"
                     " \"rooms\": {\"R1\": 0}}"};
  const ReplanStateReadResult r = read_replan_state(s, f, 10);
  ASSERT_FALSE(r.state);
  const std::string text = r.diagnostics.render_all(f);
  EXPECT_NE(text.find("now.json:1:29: error: unknown place \"R9\""), std::string::npos) << text;
  EXPECT_NE(text.find("now.json:2:48: error: unknown key \"speed\""), std::string::npos) << text;
  EXPECT_NE(text.find("no contamination for room \"R2\""), std::string::npos) << text;
  const SourceFile broken{"bad.json", "{\"robots\": [1, 2}"};
  EXPECT_FALSE(read_replan_state(s, broken, 1).state);
  const SourceFile same{
      "same.json",
      R"({"robots": {"B1": {"place": "C1", "charge": 3}, "B2": {"place": "C1", "charge": 4}},
 "rooms": {"R1": 0, "R2": 0, "R3": 0, "R4": 0, "R5": 0}})"};
  const std::string both = read_replan_state(s, same, 1).diagnostics.render_all(same);
  EXPECT_NE(both.find("cannot both be in \"C1\""), std::string::npos) << both;
}

TEST(Replan, FromTheStateTheScheduleReachesNeverCostsMoreThanTheSchedule) {
  const Scenario s = test::example("school-two-robots");
  const Schedule plan = school_schedule(s);
  const SimulationResult sim = simulate(s, plan);
  logic::EngineOptions eo;
  for (uint32_t t : {0u, 7u, 10u, 15u, 23u}) {
    SCOPED_TRACE("step " + std::to_string(t));
    const ReplanState st = state_reached(s, plan, t);
    const ReplanResult r = replan(s, plan, st, ReplanOptions{}, eo);
    ASSERT_EQ(r.status, ReplanStatus::Replanned) << r.reason;
    EXPECT_TRUE(r.optimal);
    EXPECT_TRUE(r.model_checked);
    for (const RequirementResult& q : r.checks) EXPECT_TRUE(q.holds) << q.id << " " << q.subject;
    // The plan's own rest is a candidate, so the optimum is at most its energy.
    int64_t rest = 0;
    for (uint32_t u = t; u < s.period(); ++u)
      for (size_t b = 0; b < s.robots.size(); ++b)
        rest += s.robots[b].capacity - sim.trace.charge[u][b];
    EXPECT_LE(r.energy, rest);
    ASSERT_EQ(r.rest.place.size(), s.period() - t + 1);
    EXPECT_EQ(r.rest.place[0], st.place);
  }
}

TEST(Replan, DownRobotBlocksItsPlaceAndItsRoomIsLost) {
  const Scenario s = test::example("school-two-robots");
  const Schedule plan = school_schedule(s);
  const ReplanState st = state_reached(s, plan, 10);
  ReplanOptions o;
  o.down = {1};  // B2
  logic::EngineOptions eo;
  const ReplanResult r = replan(s, plan, st, o, eo);
  ASSERT_TRUE(r.next.has_value());  // B1 alone has a recurrent schedule
  ASSERT_EQ(r.status, ReplanStatus::CannotKeep);
  // B2 stands in a room that nobody can clean any more: that room is lost even alone.
  const std::string parked = s.places[st.place[1]].name;
  bool found = false;
  for (const LostRoom& lost : r.rooms)
    if (lost.room == parked) {
      found = true;
      EXPECT_TRUE(lost.alone);
      EXPECT_GE(lost.step, 10u);
    }
  EXPECT_TRUE(found) << parked;
}

TEST(Replan, StateAlreadyAtTheThresholdIsLostNow) {
  const Scenario s = test::example("school-two-robots");
  const Schedule plan = school_schedule(s);
  ReplanState st = state_reached(s, plan, 5);
  st.contamination[2] = s.rooms[2].threshold;
  logic::EngineOptions eo;
  const ReplanResult r = replan(s, plan, st, ReplanOptions{}, eo);
  ASSERT_EQ(r.status, ReplanStatus::CannotKeep);
  ASSERT_EQ(r.rooms.size(), 1u);
  EXPECT_EQ(r.rooms[0].room, s.rooms[2].name);
  EXPECT_EQ(r.rooms[0].step, 5u);
  ReplanOptions all;
  all.down = {0, 1};
  EXPECT_THROW(replan(s, plan, state_reached(s, plan, 5), all, eo), Error);
}

}  // namespace
}  // namespace recur::scenario
