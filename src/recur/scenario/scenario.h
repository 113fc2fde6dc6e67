#pragma once
// The scenario as plain domain data: a building (places joined by doors), a robot
// collective and a room-use timetable resolved to steps. This is what the YAML reader
// produces and what every generator, simulator and planner consumes; it holds no YAML and
// no PRISM. Format and meaning: docs/scenario-format.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/scenario/disturbances.h"

namespace recur::scenario {

/// Index into Scenario::places. The order is PRISM's position encoding: the first charger
/// is 0, the rooms follow in file order (so room i has place i+1), then the other chargers,
/// as in the paper's case-study models.
using PlaceId = uint32_t;

enum class PlaceKind { Charger, Room };

struct Place {
  std::string name;
  PlaceKind kind = PlaceKind::Room;
  uint32_t index = 0;  ///< into Scenario::rooms or Scenario::chargers, by kind
};

/// A room-use window, in minutes since 00:00 of the period's first day, placed inside the
/// period [start, start + T*step]: a window before the start clock time lies on the next
/// day (begin and end then exceed 24*60).
struct Window {
  int64_t begin_minute = 0;
  int64_t end_minute = 0;
  std::string text;  ///< "08:00-10:00", for comments and reports
};

struct Room {
  std::string name;
  int64_t rate = 1;       ///< contamination added per step without a robot
  int64_t threshold = 1;  ///< contamination must stay below this (CT)
  double pr = 0;          ///< probability per step that the POMDP flag is set
  bool pr_given = false;  ///< false: pr is the default rate/threshold
  std::optional<int64_t> omega;  ///< ω contamination threshold; nullopt = auto
  std::vector<Window> windows;   ///< when the room is in use
  std::vector<uint32_t> blocked_steps;  ///< steps t in [0,T) covered by a window, ascending
  PlaceId place = 0;
  SourceRange where;  ///< the room's key in the file
};

struct Charger {
  std::string name;
  PlaceId place = 0;
  SourceRange where;
};

/// An undirected door between two distinct places (a < b).
struct Door {
  PlaceId a = 0;
  PlaceId b = 0;
};

struct Robot {
  std::string name;
  PlaceId start = 0;       ///< a charger
  int64_t capacity = 1;    ///< battery levels 0..capacity
  int64_t charge = 1;      ///< gained per step ending on a charger (capped at capacity)
  int64_t discharge = 1;   ///< lost per step ending in a room (floored at 0)
  std::optional<int64_t> omega;  ///< ω charge threshold; nullopt = auto
  SourceRange where;
};

struct Time {
  int64_t step_minutes = 60;  ///< length of one step
  uint32_t period = 24;       ///< T, in steps
  int64_t start_minute = 0;   ///< clock time of step 0, minutes since 00:00
};

/// The paper's soft encoding of the requirements in M.
struct Synthesis {
  double a_lot = 1e7;   ///< penalty of a hard requirement (BC, FR, ωR, UT)
  double a_bit = 316;   ///< penalty per set contamination flag
  uint32_t grid = 2;    ///< fixed-grid resolution g
};

struct Scenario {
  std::string name;  ///< optional; "" when absent
  Time time;
  std::vector<Place> places;  ///< in PlaceId order (see PlaceId)
  std::vector<Room> rooms;    ///< in file order
  std::vector<Charger> chargers;  ///< in file order
  std::vector<Door> doors;    ///< in file order
  std::vector<Robot> robots;  ///< in file order
  Synthesis synthesis;
  /// The optional `disturbances:` section (docs/robustness.md); only `recur robustness` and
  /// `synth --margin`'s report use it. Its vectors are empty when the section is absent.
  Disturbances disturbances;
  SourceRange rooms_where;    ///< the "rooms" key in the file (errors about all rooms)

  uint32_t period() const { return time.period; }
  bool is_charger(PlaceId p) const { return places[p].kind == PlaceKind::Charger; }
  /// The room at place p, or nullptr for a charger.
  const Room* room_at(PlaceId p) const {
    return is_charger(p) ? nullptr : &rooms[places[p].index];
  }
  /// Place of a name, or nullopt.
  std::optional<PlaceId> find_place(const std::string& name) const;
  /// Index of a robot name in Scenario::robots, or nullopt.
  std::optional<uint32_t> find_robot(const std::string& name) const;
  /// True when a door joins p and q (p != q).
  bool adjacent(PlaceId p, PlaceId q) const;
  /// p itself and every place one door away, ascending: where a robot at p may be next.
  std::vector<PlaceId> moves_from(PlaceId p) const;
  /// True when room r is in use at step t (0 <= t < T).
  bool blocked(uint32_t room, uint32_t step) const;
};

/// Clock text "HH:MM" of a minute count (wraps at 24 h).
std::string clock_text(int64_t minute);

/// Builds Scenario::places from rooms and chargers (the PlaceId order) and sets their
/// `place` fields. Readers and hand-built test scenarios call it once rooms and chargers
/// are filled in, before doors and robots refer to places.
void index_places(Scenario& s);

/// Steps t in [0,T) whose interval [start + t*step, start + (t+1)*step) overlaps one of
/// the windows, ascending and unique.
std::vector<uint32_t> blocked_steps(const Time& time, const std::vector<Window>& windows);

/// The ω thresholds actually used for one check: a value for every robot and room.
struct Omega {
  std::vector<int64_t> robot_charge;         ///< by robot index
  std::vector<int64_t> room_contamination;   ///< by room index
};

/// A schedule: every robot's place at steps 0..T. place[t][r] is robot r's place from time
/// t to t+1; place[0][r] is its start.
struct Schedule {
  std::vector<std::vector<PlaceId>> place;  ///< T+1 rows of one PlaceId per robot
  uint32_t steps() const { return place.empty() ? 0 : static_cast<uint32_t>(place.size() - 1); }
};

}  // namespace recur::scenario
