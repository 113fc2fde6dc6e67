// The import keeps the map's own terms where it can: a place is a named vertex (vertices
// that share a name are one place, as a fleet's task names one waypoint), a door joins two
// places that a path of lanes through unnamed vertices joins, and takes the shortest such
// path. A lane is crossed at the robots' speed or the lane's speed limit, whichever is lower.
// What cannot be mapped (an unnamed charger, a place no charger reaches, a one-way
// connection) is dropped and said in the report, never guessed.
#include "recur/formats/rmf_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>

#include "recur/base/error.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::formats {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// A name as a YAML scalar: plain where YAML reads it back as the same text, else double
// quoted (names never hold double quotes or control characters: scenario::name_problem).
std::string yaml_name(const std::string& n) {
  static const std::set<std::string> kWords = {"true", "false", "yes", "no", "on",
                                               "off",  "null",  "y",   "n",  "~"};
  std::string lower;
  for (char c : n) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  bool plain = !n.empty() && !kWords.count(lower) &&
               ((n[0] >= 'A' && n[0] <= 'Z') || (n[0] >= 'a' && n[0] <= 'z') || n[0] == '_');
  for (char c : n)
    plain = plain && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.');
  if (plain) return n;
  std::string o = "\"";
  for (char c : n) {
    if (c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string line_of(const SourceFile& file, SourceRange r) {
  return "line " + std::to_string(line_col(file.text, r.begin).line);
}

Error located(const SourceFile& file, SourceRange where, const std::string& message) {
  return Error::input(render(file, Diagnostic{Severity::Error, where, message}));
}

int64_t steps_of_minutes(int64_t minutes, int64_t step) { return (minutes + step - 1) / step; }

// One directed connection of the lane graph.
struct Arc {
  uint32_t to = 0;
  double seconds = 0, metres = 0;
};

struct Door {
  uint32_t a = 0, b = 0;  // place indices, a < b
  double seconds = 0, metres = 0;
  uint64_t steps = 1;
};

class Importer {
 public:
  Importer(const RmfMap& map, const SourceFile& file, const ImportOptions& o)
      : map_(map), file_(file), o_(import_defaults(o)) {}

  ImportResult run();

 private:
  void check_options() const;
  const RmfLevel& choose_level();
  double scale(const RmfLevel& level);
  void find_places(const RmfLevel& level);
  void build_arcs(const RmfLevel& level, double metres_per_unit);
  void find_doors();
  void keep_reachable();
  void choose_robots(const RmfLevel& level);
  std::string scenario_text(const RmfLevel& level) const;

  void say(std::string line) { result_.report.push_back(std::move(line)); }

  const RmfMap& map_;
  const SourceFile& file_;
  ImportOptions o_;
  ImportResult result_;

  struct Place {
    std::string name;
    bool charger = false;
    bool kept = true;
    std::vector<uint32_t> vertices;
  };
  std::vector<Place> places_;
  std::vector<int64_t> place_of_;  // vertex -> place index, -1 for a point of lanes only
  std::vector<std::vector<Arc>> arcs_;
  std::vector<Door> doors_;
  struct Robot {
    std::string name, type;
    uint32_t place = 0;
  };
  std::vector<Robot> robots_;
  size_t unnamed_ = 0;
};

void Importer::check_options() const {
  auto at_least = [](const std::optional<int64_t>& v, int64_t min, const char* flag) {
    if (v && *v < min)
      throw Error::usage("error: " + std::string(flag) + " must be at least " +
                         std::to_string(min) + ", not " + std::to_string(*v));
  };
  at_least(o_.rate, 1, "--rate");
  at_least(o_.threshold, 1, "--threshold");
  at_least(o_.capacity, 1, "--capacity");
  at_least(o_.charge, 1, "--charge");
  at_least(o_.discharge, 1, "--discharge");
  if (!(o_.speed_mps > 0) || !std::isfinite(o_.speed_mps))
    throw Error::usage("error: --speed must be a positive number of metres per second");
  if (o_.step_minutes < 1) throw Error::usage("error: --step must be at least 1m");
  if (!o_.period)
    throw Error::usage("error: --step " + std::to_string(o_.step_minutes) +
                       "m does not divide a day; give the period in steps with --period");
  if (*o_.period < 2) throw Error::usage("error: --period must be at least 2 steps");
  if (o_.robots && *o_.robots < 1) throw Error::usage("error: --robots must be at least 1");
}

const RmfLevel& Importer::choose_level() {
  if (map_.levels.empty()) throw located(file_, {0, 0}, "the building map has no level");
  std::string names;
  for (const RmfLevel& l : map_.levels) names += (names.empty() ? "" : ", ") + l.name;
  if (o_.level.empty()) {
    const RmfLevel& l = map_.levels.front();
    if (map_.levels.size() > 1)
      say("level " + l.name + " (the first of " + names + "; --level chooses another)");
    else
      say("level " + l.name);
    return l;
  }
  for (const RmfLevel& l : map_.levels)
    if (l.name == o_.level) {
      say("level " + l.name + (map_.levels.size() > 1 ? " (of " + names + ")" : ""));
      return l;
    }
  throw Error::usage("error: --level " + o_.level + ": the map has no such level (it has " + names +
                     ")");
}

// Metres per coordinate unit. traffic-editor scales a reference_image level by the mean of
// its measurements (the real distance over the pixel distance of two vertices).
double Importer::scale(const RmfLevel& level) {
  if (map_.coordinates == CoordinateSystem::Other)
    throw Error::unsupported("coordinate_system " + map_.coordinates_name +
                             " (geographic maps); recur imports reference_image and "
                             "cartesian_meters maps");
  if (map_.coordinates == CoordinateSystem::CartesianMeters) {
    say("coordinates in metres (cartesian_meters)");
    return 1.0;
  }
  double sum = 0;
  for (const RmfMeasurement& m : level.measurements) {
    const RmfVertex& a = level.vertices[m.from];
    const RmfVertex& b = level.vertices[m.to];
    const double px = std::hypot(a.x - b.x, a.y - b.y);
    if (!(px > 0))
      throw located(file_, m.where,
                    "this measurement joins two vertices at the same point, "
                    "so it gives no scale");
    sum += m.distance_m / px;
  }
  if (level.measurements.empty())
    throw located(file_, level.where,
                  "level " + level.name +
                      " has no measurements, so its scale (metres per "
                      "pixel of the drawing) is unknown; add one in traffic-editor");
  const double s = sum / static_cast<double>(level.measurements.size());
  const size_t n = level.measurements.size();
  say("scale " + fixed(s, 6) + " m per pixel (the mean of " + std::to_string(n) +
      (n == 1 ? " measurement)" : " measurements)"));
  return s;
}

void Importer::find_places(const RmfLevel& level) {
  const size_t nv = level.vertices.size();
  std::vector<char> on_lane(nv, 0);
  for (const RmfLane& l : level.lanes)
    if (!o_.graph || l.graph == *o_.graph) on_lane[l.from] = on_lane[l.to] = 1;
  place_of_.assign(nv, -1);
  std::map<std::string, uint32_t> by_name;
  const std::string lanes = o_.graph ? "a lane of graph " + std::to_string(*o_.graph) : "a lane";
  for (uint32_t i = 0; i < nv; ++i) {
    const RmfVertex& v = level.vertices[i];
    if (v.name.empty()) {
      if (v.is_charger && on_lane[i])
        say("dropped: the charger at " + line_of(file_, v.where) +
            ": it has no name, which a place needs (it is a point of lanes only)");
      if (on_lane[i]) ++unnamed_;
      continue;
    }
    if (!on_lane[i]) {
      say("dropped: vertex " + v.name + " (" + line_of(file_, v.where) + "): not on " + lanes);
      continue;
    }
    std::string problem = scenario::name_problem(v.name);
    if (problem.empty() && v.name.find('~') != std::string::npos)
      problem = "must not contain '~' (the names of doors' transit places)";
    if (!problem.empty()) {
      say("dropped: vertex \"" + v.name + "\" (" + line_of(file_, v.where) + "): a place's name " +
          problem + " (it is a point of lanes only)");
      ++unnamed_;
      continue;
    }
    auto [it, fresh] = by_name.emplace(v.name, static_cast<uint32_t>(places_.size()));
    if (fresh) places_.push_back({v.name, false, true, {}});
    Place& p = places_[it->second];
    p.vertices.push_back(i);
    p.charger = p.charger || v.is_charger;
    place_of_[i] = it->second;
  }
  for (const Place& p : places_)
    if (p.vertices.size() > 1)
      say("merged: " + std::to_string(p.vertices.size()) + " vertices named " + p.name +
          " are one place");
}

void Importer::build_arcs(const RmfLevel& level, double metres_per_unit) {
  arcs_.assign(level.vertices.size(), {});
  for (const RmfLane& l : level.lanes) {
    if ((o_.graph && l.graph != *o_.graph) || l.from == l.to) continue;
    const RmfVertex& a = level.vertices[l.from];
    const RmfVertex& b = level.vertices[l.to];
    const double metres = std::hypot(a.x - b.x, a.y - b.y) * metres_per_unit;
    const double speed = l.speed_limit > 0 ? std::min(o_.speed_mps, l.speed_limit) : o_.speed_mps;
    arcs_[l.from].push_back({l.to, metres / speed, metres});
    if (l.bidirectional) arcs_[l.to].push_back({l.from, metres / speed, metres});
  }
}

// Shortest times between places through unnamed vertices: one Dijkstra per place from all
// its vertices, which stops at the vertices of other places (a path through a named vertex
// is two doors, not one).
void Importer::find_doors() {
  const size_t np = places_.size(), nv = arcs_.size();
  std::vector<std::vector<double>> secs(np, std::vector<double>(np, kInf));
  std::vector<std::vector<double>> metres(np, std::vector<double>(np, 0));
  using Item = std::pair<double, uint32_t>;
  for (uint32_t p = 0; p < np; ++p) {
    std::vector<double> dist(nv, kInf), len(nv, 0);
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (uint32_t v : places_[p].vertices) {
      dist[v] = 0;
      queue.emplace(0.0, v);
    }
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[v]) continue;
      const int64_t q = place_of_[v];
      if (q >= 0 && q != p) {
        if (d < secs[p][q]) secs[p][q] = d, metres[p][q] = len[v];
        continue;
      }
      for (const Arc& a : arcs_[v])
        if (d + a.seconds < dist[a.to]) {
          dist[a.to] = d + a.seconds;
          len[a.to] = len[v] + a.metres;
          queue.emplace(dist[a.to], a.to);
        }
    }
  }
  for (uint32_t a = 0; a < np; ++a)
    for (uint32_t b = a + 1; b < np; ++b) {
      const bool ab = secs[a][b] < kInf, ba = secs[b][a] < kInf;
      if (ab != ba) {
        const auto [from, to] = ab ? std::pair(a, b) : std::pair(b, a);
        say("dropped: the way from " + places_[from].name + " to " + places_[to].name +
            ": its lanes are one-way, and a door is crossed both ways");
      }
      if (!ab || !ba) continue;
      const bool longer = secs[b][a] > secs[a][b];
      Door d{a, b, longer ? secs[b][a] : secs[a][b], longer ? metres[b][a] : metres[a][b], 1};
      d.steps = steps_for(d.seconds, o_.step_minutes);
      doors_.push_back(d);
    }
}

// The scenario format needs every place reachable from a charger.
void Importer::keep_reachable() {
  std::vector<std::vector<uint32_t>> next(places_.size());
  for (const Door& d : doors_) next[d.a].push_back(d.b), next[d.b].push_back(d.a);
  std::vector<char> seen(places_.size(), 0);
  std::vector<uint32_t> todo;
  for (uint32_t p = 0; p < places_.size(); ++p)
    if (places_[p].charger) seen[p] = 1, todo.push_back(p);
  while (!todo.empty()) {
    const uint32_t p = todo.back();
    todo.pop_back();
    for (uint32_t q : next[p])
      if (!seen[q]) seen[q] = 1, todo.push_back(q);
  }
  for (uint32_t p = 0; p < places_.size(); ++p)
    if (!seen[p]) {
      places_[p].kept = false;
      say("dropped: place " + places_[p].name + ": no charger reaches it through the lanes");
    }
  std::erase_if(doors_, [&](const Door& d) { return !places_[d.a].kept || !places_[d.b].kept; });
}

void Importer::choose_robots(const RmfLevel& level) {
  std::set<std::string> names;
  std::set<uint32_t> taken;
  for (uint32_t i = 0; i < level.vertices.size(); ++i) {
    const RmfVertex& v = level.vertices[i];
    if (v.spawn_robot_name.empty()) continue;
    const std::string at = " (spawned at " + line_of(file_, v.where) + ")";
    const int64_t p = place_of_[i];
    if (p < 0 || !places_[p].kept) {
      say("dropped: robot " + v.spawn_robot_name + at + ": its spawn point is not a place");
    } else if (!places_[p].charger) {
      say("dropped: robot " + v.spawn_robot_name + at + ": it starts at " + places_[p].name +
          ", which is not a charger");
    } else if (const std::string bad = scenario::name_problem(v.spawn_robot_name); !bad.empty()) {
      say("dropped: robot \"" + v.spawn_robot_name + "\"" + at + ": a robot's name " + bad);
    } else if (names.count(v.spawn_robot_name)) {
      say("dropped: robot " + v.spawn_robot_name + at + ": a second robot of that name");
    } else if (taken.count(static_cast<uint32_t>(p))) {
      say("dropped: robot " + v.spawn_robot_name + at + ": another robot starts on " +
          places_[p].name + " (each robot needs a charger of its own)");
    } else {
      names.insert(v.spawn_robot_name);
      taken.insert(static_cast<uint32_t>(p));
      robots_.push_back({v.spawn_robot_name, v.spawn_robot_type, static_cast<uint32_t>(p)});
    }
  }
  size_t chargers = 0;
  for (const Place& p : places_) chargers += p.kept && p.charger;
  const size_t spawned = robots_.size();
  size_t want = o_.robots ? *o_.robots : std::max<size_t>(spawned, 1);
  if (want > chargers)
    throw Error::usage("error: --robots " + std::to_string(want) + ": level " + level.name +
                       " has " + std::to_string(chargers) +
                       " charger(s), and each robot needs "
                       "one of its own");
  if (want < robots_.size()) {
    for (size_t r = want; r < robots_.size(); ++r)
      say("left out: robot " + robots_[r].name + " (--robots " + std::to_string(want) + ")");
    robots_.resize(want);
  }
  for (uint32_t p = 0, k = 1; p < places_.size() && robots_.size() < want; ++p) {
    if (!places_[p].kept || !places_[p].charger || taken.count(p)) continue;
    std::string name;
    do name = "robot" + std::to_string(k++);
    while (names.count(name));
    names.insert(name);
    taken.insert(p);
    robots_.push_back({name, "", p});
  }
  if (spawned == 0 && !o_.robots)
    say("the level spawns no robot: one robot, " + robots_.front().name + " at " +
        places_[robots_.front().place].name + " (--robots N for more)");
}

std::string Importer::scenario_text(const RmfLevel& level) const {
  std::string o;
  o += "# Imported by `recur import rmf` from " + file_.name + ", level " + level.name + ".\n";
  o += "# Doors take the travel time of their lanes at " + fixed(o_.speed_mps, 2) +
       " m/s; rooms and robots take the\n# import's values (docs/open-rmf.md). Edit freely.\n";
  o += "format: 1\n";
  o += "name: " + yaml_name(o_.name) + "\n";
  o += "time: {step: " + std::to_string(o_.step_minutes) +
       "m, period: " + std::to_string(*o_.period) + "}\n";
  o += "building:\n  chargers: [";
  bool first = true;
  for (const Place& p : places_)
    if (p.kept && p.charger) o += (first ? "" : ", ") + yaml_name(p.name), first = false;
  o += "]\n  rooms:\n";
  const std::string room_values =
      "{rate: " + std::to_string(*o_.rate) + ", threshold: " + std::to_string(*o_.threshold) + "}";
  for (const Place& p : places_)
    if (p.kept && !p.charger) o += "    " + yaml_name(p.name) + ": " + room_values + "\n";
  o += "  doors:\n";
  for (const Door& d : doors_) {
    o += "    - [" + yaml_name(places_[d.a].name) + ", " + yaml_name(places_[d.b].name);
    if (d.steps > 1) o += ", " + std::to_string(d.steps);
    o += "]  # " + fixed(d.metres, 1) + " m\n";
  }
  o += "robots:\n";
  for (const Robot& r : robots_) {
    o += "  " + yaml_name(r.name) + ": {start: " + yaml_name(places_[r.place].name) +
         ", capacity: " + std::to_string(*o_.capacity) + ", charge: " + std::to_string(*o_.charge) +
         ", discharge: " + std::to_string(*o_.discharge) + "}";
    if (!r.type.empty()) o += "  # " + r.type;
    o += "\n";
  }
  return o;
}

ImportResult Importer::run() {
  check_options();
  const RmfLevel& level = choose_level();
  const double s = scale(level);
  find_places(level);
  build_arcs(level, s);
  find_doors();
  keep_reachable();
  size_t chargers = 0, rooms = 0;
  for (const Place& p : places_)
    if (p.kept) (p.charger ? chargers : rooms) += 1;
  if (chargers == 0)
    throw located(file_, level.where,
                  "level " + level.name +
                      " has no charger on its lanes (a named vertex with "
                      "is_charger), and every robot starts and ends on one");
  if (rooms == 0)
    throw located(file_, level.where,
                  "level " + level.name +
                      " has no room: no named vertex on its lanes besides "
                      "chargers");
  choose_robots(level);

  say("places: " + std::to_string(chargers + rooms) + " (" + std::to_string(chargers) +
      " chargers, " + std::to_string(rooms) + " rooms: rate " + std::to_string(*o_.rate) +
      ", threshold " + std::to_string(*o_.threshold) + ")");
  std::map<uint64_t, size_t> by_steps;
  double longest = 0;
  for (const Door& d : doors_) ++by_steps[d.steps], longest = std::max(longest, d.metres);
  std::string steps;
  for (const auto& [k, n] : by_steps)
    steps += (steps.empty() ? "" : ", ") + std::to_string(n) + " of " + std::to_string(k) +
             (k == 1 ? " step" : " steps");
  size_t lanes = 0;
  for (const RmfLane& l : level.lanes) lanes += !o_.graph || l.graph == *o_.graph;
  say("doors: " + std::to_string(doors_.size()) + " from " + std::to_string(lanes) +
      " lanes through " + std::to_string(unnamed_) + " unnamed vertices (" + steps + " of " +
      std::to_string(o_.step_minutes) + " min at " + fixed(o_.speed_mps, 2) + " m/s; the longest " +
      fixed(longest, 1) + " m)");
  std::string robots;
  for (const Robot& r : robots_)
    robots += (robots.empty() ? "" : ", ") + r.name + " at " + places_[r.place].name;
  say("robots: " + std::to_string(robots_.size()) + " (" + robots + "; capacity " +
      std::to_string(*o_.capacity) + ", charge " + std::to_string(*o_.charge) + ", discharge " +
      std::to_string(*o_.discharge) + ")");
  std::vector<std::string> ignored;
  if (level.doors) ignored.push_back(std::to_string(level.doors) + " doors (they open for robots)");
  if (map_.lifts) ignored.push_back(std::to_string(map_.lifts) + " lifts (one level is imported)");
  if (map_.levels.size() > 1)
    ignored.push_back(std::to_string(map_.levels.size() - 1) + " other levels");
  if (level.human_lanes) ignored.push_back(std::to_string(level.human_lanes) + " human lanes");
  if (o_.graph && lanes < level.lanes.size())
    ignored.push_back(std::to_string(level.lanes.size() - lanes) + " lanes of other graphs");
  if (!ignored.empty()) {
    std::string line = "not imported:";
    for (size_t i = 0; i < ignored.size(); ++i) line += (i ? ", " : " ") + ignored[i];
    say(line);
  }
  result_.scenario = scenario_text(level);
  return result_;
}

}  // namespace

ImportOptions import_defaults(ImportOptions o) {
  const int64_t step = std::max<int64_t>(o.step_minutes, 1);
  if (!o.rate) o.rate = 1;
  if (!o.threshold) o.threshold = std::max<int64_t>(steps_of_minutes(12 * int64_t{60}, step), 2);
  if (!o.capacity) o.capacity = std::max<int64_t>(steps_of_minutes(4 * int64_t{60}, step), 2);
  if (!o.charge) o.charge = std::max<int64_t>(*o.capacity / 4, 1);
  if (!o.discharge) o.discharge = 1;
  if (!o.period && 1440 % step == 0) o.period = static_cast<uint32_t>(1440 / step);
  return o;
}

ImportResult import_rmf(const RmfMap& map, const SourceFile& file, const ImportOptions& options) {
  return Importer(map, file, options).run();
}

uint64_t steps_for(double seconds, int64_t step_minutes) {
  const double q = seconds / (60.0 * static_cast<double>(step_minutes));
  const double r = std::round(q);
  const double steps = std::abs(q - r) < 1e-9 ? r : std::ceil(q);
  return static_cast<uint64_t>(std::max(steps, 1.0));
}

}  // namespace recur::formats
