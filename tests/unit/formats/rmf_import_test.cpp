// The import of a building map: places, folded travel times, what is dropped and why, robots,
// and the errors for maps and options that give no scenario.
#include "recur/formats/rmf_import.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "recur/base/error.h"
#include "recur/scenario/yaml_reader.h"
#include "support/recur_test.h"

namespace recur::formats {
namespace {

// 0.1 m per pixel (10 m over 100 px). dock -> (unnamed) -> hall is 20 m, hall - office 20 m,
// dock2 - hall 10 m; a second vertex named hall is 20.6 m from office (the shorter way wins);
// lonely is joined to an unnamed vertex only, oneway by a one-way lane, nolane by none.
const char* kMap = R"(levels:
  L1:
    measurements:
      - [0, 1, {distance: [3, 10]}]
    vertices:
      - [0, 0, 0, dock, {is_charger: [4, true], spawn_robot_name: [1, bot], spawn_robot_type: [1, Kind]}]
      - [100, 0, 0, ""]
      - [100, 100, 0, hall]
      - [300, 100, 0, office]
      - [0, 100, 0, dock2, {is_charger: [4, true]}]
      - [500, 500, 0, lonely]
      - [600, 500, 0, ""]
      - [300, 300, 0, oneway]
      - [100, 150, 0, hall]
      - [0, 0, 0, nolane]
    lanes:
      - [0, 1, {bidirectional: [4, true]}]
      - [1, 2, {bidirectional: [4, true]}]
      - [2, 3, {bidirectional: [4, true]}]
      - [4, 2, {bidirectional: [4, true]}]
      - [5, 6, {bidirectional: [4, true]}]
      - [3, 7, {bidirectional: [4, false]}]
      - [8, 3, {bidirectional: [4, true]}]
  L2:
    vertices: []
)";

struct Imported {
  ImportResult result;
  std::string report;  // every line, joined
};

Imported import(const std::string& text, ImportOptions o) {
  const SourceFile f{"map.building.yaml", text};
  const RmfReadResult r = read_rmf_map(f);
  if (!r.map) throw Error::input(r.diagnostics.render_all(f));
  if (o.name.empty()) o.name = "test";
  Imported out{import_rmf(*r.map, f, o), ""};
  for (const std::string& l : out.result.report) out.report += l + "\n";
  return out;
}

ImportOptions slow() {
  ImportOptions o;
  o.speed_mps = 0.1;
  o.step_minutes = 1;
  o.period = 24;
  return o;
}

scenario::Scenario read_back(const std::string& yaml) {
  const SourceFile f{"imported.yaml", yaml};
  scenario::ReadResult r = scenario::read_scenario(f);
  if (!r.scenario) throw Error::input(r.diagnostics.render_all(f) + yaml);
  return *r.scenario;
}

TEST(RmfImport, PlacesDoorsAndRobots) {
  const Imported im = import(kMap, slow());
  const std::string& y = im.result.scenario;
  EXPECT_NE(y.find("time: {step: 1m, period: 24}"), std::string::npos) << y;
  EXPECT_NE(y.find("  chargers: [dock, dock2]\n"), std::string::npos) << y;
  EXPECT_NE(y.find("    hall: {rate: 1, threshold: 720}\n    office: {rate: 1, threshold: 720}\n"
                   "  doors:\n"),
            std::string::npos)
      << y;
  // 20 m at 0.1 m/s is 200 s: 4 one-minute steps; 10 m is 2.
  EXPECT_NE(y.find("    - [dock, hall, 4]  # 20.0 m\n"), std::string::npos) << y;
  EXPECT_NE(y.find("    - [hall, office, 4]  # 20.0 m\n"), std::string::npos) << y;
  EXPECT_NE(y.find("    - [hall, dock2, 2]  # 10.0 m\n"), std::string::npos) << y;
  EXPECT_NE(y.find("  bot: {start: dock, capacity: 240, charge: 60, discharge: 1}  # Kind\n"),
            std::string::npos)
      << y;
  EXPECT_EQ(y.find("lonely"), std::string::npos) << y;
  EXPECT_EQ(y.find("oneway"), std::string::npos) << y;
  EXPECT_EQ(y.find("nolane"), std::string::npos) << y;
}

TEST(RmfImport, ReportSaysWhatWasMappedAndDropped) {
  const std::string r = import(kMap, slow()).report;
  EXPECT_NE(r.find("level L1 (the first of L1, L2; --level chooses another)\n"), std::string::npos)
      << r;
  EXPECT_NE(r.find("scale 0.100000 m per pixel (the mean of 1 measurement)\n"), std::string::npos)
      << r;
  EXPECT_NE(r.find("merged: 2 vertices named hall are one place\n"), std::string::npos) << r;
  EXPECT_NE(r.find("dropped: vertex nolane (line 15): not on a lane\n"), std::string::npos) << r;
  EXPECT_NE(r.find("dropped: the way from office to oneway: its lanes are one-way"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("dropped: place lonely: no charger reaches it through the lanes\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("dropped: place oneway: no charger reaches it"), std::string::npos) << r;
  EXPECT_NE(r.find("places: 4 (2 chargers, 2 rooms: rate 1, threshold 720)\n"), std::string::npos)
      << r;
  EXPECT_NE(r.find("doors: 3 from 7 lanes through 2 unnamed vertices (1 of 2 steps, 2 of 4 steps"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("robots: 1 (bot at dock;"), std::string::npos) << r;
  EXPECT_NE(r.find("not imported: 1 other levels\n"), std::string::npos) << r;
}

TEST(RmfImport, TheScenarioReadsBack) {
  const scenario::Scenario s = read_back(import(kMap, slow()).result.scenario);
  EXPECT_EQ(s.chargers.size(), 2u);
  EXPECT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.time.step_minutes, 1);
  EXPECT_EQ(s.time.period, 24u);
}

TEST(RmfImport, FastRobotsCrossEveryDoorInOneStep) {
  ImportOptions o;  // 0.5 m/s, 15 min steps: 450 m a step
  const std::string y = import(kMap, o).result.scenario;
  EXPECT_NE(y.find("time: {step: 15m, period: 96}"), std::string::npos) << y;
  EXPECT_NE(y.find("    - [dock, hall]  # 20.0 m\n"), std::string::npos) << y;
  EXPECT_NE(y.find("{rate: 1, threshold: 48}"), std::string::npos) << y;
  EXPECT_NE(y.find("capacity: 16, charge: 4, discharge: 1"), std::string::npos) << y;
  read_back(y);
}

TEST(RmfImport, RobotsFlagAddsRobotsOnFreeChargers) {
  ImportOptions o = slow();
  o.robots = 2;
  const std::string y = import(kMap, o).result.scenario;
  EXPECT_NE(y.find("  bot: {start: dock,"), std::string::npos) << y;
  EXPECT_NE(y.find("  robot1: {start: dock2,"), std::string::npos) << y;
  o.robots = 3;
  try {
    import(kMap, o);
    FAIL() << "three robots on two chargers";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find("level L1 has 2 charger(s)"), std::string::npos)
        << e.what();
  }
}

TEST(RmfImport, GivenValuesReplaceTheDefaults) {
  ImportOptions o = slow();
  o.rate = 2;
  o.threshold = 9;
  o.capacity = 7;
  o.charge = 3;
  o.discharge = 2;
  const std::string y = import(kMap, o).result.scenario;
  EXPECT_NE(y.find("hall: {rate: 2, threshold: 9}"), std::string::npos) << y;
  EXPECT_NE(y.find("capacity: 7, charge: 3, discharge: 2"), std::string::npos) << y;
}

TEST(RmfImport, SpeedLimitOfALaneSlowsItsRobots) {
  std::string map = kMap;
  const std::string lane = "[2, 3, {bidirectional: [4, true]}]";
  map.replace(map.find(lane), lane.size(),
              "[2, 3, {bidirectional: [4, true], speed_limit: [3, 0.05]}]");
  // hall - office: 20 m at 0.05 m/s is 400 s, 7 steps; the other hall vertex is 20.6 m away at
  // 0.1 m/s (206 s, 4 steps) and is now the shorter way.
  const std::string y = import(map, slow()).result.scenario;
  EXPECT_NE(y.find("    - [hall, office, 4]  # 20.6 m\n"), std::string::npos) << y;
}

TEST(RmfImport, GraphFlagKeepsOneNavGraph) {
  std::string map = kMap;
  const std::string lane = "[4, 2, {bidirectional: [4, true]}]";
  map.replace(map.find(lane), lane.size(), "[4, 2, {bidirectional: [4, true], graph_idx: [2, 1]}]");
  ImportOptions o = slow();
  o.graph = 0;
  const Imported im = import(map, o);
  EXPECT_EQ(im.result.scenario.find("dock2"), std::string::npos) << im.result.scenario;
  EXPECT_NE(im.report.find("dropped: vertex dock2 (line 10): not on a lane of graph 0\n"),
            std::string::npos)
      << im.report;
  EXPECT_NE(im.report.find("1 lanes of other graphs"), std::string::npos) << im.report;
}

TEST(RmfImport, NamesOfTransitPlacesAreRefused) {
  std::string map = kMap;
  map.replace(map.find("oneway]"), 7, "one~way]");
  const Imported im = import(map, slow());
  EXPECT_NE(im.report.find("dropped: vertex \"one~way\" (line 13): a place's name must not "
                           "contain '~'"),
            std::string::npos)
      << im.report;
  read_back(im.result.scenario);
}

TEST(RmfImport, NoSpawnPointGivesOneRobot) {
  std::string map = kMap;
  const std::string spawn = ", spawn_robot_name: [1, bot], spawn_robot_type: [1, Kind]";
  map.erase(map.find(spawn), spawn.size());
  const Imported im = import(map, slow());
  EXPECT_NE(im.result.scenario.find("  robot1: {start: dock,"), std::string::npos);
  EXPECT_NE(im.report.find("the level spawns no robot: one robot, robot1 at dock (--robots N"),
            std::string::npos)
      << im.report;
}

TEST(RmfImport, UnknownLevelNamesTheLevels) {
  ImportOptions o = slow();
  o.level = "L9";
  try {
    import(kMap, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_STREQ(e.what(), "error: --level L9: the map has no such level (it has L1, L2)");
  }
}

TEST(RmfImport, LevelWithoutChargerOrScaleIsLocated) {
  ImportOptions o = slow();
  o.level = "L2";
  try {
    import(kMap, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("map.building.yaml:24:3: error: level L2 has no "
                                         "measurements"),
              std::string::npos)
        << e.what();
  }
  const std::string metres = std::string("coordinate_system: cartesian_meters\n") + kMap;
  try {
    import(metres, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("map.building.yaml:25:3: error: level L2 has no "
                                         "charger"),
              std::string::npos)
        << e.what();
  }
}

TEST(RmfImport, GeographicMapsAreUnsupported) {
  const std::string map = std::string("coordinate_system: wgs84\n") + kMap;
  try {
    import(map, slow());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Unsupported);
    EXPECT_NE(std::string(e.what()).find("unsupported: coordinate_system wgs84"),
              std::string::npos);
  }
}

TEST(RmfImport, StepsRoundUpExceptAtWholeSteps) {
  EXPECT_EQ(steps_for(0, 1), 1u);
  EXPECT_EQ(steps_for(60, 1), 1u);
  EXPECT_EQ(steps_for(60.0000000001, 1), 1u);
  EXPECT_EQ(steps_for(61, 1), 2u);
  EXPECT_EQ(steps_for(3600, 15), 4u);
}

TEST(RmfImport, OfficeDemoMap) {
  const std::string path = test::source_path("tests/data/rmf/office.building.yaml");
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  const Imported im = import(text.str(), ImportOptions{});
  const scenario::Scenario s = read_back(im.result.scenario);
  EXPECT_EQ(s.chargers.size(), 2u);
  EXPECT_EQ(s.rooms.size(), 12u);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].name, "tinyRobot1");
  EXPECT_EQ(s.robots[1].name, "tinyRobot2");
  EXPECT_NE(im.report.find("not imported: 3 doors"), std::string::npos) << im.report;
}

}  // namespace
}  // namespace recur::formats
