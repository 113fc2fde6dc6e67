#include "recur/scenario/exports.h"

#include <cstdio>

#include "recur/base/csv.h"
#include "recur/scenario/schedule.h"

namespace recur::scenario {

namespace {

// Days since 1970-01-01 of a civil date, and back (the proleptic Gregorian calendar; the
// well-known era arithmetic: 400-year eras of 146097 days).
int64_t days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

CalendarDate civil_from_days(int64_t z) {
  z += 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const int64_t doe = z - era * 146097;
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const int64_t mp = (5 * doy + 2) / 153;
  CalendarDate c;
  c.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  c.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  c.year = static_cast<int>(yoe + era * 400 + (c.month <= 2));
  return c;
}

int64_t minute_of(const Scenario& s, uint32_t step) {
  return s.time.start_minute + static_cast<int64_t>(step) * s.time.step_minutes;
}

std::string two(int64_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "%02d", static_cast<int>(v));
  return b;
}

std::string hhmm(int64_t minute) { return two(minute % 1440 / 60) + ":" + two(minute % 60); }

// Floating local date-time of a minute of the period: YYYYMMDDTHHMMSS.
std::string ical_time(const CalendarDate& first, int64_t minute) {
  const CalendarDate d =
      civil_from_days(days_from_civil(first.year, first.month, first.day) + minute / 1440);
  char b[32];
  std::snprintf(b, sizeof b, "%04d%02d%02dT%02d%02d00", d.year, d.month, d.day,
                static_cast<int>(minute % 1440 / 60), static_cast<int>(minute % 60));
  return b;
}

// TEXT values escape backslash, semicolon, comma and line breaks (RFC 5545 3.3.11).
std::string ical_text(const std::string& v) {
  std::string o;
  for (char c : v) {
    if (c == '\\' || c == ';' || c == ',')
      o += '\\', o += c;
    else if (c == '\n')
      o += "\\n";
    else if (c != '\r')
      o += c;
  }
  return o;
}

// Content lines end in CRLF and are folded so that no line exceeds 75 octets, never
// inside a UTF-8 sequence (RFC 5545 3.1).
void ical_line(std::string& out, const std::string& line) {
  size_t i = 0, limit = 75;
  while (line.size() - i > limit) {
    size_t cut = i + limit;
    while (cut > i && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
    out += line.substr(i, cut - i) + "\r\n ";
    i = cut;
    limit = 74;  // the leading space of a continuation line counts
  }
  out += line.substr(i) + "\r\n";
}

std::string rrule(const Scenario& s) {
  const int64_t p = static_cast<int64_t>(s.time.period) * s.time.step_minutes;
  if (p % 10080 == 0) return "FREQ=WEEKLY;INTERVAL=" + std::to_string(p / 10080);
  if (p % 1440 == 0) return "FREQ=DAILY;INTERVAL=" + std::to_string(p / 1440);
  if (p % 60 == 0) return "FREQ=HOURLY;INTERVAL=" + std::to_string(p / 60);
  return "FREQ=MINUTELY;INTERVAL=" + std::to_string(p);
}


}  // namespace

std::vector<Stay> stays(const Scenario& s, const Schedule& schedule) {
  std::vector<Stay> out;
  const uint32_t T = schedule.steps();
  for (uint32_t r = 0; r < s.robots.size(); ++r)
    for (uint32_t t = 0; t < T;) {
      uint32_t e = t + 1;
      while (e < T && schedule.place[e][r] == schedule.place[t][r]) ++e;
      out.push_back({r, schedule.place[t][r], t, e});
      t = e;
    }
  return out;
}

namespace {

const char* activity(const Scenario& s, PlaceId p) {
  if (s.is_charger(p)) return "charger";
  return s.is_transit(p) ? "move" : "visit";
}

}  // namespace

std::string clock_csv(const Scenario& s, const Schedule& schedule) {
  std::string o = "robot,start_day,start,end_day,end,place,activity,first_step,last_step\n";
  for (const Stay& st : stays(s, schedule)) {
    const int64_t a = minute_of(s, st.first), b = minute_of(s, st.end);
    o += csv_text(s.robots[st.robot].name) + "," + std::to_string(a / 1440 + 1) + "," + hhmm(a) +
         "," + std::to_string(b / 1440 + 1) + "," + hhmm(b) + "," +
         csv_text(s.places[st.place].name) + "," + activity(s, st.place) + "," +
         std::to_string(st.first) + "," + std::to_string(st.end - 1) + "\n";
  }
  return o;
}

int64_t days_since_epoch(const CalendarDate& date) {
  return days_from_civil(date.year, date.month, date.day);
}

bool parse_calendar_date(const std::string& text, CalendarDate& out) {
  int y = 0, m = 0, d = 0;
  char tail = 0;
  if (text.size() != 10 || std::sscanf(text.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &tail) != 3)
    return false;
  if (y < 1 || m < 1 || m > 12 || d < 1) return false;
  const CalendarDate back = civil_from_days(days_from_civil(y, m, d));
  if (back.year != y || back.month != m || back.day != d) return false;  // e.g. 02-30
  out = {y, m, d};
  return true;
}

std::string icalendar(const Scenario& s, const Schedule& schedule, const CalendarDate& first_day,
                      const std::vector<uint32_t>& robots) {
  std::vector<char> wanted(s.robots.size(), robots.empty() ? 1 : 0);
  for (uint32_t r : robots) wanted[r] = 1;
  std::string o;
  ical_line(o, "BEGIN:VCALENDAR");
  ical_line(o, "VERSION:2.0");
  ical_line(o, "PRODID:-//recur//robot schedule//EN");
  ical_line(o, "CALSCALE:GREGORIAN");
  std::string calname = s.name;
  if (robots.size() == 1) calname += " " + s.robots[robots.front()].name;
  ical_line(o, "X-WR-CALNAME:" + ical_text(calname));
  // DTSTAMP must be a UTC time; the first day's midnight keeps the file reproducible.
  const std::string stamp = ical_time(first_day, 0) + "Z";
  const std::string rule = "RRULE:" + rrule(s);
  for (const Stay& st : stays(s, schedule)) {
    // A step inside a door of several steps is travel, not an appointment at a place.
    if (!wanted[st.robot] || s.is_transit(st.place)) continue;
    const std::string& robot = s.robots[st.robot].name;
    const std::string& place = s.places[st.place].name;
    const bool charger = s.is_charger(st.place);
    ical_line(o, "BEGIN:VEVENT");
    ical_line(o, "UID:" + ical_text(file_name_part(s.name) + "-" + file_name_part(robot) + "-" +
                                    std::to_string(st.first) + "@recur"));
    ical_line(o, "DTSTAMP:" + stamp);
    ical_line(o, "DTSTART:" + ical_time(first_day, minute_of(s, st.first)));
    ical_line(o, "DTEND:" + ical_time(first_day, minute_of(s, st.end)));
    ical_line(o, rule);
    ical_line(o, "SUMMARY:" + ical_text(robot + (charger ? " charging at " : " visits ") + place));
    ical_line(o, "LOCATION:" + ical_text(place));
    ical_line(o, "CATEGORIES:" + std::string(charger ? "CHARGING" : "VISIT"));
    ical_line(o, "DESCRIPTION:" + ical_text("steps " + std::to_string(st.first) + ".." +
                                            std::to_string(st.end - 1) + " of " +
                                            std::to_string(s.time.period)));
    ical_line(o, "END:VEVENT");
  }
  ical_line(o, "END:VCALENDAR");
  return o;
}

std::string waypoints_json(const Scenario& s, const Schedule& schedule) {
  std::string o = "{\"format\": \"recur-waypoints-1\", \"scenario\": " + json_string(s.name) +
                  ", \"step_minutes\": " + std::to_string(s.time.step_minutes) +
                  ", \"period_steps\": " + std::to_string(s.time.period) + ", \"robots\": {";
  const std::vector<Stay> all = stays(s, schedule);
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    o += std::string(r ? ", " : "") + json_string(s.robots[r].name) + ": [";
    bool first = true;
    for (const Stay& st : all) {
      // The navigation stack drives through a transit place: it has no pose of its own.
      if (st.robot != r || s.is_transit(st.place)) continue;
      const int64_t a = minute_of(s, st.first), b = minute_of(s, st.end);
      o += std::string(first ? "" : ", ") + "{\"place\": " + json_string(s.places[st.place].name) +
           ", \"step\": " + std::to_string(st.first) +
           ", \"day\": " + std::to_string(a / 1440 + 1) + ", \"arrive\": \"" + hhmm(a) +
           "\", \"leave\": \"" + hhmm(b) + "\", \"dwell_s\": " + std::to_string((b - a) * 60) + "}";
      first = false;
    }
    o += "]";
  }
  return o + "}}\n";
}

std::string file_name_part(const std::string& name) {
  std::string o;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    o += ok ? c : '_';
  }
  if (o.empty() || o == "." || o == "..") o = "_" + o;
  return o;
}

}  // namespace recur::scenario
