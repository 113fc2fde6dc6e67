#include "recur/scenario/yaml_reader.h"

#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "recur/scenario/generate.h"

#include "test_util.h"

namespace recur::scenario {
namespace {

using test::errors_of;
using test::example;
using test::from_text;

// A valid scenario; tests replace one line to break it.
const std::string kBase =
    "format: 1\n"
    "time: {step: 1h, period: 24}\n"
    "building:\n"
    "  chargers: [C1, C2]\n"
    "  rooms:\n"
    "    R1: {rate: 1, threshold: 12}\n"
    "    R2: {rate: 1, threshold: 12}\n"
    "  doors:\n"
    "    - [C1, R1]\n"
    "    - [R1, R2]\n"
    "    - [R2, C2]\n"
    "robots:\n"
    "  B1: {start: C1, capacity: 8, charge: 2}\n"
    "timetable:\n"
    "  R1: [\"08:00-10:00\"]\n";

std::string with(const std::string& from, const std::string& to, std::string s = kBase) {
  size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  s.replace(p, from.size(), to);
  return s;
}

TEST(YamlReader, BaseIsValid) { EXPECT_EQ(errors_of(kBase), ""); }

TEST(YamlReader, Defaults) {
  Scenario s = from_text(kBase);
  EXPECT_EQ(s.time.step_minutes, 60);
  EXPECT_EQ(s.time.start_minute, 0);
  EXPECT_EQ(s.robots[0].discharge, 1);
  EXPECT_FALSE(s.robots[0].omega);
  EXPECT_FALSE(s.rooms[0].omega);
  EXPECT_DOUBLE_EQ(s.rooms[0].pr, 1.0 / 12);
  EXPECT_DOUBLE_EQ(s.synthesis.a_lot, 1e7);
  EXPECT_DOUBLE_EQ(s.synthesis.a_bit, 316);
  EXPECT_EQ(s.synthesis.grid, 2u);
  EXPECT_EQ(s.rooms[0].blocked_steps, (std::vector<uint32_t>{8, 9}));
  // Place order: first charger, rooms, other chargers.
  EXPECT_EQ(s.places[0].name, "C1");
  EXPECT_EQ(s.places[1].name, "R1");
  EXPECT_EQ(s.places[3].name, "C2");
  EXPECT_FALSE(scenario_defaults().empty());
}

TEST(YamlReader, Examples) {
  for (const char* e : {"reduced", "school-one-robot", "school-two-robots", "eleven-rooms"})
    EXPECT_NO_THROW(example(e)) << e;
}

TEST(YamlReader, HalfHourWindowCoversTheStepItStartsIn) {
  Scenario s = from_text(with("R1: [\"08:00-10:00\"]", "R1: [\"11:30-12:00\"]"));
  EXPECT_EQ(s.rooms[0].blocked_steps, std::vector<uint32_t>{11});
}

TEST(YamlReader, PeriodFromTheEvening) {
  Scenario s = from_text(with("time: {step: 1h, period: 24}", "time: {step: 1h, period: 24, start: \"18:00\"}")
                             .replace(0, 0, "") );
  EXPECT_EQ(s.rooms[0].blocked_steps, (std::vector<uint32_t>{14, 15}));  // 08:00 next day
}

// Issue 12 item 5: only M (the grid method, recur model, recur sweep) needs the rooms' pr to
// be a distribution; the reader accepts more, and the generator says who needs it, where.
TEST(YamlReader, PrAboveOneIsTheGridMethodsBusiness) {
  const std::string text =
      with("R1: {rate: 1, threshold: 12}\n    R2: {rate: 1, threshold: 12}",
           "R1: {rate: 1, threshold: 12, pr: 0.6}\n    R2: {rate: 1, threshold: 12, pr: 0.5}");
  EXPECT_EQ(errors_of(text), "");
  const Scenario s = from_text(text);
  const auto d = pr_distribution_error(s, "the grid method");
  ASSERT_TRUE(d);
  EXPECT_EQ(render(SourceFile{"s.yaml", text}, *d),
            "s.yaml:5:3: error: the rooms' pr add up to 1.1, more than 1; the grid method needs "
            "them to be a distribution (M sets at most one flag per step): give the rooms pr "
            "values that add up to at most 1, or use the exact method, which does not use pr\n"
            "  rooms:\n  ^\n");
  EXPECT_THROW(generate_m(s), Error);
  // Defaults (rate/threshold) that add up to more than 1: 13 rooms at threshold 12.
  std::string rooms, doors;
  for (int i = 3; i <= 13; ++i) {
    rooms += "\n    R" + std::to_string(i) + ": {rate: 1, threshold: 12}";
    doors += "    - [R" + std::to_string(i - 1) + ", R" + std::to_string(i) + "]\n";
  }
  const std::string many = with("    - [R2, C2]\n", "    - [R2, C2]\n" + doors,
                                with("R2: {rate: 1, threshold: 12}", "R2: {rate: 1, threshold: 12}" + rooms));
  EXPECT_EQ(errors_of(many), "");
  const auto d2 = pr_distribution_error(from_text(many), "recur model");
  ASSERT_TRUE(d2);
  EXPECT_NE(d2->message.find("(a room without pr has rate/threshold)"), std::string::npos);
}

// pr values that add up to exactly 1 in decimal are a distribution, though their doubles add
// up to 1 + 1.1e-16; M clamps the remainder, which PRISM would evaluate to -1.1e-16.
TEST(YamlReader, PrAddingUpToExactlyOne) {
  EXPECT_FALSE(pr_sum_exceeds_one({0.01, 0.2, 0.68, 0.11}));
  EXPECT_FALSE(pr_sum_exceeds_one({0.25, 0.25, 0.25, 0.25}));
  EXPECT_FALSE(pr_sum_exceeds_one(std::vector<double>(3, 1.0 / 3)));
  EXPECT_TRUE(pr_sum_exceeds_one(std::vector<double>(4, 0.25000000000001)));
  EXPECT_TRUE(pr_sum_exceeds_one({0.6, 0.5}));
  const std::string text =
      with("R1: {rate: 1, threshold: 12}\n    R2: {rate: 1, threshold: 12}",
           "R1: {rate: 1, threshold: 12, pr: 0.01}\n    R2: {rate: 1, threshold: 12, pr: 0.2}\n"
           "    R3: {rate: 1, threshold: 12, pr: 0.68}\n    R4: {rate: 1, threshold: 12, pr: 0.11}");
  const std::string m = generate_m(from_text(with("    - [R2, C2]\n", "    - [R2, C2]\n    - [R2, R3]\n    - [R3, R4]\n", text))).prism;
  EXPECT_NE(m.find("max(0, 1-(pr1+pr2+pr3+pr4)): true"), std::string::npos);
  EXPECT_NE(m.find(" -> (1-(pr2+pr3+pr4)): "), std::string::npos);  // the paper's text elsewhere
}

TEST(YamlReader, NestedTooDeeply) {
  // yaml-cpp stops at a depth of a few hundred with the message "bad file".
  std::string e =
      errors_of(with("format: 1", "format: " + std::string(600, '[') + std::string(600, ']')));
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "s.yaml:1:1209: error: YAML syntax: lists and maps nested too deeply");
}

struct Case {
  const char* name;
  std::string yaml;
  std::string message;  // the full rendered diagnostic
};

class BadScenario : public testing::TestWithParam<Case> {};

TEST_P(BadScenario, ExactMessage) { EXPECT_EQ(errors_of(GetParam().yaml), GetParam().message); }

std::vector<Case> bad_cases() {
  return {
      {"missing_format", kBase.substr(10),
       "s.yaml:1:1: error: missing \"format: 1\" (the version of the scenario format)\n"
       "time: {step: 1h, period: 24}\n^\n"},
      {"wrong_format", with("format: 1", "format: 2"),
       "s.yaml:1:9: error: unsupported format \"2\": this recur reads format 1\nformat: 2\n        "
       "^\n"},
      {"unknown_key", with("threshold: 12}\n    R2", "treshold: 12}\n    R2"),
       "s.yaml:6:19: error: unknown key \"treshold\" in room \"R1\" (did you mean \"threshold\"?)\n"
       "    R1: {rate: 1, treshold: 12}\n                  ^\n"
       "s.yaml:6:5: error: room \"R1\" needs a \"threshold\"\n"
       "    R1: {rate: 1, treshold: 12}\n    ^\n"},
      {"unknown_top_key", with("timetable:", "timetabel:"),
       "s.yaml:14:1: error: unknown key \"timetabel\" in the scenario (did you mean "
       "\"timetable\"?)\n"
       "timetabel:\n^\n"},
      {"wrong_type", with("capacity: 8", "capacity: big"),
       "s.yaml:13:29: error: \"capacity\" of robot \"B1\" must be an integer, not \"big\"\n"
       "  B1: {start: C1, capacity: big, charge: 2}\n                            ^\n"},
      {"unknown_place", with("[R1, R2]", "[R1, R3]"),
       "s.yaml:10:12: error: door to nowhere: unknown place \"R3\" (did you mean \"R1\"?)\n"
       "    - [R1, R3]\n           ^\n"},
      {"door_one_end", with("[R1, R2]", "[R1]"),
       "s.yaml:10:7: error: a door must name the two places it joins, as [R1, R2]\n"
       "    - [R1]\n      ^\n"},
      {"unreachable", with("    - [R1, R2]\n    - [R2, C2]\n", ""),
       "s.yaml:7:5: error: room \"R2\" cannot be reached from any charger\n"
       "    R2: {rate: 1, threshold: 12}\n    ^\n"},
      {"duplicate_room", with("R2: {rate", "R1: {rate"),
       "s.yaml:7:5: error: duplicate name \"R1\" (first defined at line 6)\n"
       "    R1: {rate: 1, threshold: 12}\n    ^\n"
       "s.yaml:10:12: error: door to nowhere: unknown place \"R2\" (did you mean \"R1\"?)\n"
       "    - [R1, R2]\n           ^\n"
       "s.yaml:11:8: error: door to nowhere: unknown place \"R2\" (did you mean \"R1\"?)\n"
       "    - [R2, C2]\n       ^\n"},
      {"room_named_like_charger", with("R2: {rate", "C1: {rate"),
       "s.yaml:7:5: error: duplicate name \"C1\" (first defined at line 4)\n"
       "    C1: {rate: 1, threshold: 12}\n    ^\n"
       "s.yaml:10:12: error: door to nowhere: unknown place \"R2\" (did you mean \"R1\"?)\n"
       "    - [R1, R2]\n           ^\n"
       "s.yaml:11:8: error: door to nowhere: unknown place \"R2\" (did you mean \"R1\"?)\n"
       "    - [R2, C2]\n       ^\n"},
      {"unknown_charger", with("start: C1", "start: C3"),
       "s.yaml:13:15: error: unknown charger \"C3\" (did you mean \"C1\"?)\n"
       "  B1: {start: C3, capacity: 8, charge: 2}\n              ^\n"},
      {"start_in_room", with("start: C1", "start: R1"),
       "s.yaml:13:15: error: robot \"B1\" must start on a charger, and \"R1\" is a room\n"
       "  B1: {start: R1, capacity: 8, charge: 2}\n              ^\n"},
      {"two_on_one_charger",
       with("charge: 2}\n", "charge: 2}\n  B2: {start: C1, capacity: 8, charge: 2}\n"),
       "s.yaml:14:15: error: robots \"B1\" and \"B2\" both start on charger \"C1\"\n"
       "  B2: {start: C1, capacity: 8, charge: 2}\n              ^\n"},
      {"more_robots_than_chargers",
       with("charge: 2}\n",
            "charge: 2}\n  B2: {start: C2, capacity: 8, charge: 2}\n"
            "  B3: {start: C2, capacity: 8, charge: 2}\n"),
       "s.yaml:12:1: error: 3 robots but only 2 chargers: every robot needs a charger of its own\n"
       "robots:\n^\n"
       "s.yaml:15:15: error: robots \"B2\" and \"B3\" both start on charger \"C2\"\n"
       "  B3: {start: C2, capacity: 8, charge: 2}\n              ^\n"},
      {"zero_capacity", with("capacity: 8", "capacity: 0"),
       "s.yaml:13:29: error: \"capacity\" of robot \"B1\" must be positive, not 0\n"
       "  B1: {start: C1, capacity: 0, charge: 2}\n                            ^\n"},
      {"negative_rate", with("R1: {rate: 1", "R1: {rate: -1"),
       "s.yaml:6:16: error: \"rate\" of room \"R1\" must be positive, not -1\n"
       "    R1: {rate: -1, threshold: 12}\n               ^\n"},
      {"threshold_zero", with("R1: {rate: 1, threshold: 12}", "R1: {rate: 1, threshold: 0}"),
       "s.yaml:6:30: error: \"threshold\" of room \"R1\" must be at least 1, not 0\n"
       "    R1: {rate: 1, threshold: 0}\n                             ^\n"},
      {"pr_outside", with("R1: {rate: 1, threshold: 12}", "R1: {rate: 1, threshold: 12, pr: 1.5}"),
       "s.yaml:6:38: error: \"pr\" of room \"R1\" must lie in [0, 1], not 1.5\n"
       "    R1: {rate: 1, threshold: 12, pr: 1.5}\n                                     ^\n"},
      {"window_outside", with("time: {step: 1h, period: 24}", "time: {step: 1h, period: 8}"),
       "s.yaml:15:8: error: window \"08:00-10:00\" lies outside the period 00:00-08:00 (8 steps of "
       "60 min)\n  R1: [\"08:00-10:00\"]\n       ^\n"},
      {"window_overlap", with("[\"08:00-10:00\"]", "[\"08:00-10:00\", \"09:00-11:00\"]"),
       "s.yaml:15:23: error: window \"09:00-11:00\" overlaps window \"08:00-10:00\" of room "
       "\"R1\"\n  R1: [\"08:00-10:00\", \"09:00-11:00\"]\n                      ^\n"},
      {"window_malformed", with("[\"08:00-10:00\"]", "[\"8-10\"]"),
       "s.yaml:15:8: error: malformed window \"8-10\": expected \"HH:MM-HH:MM\", as "
       "\"08:00-10:00\"\n"
       "  R1: [\"8-10\"]\n       ^\n"},
      {"timetable_unknown_room", with("  R1: [\"08", "  R9: [\"08"),
       "s.yaml:15:3: error: unknown room \"R9\" (did you mean \"R1\"?)\n  R9: [\"08:00-10:00\"]\n  "
       "^\n"},
      {"period_one", with("period: 24", "period: 1"),
       "s.yaml:2:26: error: the period T must be at least 2 steps, not 1\n"
       "time: {step: 1h, period: 1}\n                         ^\n"},
      {"bad_duration", with("step: 1h", "step: 1x"),
       "s.yaml:2:14: error: malformed duration \"1x\": expected Nm or Nh, as 30m or 1h\n"
       "time: {step: 1x, period: 24}\n             ^\n"},
      {"bad_time", with("period: 24}", "period: 24, start: \"25:00\"}"),
       "s.yaml:2:37: error: malformed time \"25:00\": expected HH:MM, as \"06:30\"\n"
       "time: {step: 1h, period: 24, start: \"25:00\"}\n                                    ^\n"},
      {"yaml_syntax", with("[C1, C2]", "[C1, C2"),
       "s.yaml:5:8: error: YAML syntax: end of sequence flow not found\n  rooms:\n       ^\n"},
      // Found by tests/fuzz/scenario_fuzzer: values that M cannot hold (its text did not load),
      // and names that broke M's comments or the schedule CSV.
      {"capacity_too_large", with("capacity: 8", "capacity: 5000000000"),
       "s.yaml:13:29: error: \"capacity\" of robot \"B1\" must be at most 1000000000 (the models "
       "use PRISM's 32-bit integers), not 5000000000\n"
       "  B1: {start: C1, capacity: 5000000000, charge: 2}\n                            ^\n"},
      {"room_name_with_comma",
       with("[R1, R2]", "[R1, \"R2,a\"]", with("    R2: {rate", "    \"R2,a\": {rate")),
       "s.yaml:7:5: error: a room name must not contain commas, line breaks or other control "
       "characters, nor begin or end with a space\n    \"R2,a\": {rate: 1, threshold: 12}\n    ^\n"
       "s.yaml:10:12: error: door to nowhere: unknown place \"R2,a\"\n"
       "    - [R1, \"R2,a\"]\n           ^\n"
       "s.yaml:11:8: error: door to nowhere: unknown place \"R2\" (did you mean \"R1\"?)\n"
       "    - [R2, C2]\n       ^\n"},
      {"name_with_line_break", with("format: 1\n", "format: 1\nname: \"a\\nb\"\n"),
       "s.yaml:2:7: error: the scenario's name must not contain commas, line breaks or other "
       "control characters, nor begin or end with a space\nname: \"a\\nb\"\n      ^\n"},
      // yaml-cpp marks an empty value at the next token (here the next line).
      {"empty_value", with("capacity: 8, charge: 2}", "charge: 2,\n       capacity: }"),
       "s.yaml:14:8: error: \"capacity\" of robot \"B1\" must be an integer, not nothing\n"
       "       capacity: }\n       ^\n"},
      {"second_document", kBase + "---\nformat: 1\n",
       "s.yaml:16:1: error: a scenario file holds one YAML document, and a second one starts "
       "here\n---\n^\n"},
      // With YAML::LoadAll this input made the reader loop forever.
      {"nul_byte", with("timetable:", std::string("# x\0\0\ntimetable:", 14)),
       "s.yaml:14:4: error: unexpected control character 0x00 (YAML allows tab, line feed and "
       "carriage return only)\n# x??\n   ^\n"},  // the quoted line shows control bytes as '?'
  };
}

INSTANTIATE_TEST_SUITE_P(All, BadScenario, testing::ValuesIn(bad_cases()),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name; });

}  // namespace
}  // namespace recur::scenario
