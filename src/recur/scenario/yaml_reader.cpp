// The scenario reader. yaml-cpp gives the tree and every node's Mark (0-based line and
// column); this file checks the tree against format 1 in one pass per section, collecting as
// many diagnostics as it can, then checks the domain rules (reachability, chargers per
// robot) on the names it managed to resolve. Messages are part of the contract and
// pinned by tests/unit/scenario/yaml_reader_test.cpp.
#include "recur/scenario/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "recur/base/edit_distance.h"
#include "recur/scenario/disturbances_reader.h"
#include "recur/scenario/format_number.h"
#include "recur/scenario/travel.h"
#include "recur/scenario/units.h"
#include "recur/scenario/yaml_location.h"

namespace recur::scenario {

namespace {

constexpr int64_t kWeekMinutes = int64_t{7} * 24 * 60;
constexpr const char* kWeekdays[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};

// "mon" -> 0 ... "sun" -> 6.
std::optional<int> weekday(const std::string& s) {
  for (int d = 0; d < 7; ++d)
    if (s == kWeekdays[d]) return d;
  return std::nullopt;
}

// The offset of the "---" that starts a second document, or npos. YAML::Load reads the first
// document and silently drops the rest, and YAML::LoadAll, which would count them, loops
// forever on some inputs with NUL bytes (yaml-cpp 0.7, found by tests/fuzz). A "---" at the
// start of a line is always a document marker (YAML forbids it inside scalars), so the first
// one after some content begins a second document, as does content after a "..." (the end
// of a document).
size_t second_document(const std::string& text) {
  auto marker = [](std::string_view ln, std::string_view m) {
    return ln.substr(0, 3) == m &&
           (ln.size() == 3 || ln[3] == ' ' || ln[3] == '\t' || ln[3] == '\r');
  };
  bool content = false, ended = false;
  for (size_t pos = 0; pos < text.size();) {
    size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view ln(text.data() + pos, end - pos);
    if (marker(ln, "---")) {
      if (content) return pos;
      ln.remove_prefix(3);
    } else if (marker(ln, "...")) {
      ended = content;
      ln.remove_prefix(3);
    }
    size_t first = ln.find_first_not_of(" \t\r");
    if (first != std::string_view::npos && ln[first] != '#' && ln[first] != '%') {
      if (ended) return pos;
      content = true;
    }
    pos = end + 1;
  }
  return std::string::npos;
}

class Reader {
 public:
  explicit Reader(const SourceFile& file) : file_(file), locator_(file.text) {}

  ReadResult run();

 private:
  SourceRange at_mark(const YAML::Mark& m) const { return locator_.at_mark(m); }
  // yaml-cpp marks an empty value ("capacity:" and nothing after it) at the next token, often
  // on a later line; entries() remembers such values, which are then located at their key.
  SourceRange at(const YAML::Node& n) const {
    if (n.IsNull())
      for (const auto& [v, key] : empty_values_)
        if (v.is(n)) return at_mark(key);
    return at_mark(n.Mark());
  }
  void error(SourceRange r, std::string msg) { diag_.error(r, std::move(msg)); }
  void error(const YAML::Node& n, std::string msg) { error(at(n), std::move(msg)); }

  // A map's entries, in file order, as (key node, value node).
  using Entries = std::vector<std::pair<YAML::Node, YAML::Node>>;
  Entries entries(const YAML::Node& map) {
    Entries out;
    for (auto it = map.begin(); it != map.end(); ++it) {
      out.emplace_back(it->first, it->second);
      if (it->second.IsNull()) empty_values_.emplace_back(it->second, it->first.Mark());
    }
    return out;
  }

  // Checks that `map` only has keys from `allowed` (each at most once) and returns the
  // value of each known key.
  YamlFields fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                    const std::string& where) {
    entries(map);  // places its empty values (see at())
    return known_fields(
        map, allowed, where, [this](const YAML::Node& n) { return at(n); }, diag_);
  }

  bool is_map(const YAML::Node& n, const std::string& what) {
    if (n.IsMap()) return true;
    error(n, what + " must be a map");
    return false;
  }

  std::optional<int64_t> integer(const YAML::Node& n, const std::string& what) {
    if (auto v = scalar_integer(n)) return v;
    error(n, what + " must be an integer, not " + shown(n));
    return std::nullopt;
  }

  // The models hold these values in PRISM's 32-bit integers, with sums such as charge plus
  // charge rate and contamination plus rate: 10^9 leaves room for one addition.
  static constexpr int64_t kMaxValue = 1000000000;
  bool small_enough(const YAML::Node& n, const std::string& what, int64_t v) {
    if (v <= kMaxValue) return true;
    error(n, what + " must be at most " + std::to_string(kMaxValue) +
                 " (the models use PRISM's 32-bit integers), not " + std::to_string(v));
    return false;
  }

  std::optional<double> number(const YAML::Node& n, const std::string& what) {
    if (auto v = scalar_number(n)) return v;
    error(n, what + " must be a number, not " + shown(n));
    return std::nullopt;
  }

  std::optional<std::string> name(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar() && !n.Scalar().empty()) return n.Scalar();
    error(n, what + " must be a name, not " + shown(n));
    return std::nullopt;
  }

  // A defined name (scenario, charger, room, robot) must pass name_problem().
  // `what` as for name(); `whose` starts the message ("a room", "the scenario's").
  std::optional<std::string> defined_name(const YAML::Node& n, const std::string& what,
                                          const std::string& whose) {
    auto nm = name(n, what);
    if (!nm) return nm;
    const std::string problem = name_problem(*nm);
    if (problem.empty()) return nm;
    error(n, whose + " name " + problem);
    return std::nullopt;
  }

  // "auto" or an integer.
  std::optional<std::optional<int64_t>> omega(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar() && n.Scalar() == "auto") return std::optional<int64_t>{};
    if (auto v = scalar_integer(n)) return std::optional<int64_t>{*v};
    error(n, what + " must be an integer or auto, not " + shown(n));
    return std::nullopt;
  }

  // "30m", "1h", "90m": minutes.
  std::optional<int64_t> duration(const YAML::Node& n) {
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      if (s.size() >= 2 && (s.back() == 'm' || s.back() == 'h')) {
        int64_t v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size() - 1, v);
        if (ec == std::errc() && p == s.data() + s.size() - 1 && v > 0 && v < 100000)
          return s.back() == 'h' ? v * 60 : v;
      }
    }
    error(n, "malformed duration " + shown(n) + ": expected Nm or Nh, as 30m or 1h");
    return std::nullopt;
  }

  // "HH:MM" (00:00 to 24:00) as minutes; nullopt when malformed.
  static std::optional<int64_t> clock(const std::string& s) {
    if (s.size() != 5 || s[2] != ':') return std::nullopt;
    for (size_t i : {0, 1, 3, 4})
      if (s[i] < '0' || s[i] > '9') return std::nullopt;
    int64_t h = (s[0] - '0') * 10 + (s[1] - '0');
    int64_t m = (s[3] - '0') * 10 + (s[4] - '0');
    if (m > 59 || h > 24 || (h == 24 && m != 0)) return std::nullopt;
    return h * 60 + m;
  }

  void read_time(const YAML::Node& n);
  void read_building(const YAML::Node& n);
  void read_rooms(const YAML::Node& n);
  void read_doors(const YAML::Node& n);
  void read_robots(const YAML::Node& n);
  void read_timetable(const YAML::Node& n);
  std::optional<std::pair<int64_t, int64_t>> window_clock(const YAML::Node& w);
  void place_window(Room& room, const YAML::Node& w, const std::string& text, int64_t wa,
                    int64_t wb);
  void read_windows(Room& room, const YAML::Node& v);
  void read_weekdays(Room& room, const YAML::Node& v);
  void read_synthesis(const YAML::Node& n);
  void resolve_travel();
  void scale_batteries();
  void check_reachability();

  // An amount: an integer (a negative one too, for the caller's message), a decimal, and
  // when `per` a rate per hour ("0.5/h") or per step ("2/step"), as units.h.
  std::optional<Quantity> amount(const YAML::Node& n, const std::string& what, bool per) {
    if (auto v = scalar_integer(n)) return Quantity{{*v, 1}};
    if (n.IsScalar())
      if (auto q = parse_quantity(n.Scalar(), per)) return q;
    error(n, what + " must be " +
                 (per ? "a number per step, as 2 or 0.5, or per hour, as 0.5/h"
                      : "a number, as 8 or 2.5") +
                 ", not " + shown(n));
    return std::nullopt;
  }

  // An amount per step: a rate per hour times the step; nullopt with an error otherwise.
  std::optional<Fraction> amount_per_step(const YAML::Node& n, const std::string& what) {
    auto q = amount(n, what, true);
    if (!q) return std::nullopt;
    auto f = per_step(*q, s_.time.step_minutes);
    if (!f) error(n, what + " is too large");
    return f;
  }

  // A positive number ("speed", a door's "length"); nullopt with an error otherwise.
  std::optional<double> positive_number(const YAML::Node& n, const std::string& what) {
    auto d = number(n, what);
    if (d && *d <= 0) {
      error(n, what + " must be positive, not " + n.Scalar());
      return std::nullopt;
    }
    return d;
  }

  // Registers a place name; false (with an error) when it is taken.
  bool claim_place(const std::string& nm, const YAML::Node& where) {
    auto it = place_seen_.find(nm);
    if (it != place_seen_.end()) {
      error(where, "duplicate name " + quote(nm) + " (first defined at line " +
                       std::to_string(line_col(file_.text, it->second.begin).line) + ")");
      return false;
    }
    place_seen_.emplace(nm, at(where));
    return true;
  }

  const SourceFile& file_;
  YamlLocator locator_;
  Diagnostics diag_;
  Scenario s_;
  std::map<std::string, SourceRange> place_seen_;
  std::vector<std::pair<YAML::Node, YAML::Mark>> empty_values_;  // see at()
  bool building_ok_ = false;  // places indexed: doors, robots and timetable may refer to them
  bool time_ok_ = true;
  YAML::Node rooms_key_;
  YAML::Node robots_key_;
  // Doors given by a length: their steps need the robots' speeds, read later.
  struct LengthDoor {
    PlaceId a = 0, b = 0;  // as written
    double length = 0;
    YAML::Node node;
  };
  std::vector<LengthDoor> length_doors_;
  std::optional<int> start_day_;  // time.start_day: 0 = Monday
  // A robot's battery values as the file gave them (per step), until scale_batteries().
  struct BatteryValues {
    Fraction capacity{1, 1}, charge{1, 1}, discharge{1, 1};
    std::optional<std::optional<int64_t>> omega;
    YAML::Node omega_node;
  };
  std::vector<BatteryValues> batteries_;  // by robot, in s_.robots order
  // Doors given a number of steps (index into s_.travels) and the nodes to locate them.
  std::vector<YAML::Node> travel_nodes_;
  static constexpr uint64_t kMaxTravelSteps = 1000;
};

ReadResult Reader::run() {
  // YAML allows tab, line feed and carriage return among the control characters; yaml-cpp
  // takes the others for something else (a NUL byte gives "unknown escape character").
  for (uint32_t i = 0; i < file_.text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(file_.text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      error(SourceRange{i, i + 1}, std::string("unexpected control character ") + hex +
                                       " (YAML allows tab, line feed and carriage return only)");
      return {std::nullopt, diag_};
    }
  }
  const std::optional<YAML::Node> loaded = load_yaml(file_.text, locator_, diag_);
  if (!loaded) return {std::nullopt, diag_};
  const YAML::Node& root = *loaded;
  if (size_t second = second_document(file_.text); second != std::string::npos) {
    error(SourceRange{static_cast<uint32_t>(second), static_cast<uint32_t>(second) + 1},
          "a scenario file holds one YAML document, and a second one starts here");
    return {std::nullopt, diag_};
  }
  if (!root.IsMap()) {
    error(SourceRange{0, 0},
          "a scenario must be a map with the keys format, time, building, "
          "robots (and optionally name, timetable, synthesis)");
    return {std::nullopt, diag_};
  }
  static const std::vector<std::string> kTop = {"format", "name",      "time",      "building",
                                                "robots", "timetable", "synthesis", "disturbances"};
  auto f = fields(root, kTop, "in the scenario");
  if (!f.count("format")) {
    error(SourceRange{0, 0}, "missing \"format: 1\" (the version of the scenario format)");
  } else {
    const YAML::Node& v = f["format"].second;
    if (!(v.IsScalar() && v.Scalar() == "1"))
      error(v, "unsupported format " + shown(v) + ": this recur reads format 1");
  }
  if (f.count("name")) {
    if (auto nm = defined_name(f["name"].second, "\"name\"", "the scenario's")) s_.name = *nm;
  }
  if (f.count("time")) read_time(f["time"].second);
  if (!f.count("building")) {
    error(SourceRange{0, 0}, "missing \"building\" (chargers, rooms and doors)");
  } else {
    read_building(f["building"].second);
  }
  if (!f.count("robots")) {
    error(SourceRange{0, 0}, "missing \"robots\" (at least one robot)");
  } else if (building_ok_) {
    robots_key_ = f["robots"].first;
    read_robots(f["robots"].second);
  }
  if (building_ok_) resolve_travel();
  if (f.count("timetable") && building_ok_ && time_ok_) read_timetable(f["timetable"].second);
  if (f.count("synthesis")) read_synthesis(f["synthesis"].second);
  if (building_ok_) check_reachability();
  // Disturbances name rooms, robots and windows: only once those are read.
  if (f.count("disturbances") && building_ok_ && time_ok_)
    read_disturbances(
        f["disturbances"].first, f["disturbances"].second, s_,
        [this](const YAML::Node& x) { return at(x); }, diag_);
  for (auto& r : s_.rooms) {
    if (!r.pr_given) r.pr = static_cast<double>(r.rate) / static_cast<double>(r.threshold);
  }
  // The rooms' pr need not add up to at most 1 here: only M (the grid method, recur model)
  // needs a distribution, and it says so (generate.h, pr_distribution_error).
  if (diag_.has_errors()) return {std::nullopt, diag_};
  return {std::move(s_), diag_};
}

void Reader::read_time(const YAML::Node& n) {
  if (!is_map(n, "\"time\"")) {
    time_ok_ = false;
    return;
  }
  auto f = fields(n, {"step", "period", "start", "speed", "start_day"}, "in time");
  if (f.count("start_day")) {
    const YAML::Node& v = f["start_day"].second;
    start_day_ = v.IsScalar() ? weekday(v.Scalar()) : std::nullopt;
    if (!start_day_)
      error(v, "unknown weekday " + shown(v) + ": expected mon, tue, wed, thu, fri, sat or sun");
    s_.time.start_day = start_day_;
  }
  if (f.count("speed")) {
    if (auto v = positive_number(f["speed"].second, "\"speed\" (m/s) in time")) s_.time.speed = *v;
  }
  if (f.count("step")) {
    if (auto d = duration(f["step"].second))
      s_.time.step_minutes = *d;
    else
      time_ok_ = false;
  }
  if (f.count("period")) {
    const YAML::Node& v = f["period"].second;
    if (auto p = integer(v, "\"period\"")) {
      if (*p < 2) {
        error(v, "the period T must be at least 2 steps, not " + std::to_string(*p));
        time_ok_ = false;
      } else if (*p > 100000) {
        error(v, "the period T must be at most 100000 steps, not " + std::to_string(*p));
        time_ok_ = false;
      } else {
        s_.time.period = static_cast<uint32_t>(*p);
      }
    } else {
      time_ok_ = false;
    }
  }
  if (f.count("start")) {
    const YAML::Node& v = f["start"].second;
    std::optional<int64_t> m = v.IsScalar() ? clock(v.Scalar()) : std::nullopt;
    if (!m || *m >= 1440) {
      error(v, "malformed time " + shown(v) + ": expected HH:MM, as \"06:30\"");
      time_ok_ = false;
    } else {
      s_.time.start_minute = *m;
    }
  }
}

void Reader::read_building(const YAML::Node& n) {
  if (!is_map(n, "\"building\"")) return;
  auto f = fields(n, {"chargers", "rooms", "doors"}, "in building");
  bool ok = true;
  if (!f.count("chargers")) {
    error(n, "missing \"chargers\" in building (a list of charger names)");
    ok = false;
  } else {
    const YAML::Node& v = f["chargers"].second;
    if (!v.IsSequence()) {
      error(v, "\"chargers\" must be a list of names, as [C1, C2]");
      ok = false;
    } else {
      for (const YAML::Node& c : v) {
        auto nm = defined_name(c, "a charger", "a charger");
        if (!nm) {
          ok = false;
          continue;
        }
        if (!claim_place(*nm, c)) continue;
        s_.chargers.push_back({*nm, 0, at(c)});
      }
      if (s_.chargers.empty()) {
        error(v, "a building needs at least one charger");
        ok = false;
      }
    }
  }
  if (!f.count("rooms")) {
    error(n, "missing \"rooms\" in building (a map of room names to their settings)");
    ok = false;
  } else {
    rooms_key_ = f["rooms"].first;
    s_.rooms_where = at(rooms_key_);
    read_rooms(f["rooms"].second);
    if (s_.rooms.empty()) ok = false;
  }
  if (!ok) return;
  index_places(s_);
  building_ok_ = true;
  if (f.count("doors")) read_doors(f["doors"].second);
}

void Reader::read_rooms(const YAML::Node& n) {
  if (!n.IsMap()) {
    error(n, "\"rooms\" must be a map of room names to their settings, as R1: {threshold: 12}");
    return;
  }
  if (n.size() == 0) {
    error(n, "a building needs at least one room");
    return;
  }
  static const std::vector<std::string> kRoom = {"rate", "threshold", "pr", "omega"};
  for (auto& [k, v] : entries(n)) {
    auto nm = defined_name(k, "a room", "a room");
    if (!nm) continue;
    if (!claim_place(*nm, k)) continue;
    Room r;
    r.name = *nm;
    r.where = at(k);
    const std::string ctx = "of room " + quote(r.name);
    if (!v.IsMap()) {
      error(v, "room " + quote(r.name) + " must be a map, as {rate: 1, threshold: 12}");
      s_.rooms.push_back(r);
      continue;
    }
    auto f = fields(v, kRoom, "in room " + quote(r.name));
    // Rate and threshold as exact fractions; then one factor per room makes both integers.
    Fraction rate{1, 1}, threshold{1, 1};
    bool values_ok = true;
    const YAML::Node* rate_node = nullptr;
    if (f.count("rate")) {
      const YAML::Node& x = f["rate"].second;
      rate_node = &x;
      if (auto q = amount_per_step(x, "\"rate\" " + ctx)) {
        if (q->num < 0) {
          error(x, "\"rate\" " + ctx + " must not be negative, not " + x.Scalar());
          values_ok = false;
        } else {
          rate = *q;
        }
      } else {
        values_ok = false;
      }
    }
    if (!f.count("threshold")) {
      error(k, "room " + quote(r.name) + " needs a \"threshold\"");
    } else {
      const YAML::Node& x = f["threshold"].second;
      if (auto q = amount(x, "\"threshold\" " + ctx, false)) {
        if (q->value.den == 1 && q->value.num < 1) {
          error(x, "\"threshold\" " + ctx + " must be at least 1, not " + x.Scalar());
          values_ok = false;
        } else if (q->value.num <= 0) {
          error(x, "\"threshold\" " + ctx + " must be positive, not " + x.Scalar());
          values_ok = false;
        } else {
          threshold = q->value;
        }
      } else {
        values_ok = false;
      }
      if (values_ok && rate.den == 1 && threshold.den == 1) {  // the house format
        if (rate_node && small_enough(*rate_node, "\"rate\" " + ctx, rate.num)) r.rate = rate.num;
        if (!rate_node) r.rate = rate.num;
        if (small_enough(x, "\"threshold\" " + ctx, threshold.num)) r.threshold = threshold.num;
      } else if (values_ok) {
        const std::optional<int64_t> unit = lcm_within(rate.den, threshold.den, kMaxValue);
        const std::optional<int64_t> rt = unit ? scaled(rate, *unit, kMaxValue) : std::nullopt;
        const std::optional<int64_t> th = unit ? scaled(threshold, *unit, kMaxValue) : std::nullopt;
        if (!rt || !th) {
          error(rate_node && rate.den > 1 ? *rate_node : x,
                "room " + quote(r.name) + ": rate " + fraction_text(rate) +
                    " per step and threshold " + fraction_text(threshold) +
                    " have no common unit that keeps both within " + std::to_string(kMaxValue) +
                    " (the models use PRISM's 32-bit integers)");
        } else {
          r.unit = *unit;
          r.rate = *rt;
          r.threshold = *th;
        }
      }
    }
    if (f.count("pr")) {
      const YAML::Node& x = f["pr"].second;
      if (auto d = number(x, "\"pr\" " + ctx)) {
        if (*d < 0 || *d > 1) {
          error(x, "\"pr\" " + ctx + " must lie in [0, 1], not " + x.Scalar());
        } else {
          r.pr = *d;
          r.pr_given = true;
        }
      }
    }
    if (f.count("omega")) {
      const YAML::Node& x = f["omega"].second;
      if (auto o = omega(x, "\"omega\" " + ctx)) {
        // In the file's units; the room's unit scales it with the threshold.
        if (*o && (**o < 0 || **o > (r.threshold - 1) / r.unit))
          error(x, "\"omega\" " + ctx + " must lie in [0, " +
                       std::to_string((r.threshold - 1) / r.unit) +
                       "] (below the threshold), not " + std::to_string(**o));
        else
          r.omega = *o ? std::optional<int64_t>(**o * r.unit) : std::nullopt;
      }
    }
    s_.rooms.push_back(r);
  }
}

void Reader::read_doors(const YAML::Node& n) {
  if (!n.IsSequence()) {
    error(n, "\"doors\" must be a list of pairs of places, as [[C1, R1], [R1, R2]]");
    return;
  }
  std::set<std::pair<PlaceId, PlaceId>> seen;
  for (const YAML::Node& d : n) {
    if (!d.IsSequence() || d.size() < 2 || d.size() > 3) {
      error(d,
            "a door must name the two places it joins, as [R1, R2], and may give its "
            "travel time, as [R1, R2, 3] (steps) or [R1, R2, {length: 12.5}] (metres)");
      continue;
    }
    std::optional<PlaceId> ends[2];
    for (size_t i = 0; i < 2; ++i) {
      auto nm = name(d[i], "a door's end");
      if (!nm) continue;
      ends[i] = s_.find_place(*nm);
      if (!ends[i])
        error(d[i], "door to nowhere: unknown place " + quote(*nm) +
                        (diag_.full() ? std::string() : did_you_mean(*nm, s_.place_names())));
    }
    // The travel time: a whole number of steps, or a length for the robots' speed.
    uint64_t steps = 1;
    std::optional<double> length;
    if (d.size() == 3) {
      const YAML::Node& x = d[2];
      if (x.IsMap()) {
        auto f = fields(x, {"length"}, "in a door");
        if (!f.count("length"))
          error(x, "a door's travel map needs a \"length\" in metres, as {length: 12.5}");
        else
          length = positive_number(f["length"].second, "a door's \"length\" (metres)");
        if (!length) continue;
      } else {
        auto i = integer(x, "a door's travel time (steps)");
        if (!i) continue;
        if (*i < 1 || static_cast<uint64_t>(*i) > kMaxTravelSteps) {
          error(x, "a door's travel time must lie in [1, " + std::to_string(kMaxTravelSteps) +
                       "] steps, not " + std::to_string(*i));
          continue;
        }
        steps = static_cast<uint64_t>(*i);
      }
    }
    if (!ends[0] || !ends[1]) continue;
    if (*ends[0] == *ends[1]) {
      error(d, "a door must join two different places, not " + quote(s_.places[*ends[0]].name) +
                   " with itself (a robot may always stay where it is)");
      continue;
    }
    PlaceId a = std::min(*ends[0], *ends[1]), b = std::max(*ends[0], *ends[1]);
    if (!seen.insert({a, b}).second) {
      error(d, "duplicate door between " + quote(s_.places[*ends[0]].name) + " and " +
                   quote(s_.places[*ends[1]].name));
      continue;
    }
    if (length) {
      length_doors_.push_back({*ends[0], *ends[1], *length, d});
      continue;
    }
    if (d.size() == 3) {
      s_.travels.push_back({s_.places[*ends[0]].name,
                            s_.places[*ends[1]].name,
                            static_cast<uint32_t>(steps),
                            "given",
                            {},
                            at(d)});
      travel_nodes_.push_back(d);
    }
    if (steps == 1) s_.doors.push_back({a, b});
  }
}

void Reader::read_robots(const YAML::Node& n) {
  if (!n.IsMap() || n.size() == 0) {
    error(n,
          "\"robots\" must be a map of robot names to their settings, as "
          "B1: {start: C1, capacity: 8, charge: 2}");
    return;
  }
  static const std::vector<std::string> kRobot = {"start",     "capacity", "charge",
                                                  "discharge", "omega",    "speed"};
  // The cause first: with more robots than chargers, some robot's start must clash.
  if (n.size() > s_.chargers.size())
    error(robots_key_, std::to_string(n.size()) + " robots but only " +
                           std::to_string(s_.chargers.size()) + " charger" +
                           (s_.chargers.size() == 1 ? "" : "s") +
                           ": every robot needs a charger of its own");
  std::map<std::string, SourceRange> seen;
  std::map<PlaceId, std::string> on_charger;
  for (auto& [k, v] : entries(n)) {
    auto nm = defined_name(k, "a robot", "a robot");
    if (!nm) continue;
    if (auto it = seen.find(*nm); it != seen.end()) {
      error(k, "duplicate name " + quote(*nm) + " (first defined at line " +
                   std::to_string(line_col(file_.text, it->second.begin).line) + ")");
      continue;
    }
    seen.emplace(*nm, at(k));
    Robot r;
    r.name = *nm;
    r.where = at(k);
    const std::string ctx = "of robot " + quote(r.name);
    if (!v.IsMap()) {
      error(v, "robot " + quote(r.name) + " must be a map, as {start: C1, capacity: 8, charge: 2}");
      continue;
    }
    auto f = fields(v, kRobot, "in robot " + quote(r.name));
    if (!f.count("start")) {
      error(k, "robot " + quote(r.name) + " needs a \"start\" charger");
    } else {
      const YAML::Node& x = f["start"].second;
      if (auto pn = name(x, "\"start\" " + ctx)) {
        auto p = s_.find_place(*pn);
        if (!p) {
          error(x, "unknown charger " + quote(*pn) +
                       (diag_.full() ? std::string() : did_you_mean(*pn, s_.charger_names())));
        } else if (!s_.is_charger(*p)) {
          error(x, "robot " + quote(r.name) + " must start on a charger, and " + quote(*pn) +
                       " is a room");
        } else if (auto o = on_charger.find(*p); o != on_charger.end()) {
          error(x, "robots " + quote(o->second) + " and " + quote(r.name) +
                       " both start on charger " + quote(*pn));
        } else {
          on_charger.emplace(*p, r.name);
          r.start = *p;
        }
      }
    }
    // clang before 16 cannot capture a structured binding in a lambda (the fuzz build).
    const YAML::Node& robot_key = k;
    // Capacity, charge and discharge as exact fractions per step; scale_batteries() makes
    // them integers with one factor for all robots.
    BatteryValues bv;
    auto positive = [&](const char* key, Fraction& out, bool required, bool per) {
      if (!f.count(key)) {
        if (required) error(robot_key, "robot " + quote(r.name) + " needs a \"" + key + "\"");
        return;
      }
      const YAML::Node& x = f[key].second;
      const std::string what = std::string("\"") + key + "\" " + ctx;
      std::optional<Fraction> q;
      if (per) {
        q = amount_per_step(x, what);
      } else if (auto a = amount(x, what, false)) {
        q = a->value;
      }
      if (!q) return;
      if (q->num <= 0)
        error(x, what + " must be positive, not " + x.Scalar());
      else if (q->den > 1 || small_enough(x, what, q->num))
        out = *q;
    };
    positive("capacity", bv.capacity, true, false);
    positive("charge", bv.charge, true, true);
    positive("discharge", bv.discharge, false, true);
    if (f.count("omega")) {
      const YAML::Node& x = f["omega"].second;
      if (auto o = omega(x, "\"omega\" " + ctx)) {
        bv.omega = *o;
        bv.omega_node = x;
      }
    }
    batteries_.push_back(bv);
    if (f.count("speed")) r.speed = positive_number(f["speed"].second, "\"speed\" (m/s) " + ctx);
    s_.robots.push_back(r);
  }
  scale_batteries();
}

// One factor K for every robot turns the fractions into integers (energies of different
// robots stay comparable); then each omega, given in the file's units, is checked and scaled.
void Reader::scale_batteries() {
  int64_t k = 1;
  for (const BatteryValues& b : batteries_)
    for (const Fraction* f : {&b.capacity, &b.charge, &b.discharge}) {
      auto l = lcm_within(k, f->den, kMaxValue);
      if (!l) {
        error(robots_key_,
              "the robots' capacities, charges and discharges per step have no "
              "common unit within " +
                  std::to_string(kMaxValue) + " (the models use PRISM's 32-bit integers)");
        return;
      }
      k = *l;
    }
  s_.battery_unit = k;
  for (size_t i = 0; i < batteries_.size(); ++i) {
    const BatteryValues& b = batteries_[i];
    Robot& r = s_.robots[i];
    const auto cap = scaled(b.capacity, k, kMaxValue), ch = scaled(b.charge, k, kMaxValue),
               dis = scaled(b.discharge, k, kMaxValue);
    if (!cap || !ch || !dis) {
      error(r.where, "robot " + quote(r.name) +
                         ": its capacity, charge and discharge in units of "
                         "1/" +
                         std::to_string(k) + " (the robots' common unit) exceed " +
                         std::to_string(kMaxValue) + " (the models use PRISM's 32-bit integers)");
      continue;
    }
    r.capacity = *cap;
    r.charge = *ch;
    r.discharge = *dis;
    if (b.omega && *b.omega) {
      const int64_t o = **b.omega;
      if (o < 1 || o * k > r.capacity)
        error(b.omega_node, "\"omega\" of robot " + quote(r.name) + " must lie in [1, " +
                                std::to_string(r.capacity / k) + "] (up to the capacity), not " +
                                std::to_string(o));
      else
        r.omega = o * k;
    }
  }
}

// Doors by length take the steps of the slowest robot: a faster robot may always go slower,
// so the plan stays one every robot can follow. Then every door of more than one step gets
// its transit places.
void Reader::resolve_travel() {
  for (const LengthDoor& ld : length_doors_) {
    const std::string from = s_.places[ld.a].name, to = s_.places[ld.b].name;
    std::optional<double> slowest;
    std::string who;
    for (const Robot& r : s_.robots) {
      const std::optional<double> v = r.speed ? r.speed : s_.time.speed;
      if (!v) {
        error(ld.node, "door " + quote(from) + "-" + quote(to) + " has a length, but robot " +
                           quote(r.name) + " has no speed: give robots." + r.name +
                           ".speed or time.speed (m/s)");
        slowest.reset();
        break;
      }
      if (!slowest || *v < *slowest) {
        slowest = v;
        who = r.speed ? "robot " + r.name + "'s speed" : "time.speed";
      }
    }
    if (!slowest) continue;
    const uint64_t steps = travel_steps(ld.length, *slowest, s_.time.step_minutes);
    if (steps > kMaxTravelSteps) {
      error(ld.node, "door " + quote(from) + "-" + quote(to) + " would take " +
                         std::to_string(steps) + " steps (at most " +
                         std::to_string(kMaxTravelSteps) + "): use longer steps");
      continue;
    }
    s_.travels.push_back({from,
                          to,
                          static_cast<uint32_t>(steps),
                          format_number(ld.length) + " m at " + format_number(*slowest) + " m/s (" +
                              who + (s_.robots.size() > 1 ? ", the slowest" : "") +
                              ") in steps of " + std::to_string(s_.time.step_minutes) + " min",
                          {},
                          at(ld.node)});
    travel_nodes_.push_back(ld.node);
    if (steps == 1) s_.doors.push_back({std::min(ld.a, ld.b), std::max(ld.a, ld.b)});
  }
  bool names_free = true;
  for (size_t i = 0; i < s_.travels.size(); ++i)
    for (uint32_t k = 1; k < s_.travels[i].steps; ++k) {
      const std::string nm = transit_name(s_.travels[i].from, s_.travels[i].to, k);
      if (auto it = place_seen_.find(nm); it != place_seen_.end()) {
        error(travel_nodes_[i], "this door's transit place " + quote(nm) +
                                    " has the name of a place defined at line " +
                                    std::to_string(line_col(file_.text, it->second.begin).line));
        names_free = false;
        continue;
      }
      place_seen_.emplace(nm, at(travel_nodes_[i]));
    }
  if (names_free) add_transit_places(s_);
}

// "HH:MM-HH:MM" as (begin, end) clock minutes; nullopt (with an error) when malformed or
// empty.
std::optional<std::pair<int64_t, int64_t>> Reader::window_clock(const YAML::Node& w) {
  const std::string text = w.IsScalar() ? w.Scalar() : "";
  std::optional<int64_t> a, b;
  if (text.size() == 11 && text[5] == '-') {
    a = clock(text.substr(0, 5));
    b = clock(text.substr(6, 5));
  }
  if (!a || !b) {
    error(w, "malformed window " + shown(w) + ": expected \"HH:MM-HH:MM\", as \"08:00-10:00\"");
    return std::nullopt;
  }
  if (*a == *b) {
    error(w, "window " + quote(text) + " is empty");
    return std::nullopt;
  }
  return std::make_pair(*a, *b);
}

// Adds the window [wa, wb) (minutes since 00:00 of the first day, wa inside the period) to
// the room, after the period, overlap and step-grid checks.
void Reader::place_window(Room& room, const YAML::Node& w, const std::string& text, int64_t wa,
                          int64_t wb) {
  const int64_t begin = s_.time.start_minute;
  const int64_t end = begin + static_cast<int64_t>(s_.time.period) * s_.time.step_minutes;
  // A window past the period's end wraps to its beginning (the schedule repeats), which
  // keeps its clock times only when the period is a whole number of days.
  const int64_t length = end - begin;
  if (wb > end && (length % 1440 != 0 || wa >= end)) {
    error(w, "window " + quote(text) + " lies outside the period " + clock_text(begin) + "-" +
                 clock_text(end) + " (" + std::to_string(s_.time.period) + " steps of " +
                 std::to_string(s_.time.step_minutes) + " min)" +
                 (wa < end ? ": a window may cross the period's end only when the period "
                             "is a whole number of days"
                           : ""));
    return;
  }
  for (const Window& o : room.windows) {
    if (windows_overlap(o, {wa, wb, text}, length)) {
      error(w, "window " + quote(text) + " overlaps window " + quote(o.text) + " of room " +
                   quote(room.name));
      return;
    }
  }
  // Off the step grid: the window blocks every step it overlaps (the robot stays out for
  // the whole step), which is safe but longer than written, so say so.
  const int64_t step = s_.time.step_minutes;
  if ((wa - begin) % step != 0 || (wb - begin) % step != 0) {
    const int64_t ga = begin + (wa - begin) / step * step;
    const int64_t gb = begin + (wb - begin + step - 1) / step * step;
    diag_.warning(at(w), "window " + quote(text) + " is not on the grid of " +
                             std::to_string(step) + " min steps from " + clock_text(begin) +
                             ": it blocks every step it overlaps, " + clock_text(ga) + "-" +
                             clock_text(gb));
  }
  room.windows.push_back({wa, wb, text});
}

// A list of windows: each placed once in the period, a clock time before the start on the
// next day, an end at or before the beginning across midnight.
void Reader::read_windows(Room& room, const YAML::Node& v) {
  const int64_t begin = s_.time.start_minute;
  for (const YAML::Node& w : v) {
    auto c = window_clock(w);
    if (!c) continue;
    int64_t wa = c->first, wb = c->second;
    if (wa < begin) wa += 1440;
    while (wb <= wa) wb += 1440;
    place_window(room, w, w.Scalar(), wa, wb);
  }
}

// A timetable by weekday, {mon-fri: [...], sat: [...]}: in a period of whole weeks that
// starts on time.start_day, each window on each of its days of every week.
void Reader::read_weekdays(Room& room, const YAML::Node& v) {
  const int64_t begin = s_.time.start_minute;
  const int64_t length = static_cast<int64_t>(s_.time.period) * s_.time.step_minutes;
  if (!start_day_) {
    error(v, "a timetable by weekday needs time.start_day, the weekday of step 0 (as mon)");
    return;
  }
  if (length % kWeekMinutes != 0) {
    error(v, "a timetable by weekday needs a period of whole weeks (" +
                 std::to_string(kWeekMinutes / s_.time.step_minutes) + " steps of " +
                 std::to_string(s_.time.step_minutes) + " min a week), not " +
                 std::to_string(s_.time.period) + " steps");
    return;
  }
  for (auto& [k, list] : entries(v)) {
    const std::string spec = k.IsScalar() ? k.Scalar() : "";
    const size_t dash = spec.find('-');
    const std::optional<int> from = weekday(spec.substr(0, dash));
    const std::optional<int> to = dash == std::string::npos ? from : weekday(spec.substr(dash + 1));
    if (!from || !to) {
      error(k, "unknown weekday " + shown(k) +
                   ": expected mon, tue, wed, thu, fri, sat or sun, or a range as mon-fri");
      continue;
    }
    if (!list.IsSequence()) {
      error(list, "the windows of " + quote(spec) + " must be a list, as [\"08:00-10:00\"]");
      continue;
    }
    for (const YAML::Node& w : list) {
      auto c = window_clock(w);
      if (!c) continue;
      const int64_t span =
          c->second > c->first ? c->second - c->first : c->second + 1440 - c->first;
      for (int d = *from;; d = (d + 1) % 7) {
        // Day d is (d - start_day) days after the first day; before the start clock time
        // it lies at the period's end (the schedule repeats).
        for (int64_t week = 0; week < length / kWeekMinutes; ++week) {
          int64_t wa = week * kWeekMinutes + int64_t{(d - *start_day_ + 7) % 7} * 1440 + c->first;
          if (wa < begin) wa += length;
          place_window(room, w, std::string(kWeekdays[d]) + " " + w.Scalar(), wa, wa + span);
        }
        if (d == *to) break;
      }
    }
  }
}

void Reader::read_timetable(const YAML::Node& n) {
  if (n.IsNull()) return;
  if (!n.IsMap()) {
    error(n,
          "\"timetable\" must be a map of room names to lists of windows, as "
          "R1: [\"08:00-10:00\"]");
    return;
  }
  std::set<std::string> seen;
  for (auto& [k, v] : entries(n)) {
    auto nm = name(k, "a room");
    if (!nm) continue;
    auto p = s_.find_place(*nm);
    if (!p) {
      error(k, "unknown room " + quote(*nm) +
                   (diag_.full() ? std::string() : did_you_mean(*nm, s_.room_names())));
      continue;
    }
    if (s_.is_charger(*p)) {
      error(k, quote(*nm) + " is a charger, not a room: only rooms have a timetable");
      continue;
    }
    if (s_.is_transit(*p)) {
      error(k, quote(*nm) +
                   " is a transit place of a door, not a room: only rooms have a "
                   "timetable");
      continue;
    }
    if (!seen.insert(*nm).second) {
      error(k, "duplicate timetable entry for room " + quote(*nm));
      continue;
    }
    Room& room = s_.rooms[s_.places[*p].index];
    if (v.IsSequence()) {
      read_windows(room, v);
    } else if (v.IsMap()) {
      read_weekdays(room, v);
    } else {
      error(v, "the timetable of room " + quote(*nm) +
                   " must be a list of windows, as [\"08:00-10:00\"], or a map of weekdays to "
                   "lists, as {mon-fri: [\"08:00-10:00\"]}");
      continue;
    }
    room.blocked_steps = blocked_steps(s_.time, room.windows);
  }
}

void Reader::read_synthesis(const YAML::Node& n) {
  if (!is_map(n, "\"synthesis\"")) return;
  auto f = fields(n, {"a_lot", "a_bit", "grid"}, "in synthesis");
  if (f.count("a_lot")) {
    const YAML::Node& x = f["a_lot"].second;
    if (auto d = number(x, "\"a_lot\"")) {
      if (*d <= 0)
        error(x, "\"a_lot\" must be positive, not " + x.Scalar());
      else
        s_.synthesis.a_lot = *d;
    }
  }
  if (f.count("a_bit")) {
    const YAML::Node& x = f["a_bit"].second;
    if (auto d = number(x, "\"a_bit\"")) {
      if (*d < 0)
        error(x, "\"a_bit\" must not be negative, not " + x.Scalar());
      else
        s_.synthesis.a_bit = *d;
    }
  }
  if (f.count("grid")) {
    const YAML::Node& x = f["grid"].second;
    if (auto i = integer(x, "\"grid\"")) {
      if (*i < 1 || *i > 1000)
        error(x, "\"grid\" (the fixed-grid resolution) must lie in [1, 1000], not " +
                     std::to_string(*i));
      else
        s_.synthesis.grid = static_cast<uint32_t>(*i);
    }
  }
}

void Reader::check_reachability() {
  // Breadth-first search from every charger over the doors.
  std::vector<bool> reached(s_.places.size(), false);
  std::vector<PlaceId> queue;
  for (const auto& c : s_.chargers) {
    reached[c.place] = true;
    queue.push_back(c.place);
  }
  for (size_t i = 0; i < queue.size(); ++i) {
    for (PlaceId q : s_.moves_from(queue[i])) {
      if (!reached[q]) {
        reached[q] = true;
        queue.push_back(q);
      }
    }
  }
  for (const auto& r : s_.rooms)
    if (!reached[r.place])
      error(r.where, "room " + quote(r.name) + " cannot be reached from any charger");
}

}  // namespace

namespace {

bool forbidden_in_name(char c) {
  return c == ',' || c == '"' || c == 0x7f || static_cast<unsigned char>(c) < 0x20;
}

}  // namespace

// A name that is defined (scenario, charger, room, robot) ends up in PRISM comments, in the
// schedule CSV and in reports: a line break would end the comment and put the rest of the
// name into the model, a comma would add a CSV field, and surrounding spaces are trimmed
// when the CSV is read back, a double quote would end a PRISM property name (PRISM strings
// have no escapes: "FR_<robot>", "CT_<room>", ... in M^sigma). Such names are refused where
// they are defined.
std::string name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  const bool spaced = name.front() == ' ' || name.back() == ' ';
  const bool bad = std::any_of(name.begin(), name.end(),
                               [](char c) { return forbidden_in_name(c) && c != '"'; });
  if (spaced || bad)
    return "must not contain commas, line breaks or other control characters, nor begin or "
           "end with a space";
  if (name.find('"') != std::string::npos) return "must not contain a double quote";
  return "";
}

std::string default_name(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  for (char& c : stem)
    if (forbidden_in_name(c)) c = '_';
  const size_t a = stem.find_first_not_of(' ');
  if (a == std::string::npos) return "scenario";
  stem = stem.substr(a, stem.find_last_not_of(' ') - a + 1);
  return stem;
}

ReadResult read_scenario(const SourceFile& file) { return Reader(file).run(); }

std::vector<DefaultValue> scenario_defaults() {
  return {
      {"name", "\"\"", "a name for reports; empty means the file name"},
      {"time.step", "1h", "length of one step"},
      {"time.period", "24", "T, the number of steps after which the schedule repeats"},
      {"time.start", "\"00:00\"", "clock time of step 0"},
      {"time.speed", "none", "speed in m/s of a robot without its own, for doors given a length"},
      {"building.doors", "[]", "no doors: robots stay on their chargers"},
      {"building.rooms.<room>.rate", "1", "contamination added per step without a robot"},
      {"building.rooms.<room>.pr", "rate/threshold",
       "probability per step that the room's contamination flag is set in M"},
      {"building.rooms.<room>.omega", "auto",
       "the tightest contamination the schedule repeats from (least fixed point of the "
       "period map)"},
      {"robots.<robot>.discharge", "1", "charge lost per step that ends in a room"},
      {"robots.<robot>.omega", "auto",
       "the tightest charge the schedule repeats from (greatest fixed point of the period "
       "map); in M the robot starts full and must end full"},
      {"timetable", "{}", "no room is ever in use"},
      {"synthesis.a_lot", "1e7",
       "penalty for an empty battery, for not being home with enough "
       "charge at T, and for entering a room in use"},
      {"synthesis.a_bit", "316", "penalty per step for each set contamination flag"},
      {"synthesis.grid", "2", "fixed-grid resolution g of the POMDP synthesis"},
  };
}

}  // namespace recur::scenario
