#include "recur/scenario/schedule.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace recur::scenario {
namespace {

Schedule home_all_day(const Scenario& s) {
  Schedule sc;
  std::vector<PlaceId> row;
  for (const auto& r : s.robots) row.push_back(r.start);
  sc.place.assign(s.period() + 1, row);
  return sc;
}

TEST(ScheduleCsv, RoundTrip) {
  Scenario s = test::example("school-two-robots");
  Schedule sc = home_all_day(s);
  sc.place[1][0] = *s.find_place("R1");
  std::string csv = write_schedule_csv(s, sc);
  EXPECT_EQ(csv.substr(0, 45), "step,robot,place\n0,B1,C1\n0,B2,C2\n1,B1,R1\n1,B2");
  auto r = read_schedule_csv(s, SourceFile{"s.csv", csv});
  ASSERT_TRUE(r.schedule) << r.diagnostics.render_all(SourceFile{"s.csv", csv});
  EXPECT_EQ(r.schedule->place, sc.place);
}

// Names a spreadsheet would take for formulas are neutralised in schedule.csv (a leading ')
// and read back as the names they are (recur/base/csv.h, issue 11).
TEST(ScheduleCsv, FormulaLikeNamesAreNeutralisedAndReadBack) {
  Scenario s = test::example("school-two-robots");
  const auto rename_place = [&](const std::string& from, const std::string& to) {
    const PlaceId p = *s.find_place(from);
    s.places[p].name = to;
    if (s.is_charger(p)) s.chargers[s.places[p].index].name = to;
    else s.rooms[s.places[p].index].name = to;
  };
  rename_place("C1", "@C1");
  rename_place("R1", "=1+1");
  rename_place("R2", "'R2");
  s.robots[0].name = "-B1";
  s.robots[1].name = "+B2";
  Schedule sc = home_all_day(s);
  sc.place[1][0] = *s.find_place("=1+1");
  sc.place[2][0] = *s.find_place("'R2");
  const std::string csv = write_schedule_csv(s, sc);
  EXPECT_EQ(csv.substr(0, 51), "step,robot,place\n0,'-B1,'@C1\n0,'+B2,C2\n1,'-B1,'=1+1");
  EXPECT_NE(csv.find("\n2,'-B1,''R2\n"), std::string::npos) << csv;
  // No cell starts with = + - @ (each row: step, robot, place).
  size_t pos = 0;
  while ((pos = csv.find(',', pos)) != std::string::npos) {
    ++pos;
    ASSERT_TRUE(pos >= csv.size() || std::string("=+-@").find(csv[pos]) == std::string::npos)
        << csv.substr(pos, 20);
  }
  auto r = read_schedule_csv(s, SourceFile{"s.csv", csv});
  ASSERT_TRUE(r.schedule) << r.diagnostics.render_all(SourceFile{"s.csv", csv});
  EXPECT_EQ(r.schedule->place, sc.place);
}

std::string errors(const Scenario& s, const std::string& csv) {
  SourceFile f{"s.csv", csv};
  return read_schedule_csv(s, f).diagnostics.render_all(f);
}

TEST(ScheduleCsv, Errors) {
  Scenario s = test::example("reduced");
  std::string good = write_schedule_csv(s, home_all_day(s));
  EXPECT_EQ(errors(s, good), "");
  EXPECT_EQ(errors(s, "step,robot,place\n0,B1,C1\n0,B1,C1\n"),
            "s.csv:3:1: error: duplicate row for step 0 and robot \"B1\" (first at line 2)\n"
            "0,B1,C1\n^\n");
  EXPECT_EQ(errors(s, "step,robot,place\n0,B2,C1\n"),
            "s.csv:2:3: error: unknown robot \"B2\" (did you mean \"B1\"?)\n0,B2,C1\n  ^\n");
  EXPECT_EQ(errors(s, "step,robot,place\n0,B1,R7\n"),
            "s.csv:2:6: error: unknown place \"R7\" (did you mean \"R1\"?)\n0,B1,R7\n     ^\n");
  EXPECT_EQ(errors(s, "step,robot,place\n25,B1,C1\n"),
            "s.csv:2:1: error: step 25 lies outside the period: steps run from 0 to T = 24\n"
            "25,B1,C1\n^\n");
  EXPECT_EQ(errors(s, "step,robot,place\nx,B1,C1\n"),
            "s.csv:2:1: error: malformed step \"x\": expected a whole number\nx,B1,C1\n^\n");
  EXPECT_EQ(errors(s, "robot,step,place\n"),
            "s.csv:1:1: error: a schedule starts with the header \"step,robot,place\"\n"
            "robot,step,place\n^\n");
  std::string missing = good;
  missing.erase(missing.find("5,B1,C1\n"), 8);
  std::string e = errors(s, missing);
  EXPECT_NE(e.find("error: missing row for step 5 and robot \"B1\""), std::string::npos) << e;
}

TEST(ScheduleTable, Figure4c) {
  Scenario s = test::example("school-two-robots");
  Schedule sc = home_all_day(s);
  sc.place[1][0] = *s.find_place("R1");
  std::string t = schedule_table(s, sc);
  EXPECT_EQ(t.substr(0, t.find('\n')),
            "t  | 0  1  2  3  4  5  6  7  8  9  10 11 12 13 14 15 16 17 18 19 20 21 22 23 24");
  EXPECT_NE(t.find("B1 | C1 R1 C1"), std::string::npos) << t;
  const std::string head = "[{\"step\": 0, \"robot\": \"B1\", \"place\": \"C1\"}, {";
  EXPECT_EQ(schedule_json(s, sc).substr(0, head.size()), head);
}

}  // namespace
}  // namespace recur::scenario
