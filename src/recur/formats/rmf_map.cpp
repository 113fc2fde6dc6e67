// The building-map reader. yaml-cpp gives the tree and each node's Mark (0-based line and
// column); this file walks the parts an import uses and reports each malformed one where it
// is. traffic-editor writes parameters as [type, value] pairs (type 1 string, 2 integer,
// 3 double, 4 boolean); the value is read by what the parameter means, and a type that
// does not fit is an error.
#include "recur/formats/rmf_map.h"

#include <yaml-cpp/yaml.h>

#include "recur/scenario/yaml_location.h"

namespace recur::formats {

namespace {

class MapReader {
 public:
  explicit MapReader(const SourceFile& file) : file_(file), locator_(file.text) {}

  RmfReadResult run();

 private:
  SourceRange at(const YAML::Node& n) const { return locator_.at(n); }
  void error(const YAML::Node& n, std::string msg) { diag_.error(at(n), std::move(msg)); }

  std::optional<double> number(const YAML::Node& n, const std::string& what) {
    if (auto v = scenario::scalar_number(n)) return v;
    error(n, what + " must be a number");
    return std::nullopt;
  }
  std::optional<int64_t> integer(const YAML::Node& n, const std::string& what) {
    if (auto v = scenario::scalar_integer(n)) return v;
    error(n, what + " must be a whole number");
    return std::nullopt;
  }
  std::optional<std::string> text(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar()) return n.Scalar();
    error(n, what + " must be text");
    return std::nullopt;
  }
  // A vertex index of the level: a whole number in [0, count).
  std::optional<uint32_t> index(const YAML::Node& n, size_t count, const std::string& what) {
    const auto v = integer(n, what);
    if (!v) return std::nullopt;
    if (*v < 0 || static_cast<uint64_t>(*v) >= count) {
      error(n, what + " " + std::to_string(*v) + " is not a vertex of the level (it has " +
                   std::to_string(count) + ")");
      return std::nullopt;
    }
    return static_cast<uint32_t>(*v);
  }
  // The value of a [type, value] parameter; nullopt (with an error) when it is not a pair.
  std::optional<YAML::Node> param_value(const YAML::Node& p, const std::string& what) {
    if (p.IsSequence() && p.size() == 2) return p[1];
    error(p, "parameter " + what + " must be a pair [type, value]");
    return std::nullopt;
  }
  std::optional<bool> param_bool(const YAML::Node& p, const std::string& what) {
    const auto v = param_value(p, what);
    if (!v) return std::nullopt;
    if (v->IsScalar()) {
      const std::string& s = v->Scalar();
      if (s == "true" || s == "True" || s == "1") return true;
      if (s == "false" || s == "False" || s == "0") return false;
    }
    error(*v, "parameter " + what + " must be true or false");
    return std::nullopt;
  }

  void read_level(const YAML::Node& key, const YAML::Node& node, RmfLevel& level);
  void read_vertex(const YAML::Node& n, RmfVertex& v);
  std::optional<RmfLane> read_lane(const YAML::Node& n, size_t vertices);
  std::optional<RmfMeasurement> read_measurement(const YAML::Node& n, size_t vertices);

  const SourceFile& file_;
  scenario::YamlLocator locator_;
  Diagnostics diag_;
};

void MapReader::read_vertex(const YAML::Node& n, RmfVertex& v) {
  v.where = at(n);
  if (!n.IsSequence() || n.size() < 4) {
    error(n, "a vertex must be a list [x, y, z, name] or [x, y, z, name, {parameters}]");
    return;
  }
  v.x = number(n[0], "a vertex's x").value_or(0);
  v.y = number(n[1], "a vertex's y").value_or(0);
  v.name = text(n[3], "a vertex's name").value_or("");
  if (n.size() < 5 || n[4].IsNull()) return;
  const YAML::Node params = n[4];
  if (!params.IsMap()) {
    error(params, "a vertex's parameters must be a map");
    return;
  }
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
    if (key == "is_charger") {
      v.is_charger = param_bool(it->second, key).value_or(false);
    } else if (key == "spawn_robot_name" || key == "spawn_robot_type") {
      const auto val = param_value(it->second, key);
      const std::string s = val ? text(*val, "parameter " + key).value_or("") : "";
      (key == "spawn_robot_name" ? v.spawn_robot_name : v.spawn_robot_type) = s;
    }
  }
}

std::optional<RmfLane> MapReader::read_lane(const YAML::Node& n, size_t vertices) {
  if (!n.IsSequence() || n.size() < 2) {
    error(n, "a lane must be a list [from, to, {parameters}]");
    return std::nullopt;
  }
  RmfLane lane;
  lane.where = at(n);
  const auto a = index(n[0], vertices, "a lane's first vertex");
  const auto b = index(n[1], vertices, "a lane's second vertex");
  if (n.size() >= 3 && !n[2].IsNull()) {
    if (!n[2].IsMap()) {
      error(n[2], "a lane's parameters must be a map");
      return std::nullopt;
    }
    for (auto it = n[2].begin(); it != n[2].end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
      if (key == "bidirectional") {
        lane.bidirectional = param_bool(it->second, key).value_or(false);
      } else if (key == "graph_idx") {
        if (const auto v = param_value(it->second, key))
          lane.graph = integer(*v, "parameter graph_idx").value_or(0);
      } else if (key == "speed_limit") {
        if (const auto v = param_value(it->second, key)) {
          lane.speed_limit = number(*v, "parameter speed_limit").value_or(0);
          if (lane.speed_limit < 0) error(*v, "parameter speed_limit must not be negative");
        }
      }
    }
  }
  if (!a || !b) return std::nullopt;
  lane.from = *a;
  lane.to = *b;
  return lane;
}

std::optional<RmfMeasurement> MapReader::read_measurement(const YAML::Node& n, size_t vertices) {
  if (!n.IsSequence() || n.size() < 3 || !n[2].IsMap() || !n[2]["distance"]) {
    error(n, "a measurement must be a list [from, to, {distance: [3, metres]}]");
    return std::nullopt;
  }
  RmfMeasurement m;
  m.where = at(n);
  const auto a = index(n[0], vertices, "a measurement's first vertex");
  const auto b = index(n[1], vertices, "a measurement's second vertex");
  const auto v = param_value(n[2]["distance"], "distance");
  const auto d = v ? number(*v, "a measurement's distance") : std::nullopt;
  if (d && !(*d > 0)) error(*v, "a measurement's distance must be positive");
  if (!a || !b || !d || !(*d > 0)) return std::nullopt;
  m.from = *a;
  m.to = *b;
  m.distance_m = *d;
  return m;
}

void MapReader::read_level(const YAML::Node& key, const YAML::Node& node, RmfLevel& level) {
  level.name = key.IsScalar() ? key.Scalar() : "";
  level.where = at(key);
  if (!node.IsMap()) {
    error(node, "level " + level.name + " must be a map");
    return;
  }
  if (const YAML::Node vs = node["vertices"]) {
    if (!vs.IsSequence()) {
      error(vs, "a level's vertices must be a list");
    } else {
      level.vertices.resize(vs.size());
      for (size_t i = 0; i < vs.size(); ++i) read_vertex(vs[i], level.vertices[i]);
    }
  }
  const size_t count = level.vertices.size();
  if (const YAML::Node ls = node["lanes"]) {
    if (!ls.IsSequence())
      error(ls, "a level's lanes must be a list");
    else
      for (const auto& l : ls)
        if (auto lane = read_lane(l, count)) level.lanes.push_back(*lane);
  }
  if (const YAML::Node ms = node["measurements"]) {
    if (!ms.IsSequence())
      error(ms, "a level's measurements must be a list");
    else
      for (const auto& m : ms)
        if (auto meas = read_measurement(m, count)) level.measurements.push_back(*meas);
  }
  if (const YAML::Node ds = node["doors"]; ds && ds.IsSequence()) level.doors = ds.size();
  if (const YAML::Node hs = node["human_lanes"]; hs && hs.IsSequence())
    level.human_lanes = hs.size();
}

RmfReadResult MapReader::run() {
  const std::optional<YAML::Node> loaded = scenario::load_yaml(file_.text, locator_, diag_);
  if (!loaded) return {std::nullopt, diag_};
  const YAML::Node& root = *loaded;
  if (!root.IsMap() || !root["levels"]) {
    diag_.error({0, 0},
                "a building map must be a map with the key levels "
                "(traffic-editor's .building.yaml)");
    return {std::nullopt, diag_};
  }
  RmfMap map;
  if (const YAML::Node n = root["name"]; n && n.IsScalar()) map.name = n.Scalar();
  if (const YAML::Node cs = root["coordinate_system"]) {
    map.coordinates_where = at(cs);
    map.coordinates_name = text(cs, "coordinate_system").value_or("");
    if (map.coordinates_name == "reference_image")
      map.coordinates = CoordinateSystem::ReferenceImage;
    else if (map.coordinates_name == "cartesian_meters")
      map.coordinates = CoordinateSystem::CartesianMeters;
    else if (map.coordinates_name == "web_mercator" || map.coordinates_name == "wgs84")
      map.coordinates = CoordinateSystem::Other;
    else if (cs.IsScalar())
      error(cs, "unknown coordinate_system \"" + map.coordinates_name +
                    "\" (traffic-editor's are reference_image, cartesian_meters, "
                    "web_mercator, wgs84)");
  }
  const YAML::Node levels = root["levels"];
  if (!levels.IsMap()) {
    error(levels, "levels must be a map from level names to levels");
    return {std::nullopt, diag_};
  }
  for (auto it = levels.begin(); it != levels.end(); ++it) {
    map.levels.emplace_back();
    read_level(it->first, it->second, map.levels.back());
  }
  if (const YAML::Node lifts = root["lifts"]; lifts && lifts.IsMap()) map.lifts = lifts.size();
  if (diag_.has_errors()) return {std::nullopt, diag_};
  return {std::move(map), diag_};
}

}  // namespace

RmfReadResult read_rmf_map(const SourceFile& file) { return MapReader(file).run(); }

}  // namespace recur::formats
