#pragma once
// An Open-RMF building map (the `.building.yaml` of traffic-editor, as in open-rmf/rmf_demos'
// rmf_demos_maps) as plain data: per level its vertices (with the parameters recur reads),
// lanes and measurements, and what the map holds that an import leaves out (doors, lifts,
// human lanes), to be reported. Only the parts recur maps are checked; everything else is
// counted or ignored. Every problem is a located diagnostic; the reader never throws on bad
// input and never prints.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"

namespace recur::formats {

/// How the map gives coordinates (its top-level `coordinate_system`; traffic-editor's
/// default, for maps without the key, is reference_image).
enum class CoordinateSystem {
  ReferenceImage,   // pixels of the level's drawing; measurements give metres per pixel
  CartesianMeters,  // metres
  Other,            // web_mercator, wgs84: geographic coordinates (not supported)
};

struct RmfVertex {
  double x = 0, y = 0;
  std::string name;  ///< "" for an unnamed vertex (a point of a lane only)
  bool is_charger = false;
  std::string spawn_robot_name, spawn_robot_type;  ///< "" when the vertex spawns no robot
  SourceRange where;
};

struct RmfLane {
  uint32_t from = 0, to = 0;   ///< vertex indices of the level
  bool bidirectional = false;  ///< traffic-editor's default for a lane without the parameter
  int64_t graph = 0;           ///< graph_idx: the nav graph (fleet) the lane belongs to
  double speed_limit = 0;      ///< m/s; 0 = none
  SourceRange where;
};

struct RmfMeasurement {
  uint32_t from = 0, to = 0;
  double distance_m = 0;
  SourceRange where;
};

struct RmfLevel {
  std::string name;
  std::vector<RmfVertex> vertices;
  std::vector<RmfLane> lanes;
  std::vector<RmfMeasurement> measurements;
  size_t doors = 0, human_lanes = 0;  ///< counted for the report; not imported
  SourceRange where;                  ///< the level's key
};

struct RmfMap {
  std::string name;  ///< the map's `name` ("" when absent)
  CoordinateSystem coordinates = CoordinateSystem::ReferenceImage;
  std::string coordinates_name = "reference_image";
  SourceRange coordinates_where;
  std::vector<RmfLevel> levels;  ///< in file order
  size_t lifts = 0;              ///< counted for the report; not imported
};

struct RmfReadResult {
  std::optional<RmfMap> map;  ///< nullopt exactly when diagnostics has errors
  Diagnostics diagnostics;
};

/// Parses a building map: YAML syntax, the shape of levels, vertices ([x, y, z, name,
/// {params}]), lanes and measurements ([from, to, {params}], indices in range), parameter
/// values ([type, value]) of the parameters read (is_charger, spawn_robot_name,
/// spawn_robot_type, bidirectional, graph_idx, speed_limit, distance).
RmfReadResult read_rmf_map(const SourceFile& file);

}  // namespace recur::formats
