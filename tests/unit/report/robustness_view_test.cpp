// The report reads back what `recur robustness --out` writes (robustness.json): every number
// the pictures draw survives the round trip, and a malformed document is an input error.
#include "recur/report/robustness_view.h"

#include <gtest/gtest.h>

#include <fstream>

#include "recur/base/error.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/yaml_reader.h"
#include "support/recur_test.h"

namespace recur::report {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RobustnessView, ReadsBackWhatRobustnessWrites) {
  const std::string yaml = test::source_path("tests/cli/cases/robustness_school.yaml");
  const std::string csv = test::source_path("tests/cli/cases/robustness_school.csv");
  auto r = scenario::read_scenario(SourceFile{yaml, slurp(yaml)});
  ASSERT_TRUE(r.scenario.has_value());
  const scenario::Scenario& s = *r.scenario;
  auto sc = scenario::read_schedule_csv(s, SourceFile{csv, slurp(csv)});
  ASSERT_TRUE(sc.schedule.has_value());
  scenario::RobustnessOptions o;
  o.method = "monte-carlo";
  o.samples = 500;
  const scenario::RobustnessResult want = scenario::analyse_robustness(s, *sc.schedule, o);
  const RobustnessView v = read_robustness("robustness.json", scenario::robustness_json(s, want));
  EXPECT_EQ(v.scenario, s.name);
  const scenario::RobustnessResult& got = v.result;
  EXPECT_EQ(got.method, "monte-carlo");
  EXPECT_EQ(got.samples, 500u);
  ASSERT_EQ(got.requirements.size(), want.requirements.size());
  for (size_t i = 0; i < want.requirements.size(); ++i) {
    EXPECT_EQ(got.requirements[i].id, want.requirements[i].id);
    EXPECT_DOUBLE_EQ(got.requirements[i].first_period.upper,
                     want.requirements[i].first_period.upper);
  }
  ASSERT_EQ(got.rooms.size(), s.rooms.size());
  for (size_t i = 0; i < want.rooms.size(); ++i) {
    EXPECT_EQ(got.rooms[i].least_slack_first, want.rooms[i].least_slack_first);
    EXPECT_DOUBLE_EQ(got.rooms[i].expected_slack_first.lower,
                     want.rooms[i].expected_slack_first.lower);
    ASSERT_EQ(got.rooms[i].fan.size(), s.period() + 1u);
    for (size_t t = 0; t < want.rooms[i].fan.size(); ++t)
      for (size_t c = 0; c < 6; ++c)
        EXPECT_DOUBLE_EQ(got.rooms[i].fan[t][c], want.rooms[i].fan[t][c]);
  }
}

TEST(RobustnessView, MalformedIsAnInputError) {
  auto kind = [](const std::string& text) {
    try {
      read_robustness("r.json", text);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("r.json: error:"), std::string::npos) << e.what();
      return e.kind();
    }
    return ErrorKind::Internal;
  };
  EXPECT_EQ(kind("not json"), ErrorKind::Input);
  EXPECT_EQ(kind("{\"scenario\": \"x\"}"), ErrorKind::Input);
  EXPECT_EQ(kind("{\"scenario\": \"x\", \"method\": \"guess\", \"periods\": 1}"), ErrorKind::Input);
}

}  // namespace
}  // namespace recur::report
