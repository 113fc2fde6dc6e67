// The replanning step and state (replan_state.h). The state file is JSON; it is read with
// yaml-cpp (JSON is YAML's flow style) because yaml-cpp gives every node its line and column,
// so that an unknown robot or a charge out of range is reported where it is written.
#include "recur/scenario/replan_state.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/scenario/simulate.h"
#include "recur/scenario/yaml_location.h"

namespace recur::scenario {

namespace {

// "HH:MM" (00:00 to 23:59) as minutes, or -1.
int64_t clock_minute(const std::string& s) {
  if (s.size() != 5 || s[2] != ':') return -1;
  for (size_t i : {0, 1, 3, 4})
    if (s[i] < '0' || s[i] > '9') return -1;
  const int64_t h = (s[0] - '0') * 10 + (s[1] - '0');
  const int64_t m = (s[3] - '0') * 10 + (s[4] - '0');
  if (h > 23 || m > 59) return -1;
  return h * 60 + m;
}

// A whole decimal number without sign, or -1 (also when it does not fit).
int64_t whole(const std::string& s) {
  if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(s);
}

class StateReader {
 public:
  StateReader(const Scenario& s, const SourceFile& file)
      : s_(s), file_(file), locator_(file.text) {}

  ReplanStateReadResult run(uint32_t step) {
    YAML::Node root;
    try {
      root = YAML::Load(file_.text);
    } catch (const YAML::Exception& e) {
      diag_.error(locator_.at_mark(e.mark), "JSON syntax: " + e.msg);
      return {std::nullopt, diag_};
    }
    if (!root.IsMap()) {
      diag_.error(SourceRange{0, 0},
                  "a state must be a map with the keys robots and rooms, as {\"robots\": "
                  "{\"B1\": {\"place\": \"C1\", \"charge\": 4}}, \"rooms\": {\"R1\": 0}}");
      return {std::nullopt, diag_};
    }
    ReplanState st;
    st.step = step;
    st.place.assign(s_.robots.size(), 0);
    st.charge.assign(s_.robots.size(), 0);
    st.contamination.assign(s_.rooms.size(), 0);
    auto top = fields(root, {"robots", "rooms"}, "in the state");
    for (const char* key : {"robots", "rooms"})
      if (!top.count(key)) diag_.error(SourceRange{0, 0}, std::string("the state has no ") + key);
    if (top.count("robots")) read_robots(top["robots"], st);
    if (top.count("rooms")) read_rooms(top["rooms"], st);
    if (diag_.has_errors()) return {std::nullopt, diag_};
    return {st, diag_};
  }

 private:
  using Entry = std::pair<YAML::Node, YAML::Node>;

  void error(const YAML::Node& n, const std::string& msg) { diag_.error(locator_.at(n), msg); }

  // The entries of `map` whose keys are in `allowed`, each once; errors for the others.
  std::map<std::string, Entry> fields(const YAML::Node& map,
                                      const std::vector<std::string>& allowed,
                                      const std::string& where) {
    std::map<std::string, Entry> out;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node k = it->first;
      const std::string key = k.IsScalar() ? k.Scalar() : "";
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        error(k, "unknown key " + quote(key) + " " + where + did_you_mean(key, allowed));
        continue;
      }
      if (out.count(key)) {
        error(k, "duplicate key " + quote(key) + " " + where);
        continue;
      }
      out.emplace(key, Entry{k, YAML::Node(it->second)});
    }
    return out;
  }

  void read_robots(const Entry& e, ReplanState& st) {
    const YAML::Node& n = e.second;
    if (!n.IsMap()) {
      error(n, "\"robots\" must be a map of robot names to {\"place\": ..., \"charge\": ...}");
      return;
    }
    const std::vector<std::string> names = s_.robot_names();
    std::vector<bool> seen(s_.robots.size(), false);
    std::map<PlaceId, std::string> taken;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      const std::string name = k.IsScalar() ? k.Scalar() : "";
      const auto r = s_.find_robot(name);
      if (!r) {
        error(k, "unknown robot " + quote(name) + did_you_mean(name, names));
        continue;
      }
      if (seen[*r]) {
        error(k, "robot " + quote(name) + " is given twice");
        continue;
      }
      seen[*r] = true;
      if (!v.IsMap()) {
        error(v, "robot " + quote(name) + " must be {\"place\": ..., \"charge\": ...}");
        continue;
      }
      auto f = fields(v, {"place", "charge"}, "of robot " + quote(name));
      for (const char* key : {"place", "charge"})
        if (!f.count(key)) error(k, "robot " + quote(name) + " has no " + key);
      if (f.count("place")) read_place(f["place"].second, *r, taken, st);
      if (f.count("charge")) {
        const YAML::Node& c = f["charge"].second;
        const int64_t charge = c.IsScalar() ? whole(c.Scalar()) : -1;
        const int64_t cap = s_.robots[*r].capacity;
        if (charge < 0 || charge > cap)
          error(c, "the charge of robot " + quote(name) + " must be a whole number in 0.." +
                       std::to_string(cap) + " (its capacity)");
        else
          st.charge[*r] = charge;
      }
    }
    for (size_t r = 0; r < seen.size(); ++r)
      if (!seen[r])
        error(e.first, "the state gives no place and charge for robot " + quote(names[r]));
  }

  void read_place(const YAML::Node& p, uint32_t robot, std::map<PlaceId, std::string>& taken,
                  ReplanState& st) {
    const std::string name = p.IsScalar() ? p.Scalar() : "";
    const auto place = s_.find_place(name);
    if (!place) {
      error(p, "unknown place " + quote(name) + did_you_mean(name, s_.place_names()));
      return;
    }
    if (auto it = taken.find(*place); it != taken.end()) {
      error(p, "robots " + quote(it->second) + " and " + quote(s_.robots[robot].name) +
                   " cannot both be in " + quote(name));
      return;
    }
    taken.emplace(*place, s_.robots[robot].name);
    st.place[robot] = *place;
  }

  void read_rooms(const Entry& e, ReplanState& st) {
    const YAML::Node& n = e.second;
    if (!n.IsMap()) {
      error(n, "\"rooms\" must be a map of room names to contaminations, as {\"R1\": 0}");
      return;
    }
    const std::vector<std::string> names = s_.room_names();
    std::vector<bool> seen(s_.rooms.size(), false);
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      const std::string name = k.IsScalar() ? k.Scalar() : "";
      const auto p = s_.find_place(name);
      if (!p || s_.is_charger(*p)) {
        error(k, (p ? quote(name) + " is a charger, not a room" : "unknown room " + quote(name)) +
                     (p ? std::string() : did_you_mean(name, names)));
        continue;
      }
      const uint32_t j = s_.places[*p].index;
      if (seen[j]) {
        error(k, "room " + quote(name) + " is given twice");
        continue;
      }
      seen[j] = true;
      const int64_t d = v.IsScalar() ? whole(v.Scalar()) : -1;
      if (d < 0)
        error(v, "the contamination of room " + quote(name) + " must be a whole number >= 0");
      else
        st.contamination[j] = std::min(d, s_.rooms[j].threshold);  // counted up to it, as M^sigma
    }
    for (size_t j = 0; j < seen.size(); ++j)
      if (!seen[j]) error(e.first, "the state gives no contamination for room " + quote(names[j]));
  }

  const Scenario& s_;
  const SourceFile& file_;
  YamlLocator locator_;
  Diagnostics diag_;
};

}  // namespace

uint32_t replan_step(const Scenario& s, const std::string& text) {
  const uint32_t T = s.period();
  const std::string grid = "steps of " + std::to_string(s.time.step_minutes) + " min from " +
                           clock_text(s.time.start_minute) + ", " + std::to_string(T) + " of them";
  if (text.rfind("step:", 0) == 0) {
    const int64_t t = whole(text.substr(5));
    if (t < 0)
      throw Error::usage("error: --at " + text + ": expected step:N with a whole number N");
    if (t >= static_cast<int64_t>(T))
      throw Error::usage("error: --at " + text + ": the period has steps 0.." +
                         std::to_string(T - 1));
    return static_cast<uint32_t>(t);
  }
  int64_t m = clock_minute(text);
  if (m < 0)
    throw Error::usage("error: --at " + quote(text) + ": expected a clock time HH:MM or step:N");
  // As in the timetable, a clock time before the start lies on the next day.
  if (m < s.time.start_minute) m += 1440;
  const int64_t offset = m - s.time.start_minute, step = s.time.step_minutes;
  const int64_t t = offset / step;
  if (t >= static_cast<int64_t>(T))
    throw Error::usage("error: --at " + text + " is not in the period (" + grid + ")");
  if (offset % step != 0) {
    const int64_t a = s.time.start_minute + t * step;
    throw Error::usage("error: --at " + text + " is not a step of the period (" + grid +
                       "); the nearest are " + clock_text(a) + " (step:" + std::to_string(t) +
                       ") and " + clock_text(a + step) + " (step:" + std::to_string(t + 1) + ")");
  }
  return static_cast<uint32_t>(t);
}

ReplanState state_reached(const Scenario& s, const Schedule& schedule, uint32_t step) {
  RECUR_REQUIRE(step <= s.period(), "replanning step within the period");
  const Trace tr = run(s, schedule, resolve_omega(s, schedule));
  ReplanState st;
  st.step = step;
  st.place = tr.position[step];
  st.charge = tr.charge[step];
  st.contamination = tr.contamination[step];
  return st;
}

ReplanStateReadResult read_replan_state(const Scenario& s, const SourceFile& file, uint32_t step) {
  return StateReader(s, file).run(step);
}

}  // namespace recur::scenario
