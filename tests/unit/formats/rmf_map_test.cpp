// The building-map reader: the parts an import reads, and located errors for malformed ones.
#include "recur/formats/rmf_map.h"

#include <gtest/gtest.h>

namespace recur::formats {
namespace {

RmfReadResult read(const std::string& text) { return read_rmf_map(SourceFile{"m.yaml", text}); }

std::string errors(const std::string& text) {
  const SourceFile f{"m.yaml", text};
  const RmfReadResult r = read_rmf_map(f);
  EXPECT_FALSE(r.map.has_value());
  return r.diagnostics.render_all(f);
}

const char* kMap = R"(coordinate_system: reference_image
levels:
  L1:
    lanes:
      - [0, 1, {bidirectional: [4, true], graph_idx: [2, 3], speed_limit: [3, 0.25]}]
      - [1, 2, {}]
    measurements:
      - [0, 2, {distance: [3, 5]}]
    vertices:
      - [0, 0, 0, dock, {is_charger: [4, true], spawn_robot_name: [1, bot], spawn_robot_type: [1, T]}]
      - [100, 0, 0, ""]
      - [100, 50, 0, room]
    doors:
      - [0, 1, {name: [1, d]}]
  L2:
    vertices: []
lifts:
  lift_1: {depth: 2}
)";

TEST(RmfMap, ReadsVerticesLanesAndMeasurements) {
  const RmfReadResult r = read(kMap);
  ASSERT_TRUE(r.map) << r.diagnostics.render_all({"m.yaml", kMap});
  const RmfMap& m = *r.map;
  ASSERT_EQ(m.levels.size(), 2u);
  EXPECT_EQ(m.levels[0].name, "L1");
  EXPECT_EQ(m.levels[1].name, "L2");
  EXPECT_EQ(m.lifts, 1u);
  const RmfLevel& l = m.levels[0];
  ASSERT_EQ(l.vertices.size(), 3u);
  EXPECT_EQ(l.vertices[0].name, "dock");
  EXPECT_TRUE(l.vertices[0].is_charger);
  EXPECT_EQ(l.vertices[0].spawn_robot_name, "bot");
  EXPECT_EQ(l.vertices[0].spawn_robot_type, "T");
  EXPECT_EQ(l.vertices[1].name, "");
  EXPECT_DOUBLE_EQ(l.vertices[2].y, 50);
  ASSERT_EQ(l.lanes.size(), 2u);
  EXPECT_TRUE(l.lanes[0].bidirectional);
  EXPECT_EQ(l.lanes[0].graph, 3);
  EXPECT_DOUBLE_EQ(l.lanes[0].speed_limit, 0.25);
  EXPECT_FALSE(l.lanes[1].bidirectional);  // traffic-editor's default
  ASSERT_EQ(l.measurements.size(), 1u);
  EXPECT_DOUBLE_EQ(l.measurements[0].distance_m, 5);
  EXPECT_EQ(l.doors, 1u);
}

TEST(RmfMap, MissingCoordinateSystemIsReferenceImage) {
  const RmfReadResult r = read("levels:\n  L1: {}\n");
  ASSERT_TRUE(r.map);
  EXPECT_EQ(r.map->coordinates, CoordinateSystem::ReferenceImage);
}

TEST(RmfMap, LaneToAMissingVertexIsLocated) {
  const std::string e = errors(
      "levels:\n  L1:\n    vertices:\n      - [0, 0, 0, a]\n"
      "    lanes:\n      - [0, 7, {}]\n");
  EXPECT_NE(e.find("m.yaml:6:13: error: a lane's second vertex 7 is not a vertex of the level "
                   "(it has 1)"),
            std::string::npos)
      << e;
}

TEST(RmfMap, ParameterOfTheWrongShapeIsLocated) {
  const std::string e =
      errors("levels:\n  L1:\n    vertices:\n      - [0, 0, 0, a, {is_charger: [4, maybe]}]\n");
  EXPECT_NE(e.find("m.yaml:4:39: error: parameter is_charger must be true or false"),
            std::string::npos)
      << e;
}

TEST(RmfMap, ShortVertexAndBadNumberAreLocated) {
  const std::string e =
      errors("levels:\n  L1:\n    vertices:\n      - [0, 0]\n      - [x, 0, 0, a]\n");
  EXPECT_NE(e.find("m.yaml:4:9: error: a vertex must be a list"), std::string::npos) << e;
  EXPECT_NE(e.find("m.yaml:5:10: error: a vertex's x must be a number"), std::string::npos) << e;
}

TEST(RmfMap, MeasurementNeedsAPositiveDistance) {
  const std::string e = errors(
      "levels:\n  L1:\n    vertices:\n      - [0, 0, 0, a]\n"
      "      - [1, 0, 0, b]\n    measurements:\n"
      "      - [0, 1, {distance: [3, -2]}]\n");
  EXPECT_NE(e.find("m.yaml:7:31: error: a measurement's distance must be positive"),
            std::string::npos)
      << e;
}

TEST(RmfMap, SyntaxErrorsAndOtherFilesAreLocated) {
  EXPECT_NE(errors("levels: [\n").find("m.yaml:"), std::string::npos);
  EXPECT_NE(errors("format: 1\ntime: {step: 1h}\n")
                .find("a building map must be a map with the key levels"),
            std::string::npos);
  EXPECT_NE(errors("coordinate_system: polar\nlevels: {}\n")
                .find("m.yaml:1:20: error: unknown coordinate_system \"polar\""),
            std::string::npos);
}

}  // namespace
}  // namespace recur::formats
