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

/// A room-use window, in minutes since 00:00 of the period's first day, beginning inside
/// the period [start, start + T*step): a window before the start clock time lies on the next
/// day (begin and end then exceed 24*60). When the period is a whole number of days, a
/// window may end past the period's end ("22:00-06:00" in a day from 00:00): its rest lies at
/// the period's beginning, as the schedule repeats.
struct Window {
  int64_t begin_minute = 0;
  int64_t end_minute = 0;
  std::string text;  ///< "08:00-10:00", for comments and reports
};

struct Room {
  std::string name;
  int64_t rate = 1;              ///< contamination added per step without a robot
  int64_t threshold = 1;         ///< contamination must stay below this (CT)
  double pr = 0;                 ///< probability per step that the POMDP flag is set
  bool pr_given = false;         ///< false: pr is the default rate/threshold
  std::optional<int64_t> omega;  ///< ω contamination threshold; nullopt = auto
  /// rate, threshold and omega count contamination in 1/unit of the file's units: a file's
  /// rate of 0.5 per step with threshold 12 is rate 1, threshold 24, unit 2 (exactly the same
  /// schedules are safe). 1 for integers per step, the house format.
  int64_t unit = 1;
  std::vector<Window> windows;          ///< when the room is in use
  std::vector<uint32_t> blocked_steps;  ///< steps t in [0,T) covered by a window, ascending
  PlaceId place = 0;
  SourceRange where;  ///< the room's key in the file
  /// A transit place inside a door that takes more than one step (see Travel): rate 0,
  /// threshold 1, pr 0, never in use; the reader makes these, a file cannot name them.
  bool transit = false;
};

struct Charger {
  std::string name;
  PlaceId place = 0;
  SourceRange where;
};

/// An undirected door between two distinct places (a < b), crossed in one step.
struct Door {
  PlaceId a = 0;
  PlaceId b = 0;
};

/// A door of the file that takes `steps` steps to cross. The reader expands one of more
/// than one step into a chain of steps-1 transit places (rooms with Room::transit set,
/// named "<from>~<to>.1", ...) joined by one-step doors, so that every method plans travel
/// time with nothing new: a robot in transit occupies its segment and discharges as in a
/// room (docs/scenario-format.md, "Travel time").
struct Travel {
  std::string from, to;          ///< the door's ends, as written
  uint32_t steps = 1;            ///< steps to go from `from` to `to`
  std::string basis;             ///< how steps was found: "given", "12.5 m at 0.5 m/s ..."
  std::vector<PlaceId> transit;  ///< the transit places from `from` to `to` (steps-1)
  SourceRange where;             ///< the door in the file
};

struct Robot {
  std::string name;
  PlaceId start = 0;             ///< a charger
  int64_t capacity = 1;          ///< battery levels 0..capacity
  int64_t charge = 1;            ///< gained per step ending on a charger (capped at capacity)
  int64_t discharge = 1;         ///< lost per step ending in a room (floored at 0)
  std::optional<int64_t> omega;  ///< ω charge threshold; nullopt = auto
  std::optional<double> speed;   ///< m/s, for doors given by length; nullopt = time.speed
  SourceRange where;
};

struct Time {
  int64_t step_minutes = 60;     ///< length of one step
  uint32_t period = 24;          ///< T, in steps
  int64_t start_minute = 0;      ///< clock time of step 0, minutes since 00:00
  std::optional<double> speed;   ///< m/s of a robot without its own speed (doors by length)
  std::optional<int> start_day;  ///< weekday of step 0, 0 = Monday (weekday timetables)
};

/// The paper's soft encoding of the requirements in M.
struct Synthesis {
  double a_lot = 1e7;  ///< penalty of a hard requirement (BC, FR, ωR, UT)
  double a_bit = 316;  ///< penalty per set contamination flag
  uint32_t grid = 2;   ///< fixed-grid resolution g
};

struct Scenario {
  std::string name;  ///< optional; "" when absent
  Time time;
  std::vector<Place> places;      ///< in PlaceId order (see PlaceId)
  std::vector<Room> rooms;        ///< in file order
  std::vector<Charger> chargers;  ///< in file order
  std::vector<Door> doors;        ///< in file order, then the transit chains
  std::vector<Travel> travels;    ///< doors given a travel time: by steps, then by length
  std::vector<Robot> robots;      ///< in file order
  Synthesis synthesis;
  /// Every robot's capacity, charge, discharge and omega count charge in 1/battery_unit of
  /// the file's units (one factor for all robots, so that energies add up); energy in the
  /// file's units is the models' energy / battery_unit. 1 for integers per step.
  int64_t battery_unit = 1;
  /// The optional `disturbances:` section (docs/robustness.md); only `recur robustness` and
  /// `synth --margin`'s report use it. Its vectors are empty when the section is absent.
  Disturbances disturbances;
  SourceRange rooms_where;  ///< the "rooms" key in the file (errors about all rooms)

  uint32_t period() const { return time.period; }
  bool is_charger(PlaceId p) const { return places[p].kind == PlaceKind::Charger; }
  /// True for a transit place inside a door of more than one step (Room::transit).
  bool is_transit(PlaceId p) const { return !is_charger(p) && rooms[places[p].index].transit; }
  /// The room at place p, or nullptr for a charger.
  const Room* room_at(PlaceId p) const { return is_charger(p) ? nullptr : &rooms[places[p].index]; }
  /// Place of a name, or nullopt.
  std::optional<PlaceId> find_place(const std::string& name) const;
  /// Index of a robot name in Scenario::robots, or nullopt.
  std::optional<uint32_t> find_robot(const std::string& name) const;
  /// The names of the places, chargers, rooms and robots, in their vectors' order (for
  /// did-you-mean).
  std::vector<std::string> place_names() const;
  std::vector<std::string> charger_names() const;
  std::vector<std::string> room_names() const;
  std::vector<std::string> robot_names() const;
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

/// True when two windows overlap in a cyclic period of `period_minutes` (a window may run
/// past the period's end, then its rest lies at the period's beginning).
bool windows_overlap(const Window& x, const Window& y, int64_t period_minutes);

/// Steps t in [0,T) whose interval [start + t*step, start + (t+1)*step) overlaps one of
/// the windows, ascending and unique; a window past the period's end wraps to its beginning.
std::vector<uint32_t> blocked_steps(const Time& time, const std::vector<Window>& windows);

/// The ω thresholds actually used for one check: a value for every robot and room.
struct Omega {
  std::vector<int64_t> robot_charge;        ///< by robot index
  std::vector<int64_t> room_contamination;  ///< by room index
};

/// A schedule: every robot's place at steps 0..T. place[t][r] is robot r's place from time
/// t to t+1; place[0][r] is its start.
struct Schedule {
  std::vector<std::vector<PlaceId>> place;  ///< T+1 rows of one PlaceId per robot
  uint32_t steps() const { return place.empty() ? 0 : static_cast<uint32_t>(place.size() - 1); }
};

}  // namespace recur::scenario
