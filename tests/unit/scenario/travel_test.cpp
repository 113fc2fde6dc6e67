// Travel time on doors (issue 15 item 2): [A, B, N] and [A, B, {length: L}] become chains of
// transit places; the tests pin the expansion, the renumbering and the messages.
#include "recur/scenario/travel.h"

#include <gtest/gtest.h>

#include "recur/scenario/explain_values.h"
#include "recur/scenario/exports.h"
#include "recur/scenario/simulate.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

using test::errors_of;
using test::from_text;

// Two chargers so that the second one's place id moves when transit places are added.
std::string building(const std::string& doors, const std::string& robot_extra = "",
                     const std::string& time_extra = "") {
  return "format: 1\n"
         "time: {step: 1m, period: 24" +
         time_extra +
         "}\n"
         "building:\n"
         "  chargers: [C1, C2]\n"
         "  rooms:\n"
         "    R1: {rate: 1, threshold: 12}\n"
         "    Hall: {rate: 0, threshold: 1}\n"
         "  doors:\n" +
         doors +
         "robots:\n"
         "  B1: {start: C1, capacity: 8, charge: 2" +
         robot_extra +
         "}\n"
         "  B2: {start: C2, capacity: 8, charge: 2}\n";
}

TEST(Travel, StepsOfALength) {
  EXPECT_EQ(travel_steps(12.5, 0.5, 1), 1u);  // 25 s in a 60 s step
  EXPECT_EQ(travel_steps(60, 1, 1), 1u);      // exactly one step
  EXPECT_EQ(travel_steps(60.5, 1, 1), 2u);
  EXPECT_EQ(travel_steps(0.3 * 600, 0.3, 10), 1u);  // 0.3*600/0.3 is 600 within rounding
  EXPECT_EQ(travel_steps(180, 1, 1), 3u);
}

TEST(Travel, StepsGivenBecomeAChain) {
  const Scenario s = from_text(building("    - [C1, R1, 3]\n    - [R1, Hall]\n    - [Hall, C2]\n"));
  // Places: C1, R1, Hall, C1~R1.1, C1~R1.2, C2.
  ASSERT_EQ(s.places.size(), 6u);
  EXPECT_EQ(s.places[3].name, "C1~R1.1");
  EXPECT_EQ(s.places[4].name, "C1~R1.2");
  EXPECT_EQ(s.places[5].name, "C2");
  EXPECT_TRUE(s.is_transit(3));
  EXPECT_FALSE(s.is_transit(1));
  EXPECT_FALSE(s.is_transit(5));
  EXPECT_EQ(s.robots[1].start, 5u);  // renumbered with C2
  EXPECT_TRUE(s.adjacent(0, 3));
  EXPECT_TRUE(s.adjacent(3, 4));
  EXPECT_TRUE(s.adjacent(4, 1));
  EXPECT_FALSE(s.adjacent(0, 1));
  EXPECT_TRUE(s.adjacent(2, 5));
  const Room& t = s.rooms[s.places[3].index];
  EXPECT_EQ(t.rate, 0);
  EXPECT_EQ(t.pr, 0);
  ASSERT_EQ(s.travels.size(), 1u);
  EXPECT_EQ(s.travels[0].steps, 3u);
  EXPECT_EQ(s.travels[0].transit, (std::vector<PlaceId>{3, 4}));
  // A room of rate 0 is accepted (a corridor that never gets dirty).
  EXPECT_EQ(s.rooms[1].rate, 0);
}

TEST(Travel, OneStepIsAnOrdinaryDoor) {
  const Scenario a = from_text(building("    - [C1, R1, 1]\n    - [R1, Hall]\n    - [Hall, C2]\n"));
  const Scenario b = from_text(building("    - [C1, R1]\n    - [R1, Hall]\n    - [Hall, C2]\n"));
  EXPECT_EQ(a.places.size(), b.places.size());
  EXPECT_EQ(a.doors.size(), b.doors.size());
  EXPECT_TRUE(a.adjacent(0, 1));
}

TEST(Travel, LengthUsesTheSlowestRobot) {
  // B1 at 1 m/s, B2 at time.speed 0.5 m/s: 100 m take 200 s = 4 steps of 1 min (ceil 3.33).
  const std::string text =
      building("    - [C1, R1]\n    - [R1, Hall, {length: 100}]\n    - [Hall, C2]\n", ", speed: 1",
               ", speed: 0.5");
  const Scenario s = from_text(text);
  ASSERT_EQ(s.travels.size(), 1u);
  EXPECT_EQ(s.travels[0].steps, 4u);
  EXPECT_EQ(s.travels[0].basis, "100 m at 0.5 m/s (time.speed, the slowest) in steps of 1 min");
  EXPECT_EQ(s.places[3].name, "R1~Hall.1");
  EXPECT_EQ(s.places[5].name, "R1~Hall.3");
  const std::string ex = explain_values({"s.yaml", text}, s);
  EXPECT_NE(ex.find("door R1-Hall = 4 steps (through R1~Hall.1, R1~Hall.2, R1~Hall.3)"),
            std::string::npos)
      << ex;
  EXPECT_NE(ex.find("s.yaml:10 (100 m at 0.5 m/s"), std::string::npos) << ex;
  EXPECT_NE(ex.find("building.doors = 3 doors"), std::string::npos) << ex;
  EXPECT_EQ(ex.find("building.rooms.R1~Hall"), std::string::npos) << ex;
}

TEST(Travel, RobotInTransitMovesAndDischarges) {
  const Scenario s = from_text(building("    - [C1, R1, 2]\n    - [R1, Hall]\n    - [Hall, C2]\n"));
  // C1=0, R1=1, Hall=2, C1~R1.1=3, C2=4. B1 goes to R1 through the transit place and back.
  Schedule sch;
  const std::vector<PlaceId> b1 = {0, 3, 1, 3, 0};
  for (PlaceId p : b1) sch.place.push_back({p, 4});
  Scenario s5 = s;
  s5.time.period = 4;
  const SimulationResult sim = simulate(s5, sch);
  EXPECT_TRUE(sim.legal);
  EXPECT_EQ(sim.trace.charge[1][0], sim.trace.charge[0][0] - 1);  // discharges in transit
  // Skipping the transit place is not a legal move.
  Schedule jump = sch;
  jump.place[1][0] = 1;
  EXPECT_FALSE(simulate(s5, jump).legal);
  const std::string csv = clock_csv(s5, sch);
  EXPECT_NE(csv.find("B1,1,00:01,1,00:02,C1~R1.1,move,1,1"), std::string::npos) << csv;
  EXPECT_NE(csv.find("B1,1,00:02,1,00:03,R1,visit,2,2"), std::string::npos) << csv;
  const std::string wp = waypoints_json(s5, sch);
  EXPECT_EQ(wp.find("C1~R1"), std::string::npos) << wp;
  const std::string ics = icalendar(s5, sch, {2026, 1, 5});
  EXPECT_EQ(ics.find("C1~R1"), std::string::npos);
  EXPECT_NE(ics.find("B1 visits R1"), std::string::npos);
}

TEST(Travel, Errors) {
  EXPECT_EQ(errors_of(building("    - [C1, R1, 0]\n    - [R1, Hall]\n    - [Hall, C2]\n")),
            "s.yaml:9:16: error: a door's travel time must lie in [1, 1000] steps, not 0\n"
            "    - [C1, R1, 0]\n               ^\n");
  EXPECT_EQ(
      errors_of(building("    - [C1, R1, {length: 5}]\n    - [R1, Hall]\n    - [Hall, C2]\n")),
      "s.yaml:9:7: error: door \"C1\"-\"R1\" has a length, but robot \"B1\" has no speed: "
      "give robots.B1.speed or time.speed (m/s)\n"
      "    - [C1, R1, {length: 5}]\n      ^\n");
  EXPECT_EQ(errors_of(building("    - [C1, R1, {len: 5}]\n    - [R1, Hall]\n    - [Hall, C2]\n")),
            "s.yaml:9:17: error: unknown key \"len\" in a door\n"
            "    - [C1, R1, {len: 5}]\n                ^\n"
            "s.yaml:9:16: error: a door's travel map needs a \"length\" in metres, as "
            "{length: 12.5}\n"
            "    - [C1, R1, {len: 5}]\n               ^\n");
  EXPECT_EQ(errors_of(building("    - [C1, R1, {length: -2}]\n    - [R1, Hall]\n    - [Hall, C2]\n",
                               "", ", speed: 1")),
            "s.yaml:9:25: error: a door's \"length\" (metres) must be positive, not -2\n"
            "    - [C1, R1, {length: -2}]\n                        ^\n");
  // A long door at slow speed would need more than 1000 transit places.
  EXPECT_NE(
      errors_of(building("    - [C1, R1, {length: 1e6}]\n    - [R1, Hall]\n    - [Hall, C2]\n", "",
                         ", speed: 1"))
          .find("would take 16667 steps (at most 1000): use longer steps"),
      std::string::npos);
}

TEST(Travel, TransitNameTaken) {
  std::string text = building("    - [C1, R1, 2]\n    - [R1, Hall]\n    - [Hall, C2]\n");
  text.replace(text.find("    Hall:"), 0, "    C1~R1.1: {threshold: 3}\n");
  text.replace(text.find("    - [Hall, C2]\n"), 0, "    - [C1~R1.1, Hall]\n");
  EXPECT_EQ(errors_of(text),
            "s.yaml:10:7: error: this door's transit place \"C1~R1.1\" has the name of a place "
            "defined at line 7\n"
            "    - [C1, R1, 2]\n      ^\n");
}

}  // namespace
}  // namespace recur::scenario
