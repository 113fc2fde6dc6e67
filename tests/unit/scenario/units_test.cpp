// Units (issue 15 item 2): decimals and rates per hour scaled exactly to the models'
// integers, use windows across midnight and off the step grid.
#include "recur/scenario/units.h"

#include <gtest/gtest.h>

#include "recur/scenario/explain_values.h"
#include "recur/scenario/yaml_reader.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

using test::errors_of;
using test::from_text;

std::string scenario(const std::string& step, const std::string& rooms, const std::string& robots,
                     const std::string& timetable = "") {
  return "format: 1\n"
         "time: {step: " +
         step +
         ", period: 24}\n"
         "building:\n"
         "  chargers: [C1, C2]\n"
         "  rooms:\n" +
         rooms +
         "  doors: [[C1, R1], [R1, C2]]\n"
         "robots:\n" +
         robots + timetable;
}

const std::string kRoom = "    R1: {rate: 1, threshold: 12}\n";
const std::string kRobots =
    "  B1: {start: C1, capacity: 8, charge: 2}\n  B2: {start: C2, capacity: 8, charge: 2}\n";

TEST(Units, ParseQuantity) {
  auto q = parse_quantity("0.25/h", true);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->per_hour);
  EXPECT_EQ(q->value.num, 1);
  EXPECT_EQ(q->value.den, 4);
  q = parse_quantity("3/step", true);
  ASSERT_TRUE(q);
  EXPECT_FALSE(q->per_hour);
  EXPECT_EQ(q->value.num, 3);
  EXPECT_FALSE(parse_quantity("3/h", false));
  EXPECT_FALSE(parse_quantity("-1", true));
  EXPECT_FALSE(parse_quantity("1e3", true));
  EXPECT_FALSE(parse_quantity(".", true));
  EXPECT_FALSE(parse_quantity("1.", true));
  EXPECT_FALSE(parse_quantity("0.0000000001", true));  // more than 9 decimals
  EXPECT_FALSE(parse_quantity("2000000000", true));
  const auto f = per_step(*parse_quantity("0.5/h", true), 30);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->num, 1);
  EXPECT_EQ(f->den, 4);
  EXPECT_EQ(fraction_text({1, 4}), "0.25");
  EXPECT_EQ(fraction_text({1, 3}), "1/3");
  EXPECT_EQ(fraction_text({7, 1}), "7");
  EXPECT_EQ(fraction_text({21, 20}), "1.05");
}

TEST(Units, BareNumbersKeepTheirMeaning) {
  const Scenario s = from_text(scenario("30m", kRoom, kRobots));
  EXPECT_EQ(s.rooms[0].rate, 1);
  EXPECT_EQ(s.rooms[0].threshold, 12);
  EXPECT_EQ(s.rooms[0].unit, 1);
  EXPECT_EQ(s.battery_unit, 1);
  EXPECT_EQ(s.robots[0].charge, 2);
}

TEST(Units, RatePerHourScalesTheRoom) {
  // 0.5/h in 30 min steps is 0.25 per step: contamination in quarters, threshold 12 -> 48.
  const Scenario s =
      from_text(scenario("30m", "    R1: {rate: 0.5/h, threshold: 12, omega: 2}\n", kRobots));
  EXPECT_EQ(s.rooms[0].unit, 4);
  EXPECT_EQ(s.rooms[0].rate, 1);
  EXPECT_EQ(s.rooms[0].threshold, 48);
  EXPECT_EQ(s.rooms[0].omega, 8);
  EXPECT_DOUBLE_EQ(s.rooms[0].pr, 1.0 / 48);  // rate/threshold, unchanged by the unit
  // The same rate in 1 h steps, and per step.
  EXPECT_EQ(
      from_text(scenario("1h", "    R1: {rate: 2/h, threshold: 12}\n", kRobots)).rooms[0].rate, 2);
  const Scenario d = from_text(scenario("1h", "    R1: {rate: 1.5, threshold: 12.5}\n", kRobots));
  EXPECT_EQ(d.rooms[0].unit, 2);
  EXPECT_EQ(d.rooms[0].rate, 3);
  EXPECT_EQ(d.rooms[0].threshold, 25);
}

TEST(Units, BatteriesShareOneUnit) {
  // B1 charges 3/h in 30 min steps (1.5 per step): every robot's values are doubled.
  const std::string text =
      scenario("30m", kRoom,
               "  B1: {start: C1, capacity: 8, charge: 3/h, discharge: 2/h, omega: 4}\n"
               "  B2: {start: C2, capacity: 6.5, charge: 2}\n");
  const Scenario s = from_text(text);
  EXPECT_EQ(s.battery_unit, 2);
  EXPECT_EQ(s.robots[0].capacity, 16);
  EXPECT_EQ(s.robots[0].charge, 3);
  EXPECT_EQ(s.robots[0].discharge, 2);
  EXPECT_EQ(s.robots[0].omega, 8);
  EXPECT_EQ(s.robots[1].capacity, 13);
  EXPECT_EQ(s.robots[1].charge, 4);
  EXPECT_EQ(s.robots[1].discharge, 2);
  const std::string ex = explain_values({"s.yaml", text}, s);
  EXPECT_NE(ex.find("robots.B1.charge = 3 per step (in 1/2 units: 1.5 per step)"),
            std::string::npos)
      << ex;
  EXPECT_NE(ex.find("robots.B2.capacity = 13 (in 1/2 units: 6.5)"), std::string::npos) << ex;
}

TEST(Units, Errors) {
  EXPECT_EQ(errors_of(scenario("1h", "    R1: {rate: 1/day, threshold: 12}\n", kRobots)),
            "s.yaml:6:16: error: \"rate\" of room \"R1\" must be a number per step, as 2 or 0.5, "
            "or per hour, as 0.5/h, not \"1/day\"\n"
            "    R1: {rate: 1/day, threshold: 12}\n               ^\n");
  EXPECT_EQ(errors_of(scenario("1h", "    R1: {rate: 1, threshold: 12/h}\n", kRobots)),
            "s.yaml:6:30: error: \"threshold\" of room \"R1\" must be a number, as 8 or 2.5, not "
            "\"12/h\"\n"
            "    R1: {rate: 1, threshold: 12/h}\n                             ^\n");
  // 0.000000001 per step against a threshold of 10^9 needs a unit of 10^9: too large.
  EXPECT_EQ(
      errors_of(scenario("1h", "    R1: {rate: 0.000000001, threshold: 1000000000}\n", kRobots)),
      "s.yaml:6:16: error: room \"R1\": rate 0.000000001 per step and threshold 1000000000 "
      "have no common unit that keeps both within 1000000000 (the models use PRISM's "
      "32-bit integers)\n"
      "    R1: {rate: 0.000000001, threshold: 1000000000}\n               ^\n");
  EXPECT_EQ(errors_of(scenario("1h", "    R1: {rate: 0.5, threshold: 1.5, omega: 2}\n", kRobots)),
            "s.yaml:6:44: error: \"omega\" of room \"R1\" must lie in [0, 1] (below the "
            "threshold), not 2\n"
            "    R1: {rate: 0.5, threshold: 1.5, omega: 2}\n" +
                std::string(43, ' ') + "^\n");
}

TEST(Windows, AcrossMidnightInADay) {
  const Scenario s =
      from_text(scenario("1h", kRoom, kRobots, "timetable:\n  R1: [\"22:00-06:00\"]\n"));
  EXPECT_EQ(s.rooms[0].blocked_steps, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 22, 23}));
  // A window across the end of a period that is not a whole number of days is refused.
  std::string half = scenario("1h", kRoom, kRobots, "timetable:\n  R1: [\"10:00-14:00\"]\n");
  half.replace(half.find("period: 24"), 10, "period: 12");
  EXPECT_EQ(errors_of(half),
            "s.yaml:12:8: error: window \"10:00-14:00\" lies outside the period 00:00-12:00 (12 "
            "steps of 60 min): a window may cross the period's end only when the period is a "
            "whole number of days\n"
            "  R1: [\"10:00-14:00\"]\n       ^\n");
  // Overlaps count across the period's end.
  EXPECT_NE(errors_of(scenario("1h", kRoom, kRobots,
                               "timetable:\n  R1: [\"22:00-06:00\", \"05:00-07:00\"]\n"))
                .find("overlaps window \"22:00-06:00\""),
            std::string::npos);
}

TEST(Windows, OffTheGridWarns) {
  const std::string text = scenario("1h", kRoom, kRobots, "timetable:\n  R1: [\"12:00-13:30\"]\n");
  auto r = read_scenario({"s.yaml", text});
  ASSERT_TRUE(r.scenario);
  EXPECT_EQ(r.scenario->rooms[0].blocked_steps, (std::vector<uint32_t>{12, 13}));
  EXPECT_EQ(r.diagnostics.render_all({"s.yaml", text}),
            "s.yaml:12:8: warning: window \"12:00-13:30\" is not on the grid of 60 min steps from "
            "00:00: it blocks every step it overlaps, 12:00-14:00\n"
            "  R1: [\"12:00-13:30\"]\n       ^\n");
}

// A week of 2 h steps (84 steps) from Monday 06:00: weekday windows on each of their days.
std::string week(const std::string& timetable, const std::string& time_extra = ", start_day: mon") {
  std::string t = scenario("2h", kRoom, kRobots, "timetable:\n  R1: " + timetable + "\n");
  t.replace(t.find("period: 24"), 10, "period: 84, start: \"06:00\"" + time_extra);
  return t;
}

TEST(Weekdays, WindowsOnTheirDays) {
  const Scenario s = from_text(week("{mon-fri: [\"08:00-10:00\"], sun: [\"22:00-06:00\"]}"));
  // Monday 08:00 is step 1; each later weekday 12 steps on. Sunday 22:00 is step 6*12+8 = 80,
  // and its window runs to Monday 06:00, the period's end.
  EXPECT_EQ(s.rooms[0].blocked_steps, (std::vector<uint32_t>{1, 13, 25, 37, 49, 80, 81, 82, 83}));
  // Starting on Wednesday shifts Monday to day 5; Monday 04:00 lies before the start clock
  // time of day 0 only for the start day itself (wraps to the period's end).
  const Scenario w =
      from_text(week("{mon: [\"08:00-10:00\"], wed: [\"04:00-06:00\"]}", ", start_day: wed"));
  EXPECT_EQ(w.rooms[0].blocked_steps, (std::vector<uint32_t>{5 * 12 + 1, 83}));
  EXPECT_EQ(w.rooms[0].windows.front().text, "mon 08:00-10:00");
}

TEST(Weekdays, Errors) {
  EXPECT_EQ(errors_of(week("{mon-fri: [\"08:00-10:00\"]}", "")),
            "s.yaml:12:7: error: a timetable by weekday needs time.start_day, the weekday of step "
            "0 (as mon)\n"
            "  R1: {mon-fri: [\"08:00-10:00\"]}\n      ^\n");
  EXPECT_EQ(errors_of(scenario("1h", kRoom, kRobots, "timetable:\n  R1: {mon: [\"08:00-10:00\"]}\n")
                          .replace(0, 0, "")),
            "s.yaml:12:7: error: a timetable by weekday needs time.start_day, the weekday of step "
            "0 (as mon)\n"
            "  R1: {mon: [\"08:00-10:00\"]}\n      ^\n");
  std::string day = scenario("1h", kRoom, kRobots, "timetable:\n  R1: {mon: [\"08:00-10:00\"]}\n");
  day.replace(day.find("period: 24"), 10, "period: 24, start_day: mon");
  EXPECT_EQ(errors_of(day),
            "s.yaml:12:7: error: a timetable by weekday needs a period of whole weeks (168 steps "
            "of 60 min a week), not 24 steps\n"
            "  R1: {mon: [\"08:00-10:00\"]}\n      ^\n");
  EXPECT_EQ(errors_of(week("{monday: [\"08:00-10:00\"]}")),
            "s.yaml:12:8: error: unknown weekday \"monday\": expected mon, tue, wed, thu, fri, sat "
            "or sun, or a range as mon-fri\n"
            "  R1: {monday: [\"08:00-10:00\"]}\n       ^\n");
  EXPECT_NE(errors_of(week("{mon: [\"08:00-10:00\"]}", ", start_day: someday"))
                .find("unknown weekday \"someday\""),
            std::string::npos);
}

}  // namespace
}  // namespace recur::scenario
