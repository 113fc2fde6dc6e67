#pragma once
// A schedule in the formats fleets and people use: a clock-time CSV (one row per stay of a
// robot at a place), iCalendar (RFC 5545) calendars that repeat with the period, and a
// waypoint list per robot. All are derived from the step schedule alone; every value in
// them is a function of the scenario's clock (time.start, time.step, time.period).
#include <cstdint>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// One stay: robot `robot` is at `place` from step `first` to step `end` (exclusive), within
/// the period's steps 0..T-1.
struct Stay {
  uint32_t robot = 0;
  PlaceId place = 0;
  uint32_t first = 0, end = 0;
};

/// The stays of every robot, robot by robot in file order, each robot's in time order.
std::vector<Stay> stays(const Scenario& s, const Schedule& schedule);

/// robot,start_day,start,end_day,end,place,activity,first_step,last_step: days count from 1
/// (the period's first day), times are HH:MM, activity is "visit" (a room), "charger" or
/// "move" (a transit place inside a door of several steps).
std::string clock_csv(const Scenario& s, const Schedule& schedule);

/// A calendar date, for the first period's events.
struct CalendarDate {
  int year = 2000, month = 1, day = 1;
};

/// Parses YYYY-MM-DD (a valid Gregorian date); false otherwise.
bool parse_calendar_date(const std::string& text, CalendarDate& out);

/// Days from 1970-01-01 to `date` (negative before it).
int64_t days_since_epoch(const CalendarDate& date);

/// An iCalendar document (RFC 5545: CRLF line ends, lines folded at 75 octets, escaped
/// text) with one event per stay of the given robots, in floating local time (the clock of
/// the building, whatever the reader's time zone), starting on `first_day` and repeating
/// every period (RRULE). `robots` empty means every robot. Stays in transit places (moves
/// through a door of several steps) have no event.
std::string icalendar(const Scenario& s, const Schedule& schedule, const CalendarDate& first_day,
                      const std::vector<uint32_t>& robots = {});

/// {"format": "recur-waypoints-1", "robots": {"B1": [{"place": "R1", "step": 8, "day": 1,
/// "arrive": "08:00", "leave": "09:00", "dwell_s": 3600}, ...]}}: where each robot goes, in
/// order, and how long it stays (a navigation stack's waypoint follower reads one list per
/// robot; places are names, to be mapped to poses by the fleet's map). Transit places are
/// left out: the robot drives through them from one waypoint to the next.
std::string waypoints_json(const Scenario& s, const Schedule& schedule);

/// A file-name form of a robot name: letters, digits, '-', '_' and '.' kept, anything else
/// '_' (never empty, never "." or "..").
std::string file_name_part(const std::string& name);

}  // namespace recur::scenario
