// Open-RMF task requests from a schedule: one clean task per visit, one patrol per trip, start
// times from the scenario's clock.
#include "recur/formats/rmf_tasks.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "recur/base/error.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::formats {
namespace {

using nlohmann::json;

scenario::Scenario scenario_of(const std::string& yaml) {
  const SourceFile f{"s.yaml", yaml};
  scenario::ReadResult r = scenario::read_scenario(f);
  if (!r.scenario) throw Error::input(r.diagnostics.render_all(f));
  return *r.scenario;
}

const char* kScenario = R"(format: 1
name: tiny
time: {step: 30m, period: 6, start: "06:00"}
building:
  chargers: [C1]
  rooms:
    R1: {threshold: 10}
    R2: {threshold: 10}
  doors: [[C1, R1], [R1, R2]]
robots:
  B1: {start: C1, capacity: 8, charge: 2}
)";

// B1: C1, R1, R2, R2, R1, C1 at steps 0..5 and C1 at 6.
scenario::Schedule schedule_of(const scenario::Scenario& s) {
  auto id = [&](const std::string& n) {
    for (scenario::PlaceId p = 0; p < s.places.size(); ++p)
      if (s.places[p].name == n) return p;
    throw Error::internal("no place " + n);
  };
  scenario::Schedule sc;
  for (const char* n : {"C1", "R1", "R2", "R2", "R1", "C1", "C1"}) sc.place.push_back({id(n)});
  return sc;
}

TEST(RmfTasks, UnixMillisOfTheClock) {
  EXPECT_EQ(unix_millis({1970, 1, 1}, 0), 0);
  EXPECT_EQ(unix_millis({1970, 1, 2}, 90), (86400 + 5400) * 1000LL);
  EXPECT_EQ(unix_millis({2026, 12, 18}, 6 * int64_t{60}), 1797573600000LL);
}

TEST(RmfTasks, OneCleanTaskPerVisit) {
  const scenario::Scenario s = scenario_of(kScenario);
  const json tasks = json::parse(rmf_clean_tasks(s, schedule_of(s), {"fleetA", {2026, 12, 18}}));
  ASSERT_TRUE(tasks.is_array());
  ASSERT_EQ(tasks.size(), 3u);  // R1 at 1, R2 at 2-3, R1 at 4
  const json& t = tasks[1];
  EXPECT_EQ(t["type"], "robot_task_request");
  EXPECT_EQ(t["robot"], "B1");
  EXPECT_EQ(t["fleet"], "fleetA");
  EXPECT_EQ(t["request"]["category"], "clean");
  EXPECT_EQ(t["request"]["description"], json({{"zone", "R2"}}));
  // step 2 is 07:00 on the first day
  EXPECT_EQ(t["request"]["unix_millis_earliest_start_time"], 1797573600000LL + 3600000LL);
  EXPECT_EQ(t["request"]["labels"],
            json({"recur", "scenario=tiny", "steps=2-3", "day=1", "start=07:00", "end=08:00"}));
}

TEST(RmfTasks, OnePatrolPerTrip) {
  const scenario::Scenario s = scenario_of(kScenario);
  const json tasks = json::parse(rmf_patrol_tasks(s, schedule_of(s), {"f", {2026, 12, 18}}));
  ASSERT_EQ(tasks.size(), 1u);
  const json& d = tasks[0]["request"]["description"];
  EXPECT_EQ(tasks[0]["request"]["category"], "patrol");
  EXPECT_EQ(d["rounds"], 1);
  EXPECT_EQ(d["places"], json::parse(R"([{"waypoint": "R1", "hold_for": 1800},
    {"waypoint": "R2", "hold_for": 3600}, {"waypoint": "R1", "hold_for": 1800}])"));
  EXPECT_EQ(tasks[0]["request"]["unix_millis_earliest_start_time"], 1797573600000LL + 1800000LL);
}

TEST(RmfTasks, TransitPlacesAreNoVisits) {
  std::string yaml = kScenario;
  const std::string door = "[C1, R1]";
  yaml.replace(yaml.find(door), door.size(), "[C1, R1, 2]");
  const scenario::Scenario s = scenario_of(yaml);
  auto id = [&](const std::string& n) {
    for (scenario::PlaceId p = 0; p < s.places.size(); ++p)
      if (s.places[p].name == n) return p;
    throw Error::internal("no place " + n);
  };
  scenario::Schedule sc;
  for (const char* n : {"C1", "C1~R1.1", "R1", "R2", "R1", "C1~R1.1", "C1"})
    sc.place.push_back({id(n)});
  const json clean = json::parse(rmf_clean_tasks(s, sc, {"f", {2026, 12, 18}}));
  ASSERT_EQ(clean.size(), 3u);
  EXPECT_EQ(clean[0]["request"]["description"]["zone"], "R1");
  const json patrol = json::parse(rmf_patrol_tasks(s, sc, {"f", {2026, 12, 18}}));
  ASSERT_EQ(patrol.size(), 1u);
  EXPECT_EQ(patrol[0]["request"]["description"]["places"].size(), 3u);
  // the trip starts when the robot leaves its charger, into the door
  EXPECT_EQ(patrol[0]["request"]["labels"][2], "steps=1-5");
}

}  // namespace
}  // namespace recur::formats
