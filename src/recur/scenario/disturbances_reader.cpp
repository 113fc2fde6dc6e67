// Reads `disturbances:` (docs/robustness.md, "The section"): rooms (extra contamination,
// when, overrun), moves (delay) and robots (fail, down). Probabilities are plain decimals in
// [0, 1]; a distribution is a map from non-negative integers to probabilities adding up to 1.
#include "recur/scenario/disturbances_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "recur/base/edit_distance.h"
#include "recur/scenario/yaml_location.h"

namespace recur::scenario {

namespace {

class SectionReader {
 public:
  SectionReader(Scenario& s, const NodeLocator& at, Diagnostics& diag)
      : s_(s), at_(at), diag_(diag) {}

  void read(const YAML::Node& key, const YAML::Node& n) {
    Disturbances& d = s_.disturbances;
    d.present = true;
    d.where = at_(key);
    d.rooms.assign(s_.rooms.size(), RoomDisturbance{});
    d.robots.assign(s_.robots.size(), RobotFailure{});
    if (n.IsNull()) return;  // an empty section: the nominal day
    if (!n.IsMap()) {
      error(n,
            "\"disturbances\" must be a map with the keys rooms, moves and robots, as "
            "moves: {delay: 0.1}");
      return;
    }
    auto f = fields(n, {"rooms", "moves", "robots"}, "in disturbances");
    if (f.count("rooms")) read_rooms(f["rooms"].second);
    if (f.count("moves")) read_moves(f["moves"].second);
    if (f.count("robots")) read_robots(f["robots"].second);
  }

 private:
  void error(const YAML::Node& n, const std::string& msg) { diag_.error(at_(n), msg); }

  YamlFields fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                    const std::string& where) {
    return known_fields(map, allowed, where, at_, diag_);
  }

  std::optional<double> probability(const YAML::Node& n, const std::string& what) {
    if (auto v = scalar_number(n)) {
      if (*v >= 0 && *v <= 1) return v;
      error(n, what + " must lie in [0, 1], not " + n.Scalar());
      return std::nullopt;
    }
    error(n, what + " must be a probability, not " + shown(n));
    return std::nullopt;
  }

  std::optional<int64_t> integer(const YAML::Node& n, const std::string& what) {
    if (auto v = scalar_integer(n)) return v;
    error(n, what + " must be an integer, not " + shown(n));
    return std::nullopt;
  }

  // {0: 0.7, 1: 0.2, 2: 0.1}: values in [0, max_value], probabilities adding up to 1.
  std::optional<IntDistribution> distribution(const YAML::Node& n, const std::string& what,
                                              int64_t max_value, const std::string& why_max) {
    if (!n.IsMap() || n.size() == 0) {
      error(n, what + " must be a map from values to probabilities, as {0: 0.9, 1: 0.1}");
      return std::nullopt;
    }
    IntDistribution out;
    bool ok = true;
    double sum = 0;
    std::set<int64_t> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      auto v = integer(it->first, "a value of " + what);
      auto p = probability(it->second, "the probability of a value of " + what);
      if (!v || !p) {
        ok = false;
        continue;
      }
      if (*v < 0 || *v > max_value) {
        error(it->first, "a value of " + what + " must lie in [0, " + std::to_string(max_value) +
                             "] (" + why_max + "), not " + std::to_string(*v));
        ok = false;
        continue;
      }
      if (!seen.insert(*v).second) {
        error(it->first, "duplicate value " + std::to_string(*v) + " in " + what);
        ok = false;
        continue;
      }
      sum += *p;
      if (*p > 0) out.outcomes.emplace_back(*v, *p);
    }
    if (!ok) return std::nullopt;
    if (std::fabs(sum - 1) > 1e-9) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.12g", sum);
      error(n, "the probabilities of " + what + " must add up to 1, not " + buf);
      return std::nullopt;
    }
    std::sort(out.outcomes.begin(), out.outcomes.end());
    return out;
  }

  void read_rooms(const YAML::Node& n) {
    if (!n.IsMap()) {
      error(n,
            "\"rooms\" in disturbances must be a map of room names to their disturbances, "
            "as R1: {extra: {0: 0.9, 1: 0.1}}");
      return;
    }
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first, v = it->second;
      const std::string nm = k.IsScalar() ? k.Scalar() : "";
      auto p = nm.empty() ? std::nullopt : s_.find_place(nm);
      if (!p || s_.is_charger(*p)) {
        error(k,
              "unknown room " + shown(k) + " in disturbances" +
                  (nm.empty() || diag_.full() ? std::string() : did_you_mean(nm, s_.room_names())));
        continue;
      }
      if (!seen.insert(nm).second) {
        error(k, "duplicate room " + quote(nm) + " in disturbances");
        continue;
      }
      RoomDisturbance& rd = s_.disturbances.rooms[s_.places[*p].index];
      const Room& room = s_.rooms[s_.places[*p].index];
      if (!v.IsMap()) {
        error(v, "the disturbances of room " + quote(nm) +
                     " must be a map, as {extra: {0: 0.9, 1: 0.1}, overrun: {0: 0.8, 1: 0.2}}");
        continue;
      }
      auto f = fields(v, {"extra", "when", "overrun"}, "in the disturbances of room " + quote(nm));
      if (f.count("extra")) {
        // Extra contamination is in the file's units; the room counts in 1/unit of them.
        if (auto d = distribution(f["extra"].second, "\"extra\" of room " + quote(nm),
                                  room.threshold / room.unit, "up to the room's threshold")) {
          rd.extra = *d;
          for (auto& o : rd.extra.outcomes) o.first *= room.unit;
        }
      }
      if (f.count("when")) {
        const YAML::Node& w = f["when"].second;
        if (w.IsScalar() && w.Scalar() == "always")
          rd.extra_in_use_only = false;
        else if (w.IsScalar() && w.Scalar() == "in-use")
          rd.extra_in_use_only = true;
        else
          error(w, "\"when\" of room " + quote(nm) + " must be always or in-use, not " + shown(w));
        if (!f.count("extra"))
          error(w, "\"when\" of room " + quote(nm) + " needs an \"extra\" distribution");
      }
      if (f.count("overrun")) {
        if (room.windows.empty())
          error(f["overrun"].second,
                "room " + quote(nm) + " has no use windows in the timetable, so none can overrun");
        else if (auto d = distribution(f["overrun"].second, "\"overrun\" of room " + quote(nm),
                                       s_.time.period, "up to the period"))
          rd.overrun = *d;
      }
    }
  }

  void read_moves(const YAML::Node& n) {
    if (!n.IsMap()) {
      error(n, "\"moves\" in disturbances must be a map, as {delay: 0.1}");
      return;
    }
    auto f = fields(n, {"delay"}, "in the disturbances of moves");
    if (f.count("delay")) {
      if (auto p = probability(f["delay"].second, "\"delay\" of moves"))
        s_.disturbances.move_delay = *p;
    }
  }

  void read_robots(const YAML::Node& n) {
    if (!n.IsMap()) {
      error(n,
            "\"robots\" in disturbances must be a map of robot names to their failures, as "
            "B1: {fail: 0.01, down: 3}");
      return;
    }
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first, v = it->second;
      const std::string nm = k.IsScalar() ? k.Scalar() : "";
      auto r = nm.empty() ? std::nullopt : s_.find_robot(nm);
      if (!r) {
        error(k, "unknown robot " + shown(k) + " in disturbances" +
                     (nm.empty() || diag_.full() ? std::string()
                                                 : did_you_mean(nm, s_.robot_names())));
        continue;
      }
      if (!seen.insert(nm).second) {
        error(k, "duplicate robot " + quote(nm) + " in disturbances");
        continue;
      }
      if (!v.IsMap()) {
        error(v, "the failures of robot " + quote(nm) + " must be a map, as {fail: 0.01, down: 3}");
        continue;
      }
      RobotFailure& rf = s_.disturbances.robots[*r];
      auto f = fields(v, {"fail", "down"}, "in the failures of robot " + quote(nm));
      if (!f.count("fail")) {
        error(k, "the failures of robot " + quote(nm) + " need \"fail\" (a probability per step)");
      } else if (auto p = probability(f["fail"].second, "\"fail\" of robot " + quote(nm))) {
        rf.probability = *p;
      }
      if (!f.count("down")) {
        error(k, "the failures of robot " + quote(nm) +
                     " need \"down\" (steps it stays down, or day)");
        continue;
      }
      const YAML::Node& d = f["down"].second;
      if (d.IsScalar() && d.Scalar() == "day") {
        rf.down_steps.reset();
      } else if (const auto x = scalar_integer(d); !x) {
        error(d, "\"down\" of robot " + quote(nm) + " must be a number of steps or day, not " +
                     shown(d));
      } else if (*x < 1 || *x > s_.time.period) {
        error(d, "\"down\" of robot " + quote(nm) + " must lie in [1, " +
                     std::to_string(s_.time.period) + "] (up to the period; or day), not " +
                     d.Scalar());
      } else {
        rf.down_steps = static_cast<uint32_t>(*x);
      }
    }
  }

  Scenario& s_;
  const NodeLocator& at_;
  Diagnostics& diag_;
};

}  // namespace

void read_disturbances(const YAML::Node& key, const YAML::Node& n, Scenario& s,
                       const NodeLocator& at, Diagnostics& diag) {
  SectionReader(s, at, diag).read(key, n);
}

}  // namespace recur::scenario
