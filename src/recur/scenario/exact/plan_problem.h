#pragma once
// The integer planning problem behind a scenario (docs/scenario-format.md, "Meaning"):
// places with chargers, doors, rooms with contamination, robots with batteries, the
// room-use timetable as blocked steps, and the period T. Plain data: the exact search
// (exact_search.h) reads nothing else, so tests and benchmarks build problems by hand.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace recur::scenario {

/// A room or a charger. Chargers have no contamination; every other place is a room.
struct PlanPlace {
  std::string name;
  bool is_charger = false;
};

/// Contamination parameters of one room (a non-charger place).
struct PlanRoom {
  int place = 0;       ///< index into PlanProblem::places
  int rate = 1;        ///< growth per step without a robot in the room
  int threshold = 12;  ///< contamination must stay below this (CT)
  /// ω contamination threshold: the most contamination allowed at step T and the
  /// contamination at step 0 in the worst state. Empty = auto (the tightest value the
  /// schedule repeats from, chosen by the search).
  std::optional<int> omega;
  /// Steps t in [0, T) at which the room is in use: no robot may be in it (UT).
  std::vector<int> blocked_steps;
};

/// One robot of the collective.
struct PlanRobot {
  std::string name;
  int start = 0;  ///< index of its start place (where it must be at step T: FR)
  int capacity = 6;
  int charge = 2;     ///< gained per step on a charger (capped at capacity)
  int discharge = 1;  ///< lost per step elsewhere (floored at 0)
  /// ω charge threshold: the least charge at step T and the charge at step 0 in the
  /// worst state. Empty = auto (the greatest charge the schedule repeats from).
  std::optional<int> omega;
};

/// A problem that starts mid-period (replanning, docs/replan.md): the state observed at step
/// `step` instead of the worst state of ω at step 0. Schedules of such a problem cover steps
/// step..T (row i is step step + i), energy counts steps step..T-1, and every ω must be fixed
/// (it is the state the schedule must rejoin at T, not a choice).
struct PlanStart {
  int step = 0;                    ///< in [0, T)
  std::vector<int> place;          ///< [robot]: its place at `step`
  std::vector<int> charge;         ///< [robot]: its charge at `step`, 1..capacity
  std::vector<int> contamination;  ///< [room] (rooms order): 0..threshold-1
  /// Places no robot may be in at steps step+1..T (robots out of service stand there).
  std::vector<int> closed;
};

/// The whole problem. Places are numbered by their position in `places`.
struct PlanProblem {
  std::string name;
  int period = 24;                        ///< T, in steps
  std::vector<PlanPlace> places;
  std::vector<std::vector<int>> doors;    ///< adjacency lists (undirected, no self loops)
  std::vector<PlanRoom> rooms;            ///< exactly the non-charger places, any order
  std::vector<PlanRobot> robots;
  /// Set: the problem starts from this state (replanning); unset: from the worst state of ω.
  std::optional<PlanStart> initial;

  /// Index of the place called `name`, or -1.
  int place_index(const std::string& place_name) const;
  /// Adds a place and returns its index.
  int add_place(const std::string& place_name, bool is_charger);
  /// Adds an undirected door between two places (by name; both must exist).
  void add_door(const std::string& a, const std::string& b);
  /// Adds a room with the given parameters to an existing non-charger place.
  PlanRoom& add_room(const std::string& place_name, int rate, int threshold,
                     std::optional<int> omega = std::nullopt);
  /// Adds a robot starting at the named place.
  PlanRobot& add_robot(const std::string& robot_name, const std::string& start, int capacity,
                       int charge, int discharge, std::optional<int> omega = std::nullopt);
};

/// Checks the problem's consistency (indices, ranges, distinct starts, one PlanRoom per
/// non-charger place); throws recur::Error (Input) with a message naming the offending
/// item. The exact search's size limits are check_exact_limits'.
void validate(const PlanProblem& problem);

/// The exact search's own limits (it packs a state into bytes: period, places, rates,
/// thresholds, charges up to 250, at most 8 robots, 31 doors at a place); throws
/// recur::Error (Unsupported) naming the first value beyond them.
void check_exact_limits(const PlanProblem& problem);
bool within_exact_limits(const PlanProblem& problem);

/// The subproblem keeping only the robots whose indices are listed (in that order); a start
/// state keeps those robots' places and charges.
PlanProblem with_robots(const PlanProblem& problem, const std::vector<int>& robot_indices);

}  // namespace recur::scenario
