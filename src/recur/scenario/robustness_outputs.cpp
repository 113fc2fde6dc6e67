// The robustness result as text, JSON and CSV (docs/robustness.md, "Outputs"). Exact
// values print with their rounding bounds, Monte Carlo estimates with their 99 % interval.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "recur/base/csv.h"
#include "recur/scenario/format_number.h"
#include "recur/scenario/robustness.h"
#include "recur/scenario/schedule.h"

namespace recur::scenario {

namespace {

std::string fixed(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string shown(const Estimate& e, bool exact) {
  if (exact) {
    const double err = std::max(e.upper - e.value, e.value - e.lower);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.9f (+/- %.1e)", e.value, err);
    return buf;
  }
  return fixed(e.value) + " [" + fixed(e.lower) + ", " + fixed(e.upper) + "]";
}

std::string pad(const std::string& s, size_t w) {
  return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

std::string json_estimate(const Estimate& e) {
  return "{\"value\": " + format_number(e.value) + ", \"lower\": " + format_number(e.lower) +
         ", \"upper\": " + format_number(e.upper) + "}";
}

}  // namespace

std::string robustness_text(const Scenario& s, const RobustnessResult& r) {
  const bool exact = r.method == "exact";
  std::ostringstream o;
  o << "Robustness of the schedule of " << s.name << " under "
    << (r.disturbed ? "the scenario's disturbances" : "no disturbances (the nominal day)") << "\n";
  if (exact)
    o << "Method: exact (the induced Markov chain, at most " << r.largest_layer
      << " states per step; bounds from rounding down and up)\n";
  else
    o << "Method: Monte Carlo (" << r.samples << " runs, seed " << r.seed
      << "; Wilson 99 % intervals)\n";
  if (!r.why.empty()) o << "  (" << r.why << ")\n";
  const std::string n = std::to_string(r.periods);
  o << "\nProbability of a violation\n";
  o << pad("requirement", 12) << pad("subject", 12) << pad("within 1 period", 40)
    << (r.periods > 1 ? "within " + n + " periods" : "") << "\n";
  for (const RequirementRisk& q : r.requirements) {
    o << pad(q.id, 12) << pad(q.subject, 12)
      << (r.periods > 1 ? pad(shown(q.first_period, exact), 40) : shown(q.first_period, exact));
    if (r.periods > 1) o << shown(q.all_periods, exact);
    o << "\n";
  }
  o << "\nRooms (contamination counted up to the threshold)\n";
  o << pad("room", 12) << pad("threshold", 10) << pad("nominal worst", 14) << pad("slack", 7)
    << "expected worst (1 period" << (r.periods > 1 ? "; " + n + " periods" : "") << ")\n";
  for (const RoomRisk& q : r.rooms) {
    o << pad(q.name, 12) << pad(std::to_string(q.threshold), 10)
      << pad(std::to_string(q.nominal_worst), 14)
      << pad(q.slack_steps < 0 ? "none" : std::to_string(q.slack_steps), 7)
      << shown(q.expected_worst_first, exact);
    if (r.periods > 1) o << "; " << shown(q.expected_worst_all, exact);
    o << "\n";
  }
  o << "\nRooms' slack under the disturbances (steps before the threshold at the tightest "
       "point of a day; -1: reached)\n";
  const std::string least = exact ? "least (probability > 0)" : "least seen";
  o << pad("room", 12) << pad("expected (1 period)", 40) << pad(least, 24);
  if (r.periods > 1) o << pad("expected (" + n + " periods)", 40) << least;
  o << "\n";
  for (const RoomRisk& q : r.rooms) {
    o << pad(q.name, 12) << pad(shown(q.expected_slack_first, exact), 40);
    if (r.periods > 1)
      o << pad(std::to_string(q.least_slack_first), 24)
        << pad(shown(q.expected_slack_all, exact), 40) << q.least_slack_all;
    else
      o << q.least_slack_first;
    o << "\n";
  }
  o << "\nRobots\n"
    << pad("robot", 12) << pad("capacity", 10) << pad("nominal least charge", 22) << "slack\n";
  for (const RobotRisk& q : r.robots)
    o << pad(q.name, 12) << pad(std::to_string(q.capacity), 10)
      << pad(std::to_string(q.nominal_least_charge), 22)
      << (q.slack_steps < 0 ? "none" : std::to_string(q.slack_steps)) << "\n";
  o << "\nslack: steps the room could go uncleaned (the battery could go uncharged) at its "
       "tightest point on the nominal day\n";
  return o.str();
}

std::string robustness_json(const Scenario& s, const RobustnessResult& r) {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << json_string(s.name) << ",\n  \"method\": " << json_string(r.method)
    << ",\n  \"why\": " << json_string(r.why) << ",\n  \"periods\": " << r.periods
    << ",\n  \"disturbed\": " << (r.disturbed ? "true" : "false");
  if (r.method == "exact")
    o << ",\n  \"largest_layer\": " << r.largest_layer;
  else
    o << ",\n  \"samples\": " << r.samples << ",\n  \"seed\": " << r.seed
      << ",\n  \"confidence\": 0.99";
  o << ",\n  \"requirements\": [";
  for (size_t i = 0; i < r.requirements.size(); ++i) {
    const RequirementRisk& q = r.requirements[i];
    o << (i ? "," : "") << "\n    {\"id\": " << json_string(q.id)
      << ", \"subject\": " << json_string(q.subject)
      << ", \"first_period\": " << json_estimate(q.first_period)
      << ", \"all_periods\": " << json_estimate(q.all_periods) << "}";
  }
  o << "\n  ],\n  \"rooms\": [";
  for (size_t i = 0; i < r.rooms.size(); ++i) {
    const RoomRisk& q = r.rooms[i];
    o << (i ? "," : "") << "\n    {\"room\": " << json_string(q.name)
      << ", \"threshold\": " << q.threshold << ", \"nominal_worst\": " << q.nominal_worst
      << ", \"slack_steps\": " << q.slack_steps
      << ", \"expected_worst_first_period\": " << json_estimate(q.expected_worst_first)
      << ", \"expected_worst_all_periods\": " << json_estimate(q.expected_worst_all)
      << ", \"expected_slack_first_period\": " << json_estimate(q.expected_slack_first)
      << ", \"expected_slack_all_periods\": " << json_estimate(q.expected_slack_all)
      << ", \"least_slack_first_period\": " << q.least_slack_first
      << ", \"least_slack_all_periods\": " << q.least_slack_all << ",\n     \"fan\": [";
    for (size_t t = 0; t < q.fan.size(); ++t) {
      o << (t ? ", [" : "[");
      for (size_t c = 0; c < q.fan[t].size(); ++c)
        o << (c ? ", " : "") << format_number(q.fan[t][c]);
      o << "]";
    }
    o << "]}";
  }
  o << "\n  ],\n  \"robots\": [";
  for (size_t i = 0; i < r.robots.size(); ++i) {
    const RobotRisk& q = r.robots[i];
    o << (i ? "," : "") << "\n    {\"robot\": " << json_string(q.name)
      << ", \"capacity\": " << q.capacity
      << ", \"nominal_least_charge\": " << q.nominal_least_charge
      << ", \"slack_steps\": " << q.slack_steps << "}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

std::string robustness_csv(const RobustnessResult& r) {
  std::ostringstream o;
  o << "requirement,subject,method,periods,p_first_period,lower,upper,p_all_periods,lower,upper\n";
  for (const RequirementRisk& q : r.requirements)
    o << q.id << "," << csv_text(q.subject) << "," << r.method << "," << r.periods << ","
      << format_number(q.first_period.value) << "," << format_number(q.first_period.lower) << ","
      << format_number(q.first_period.upper) << "," << format_number(q.all_periods.value) << ","
      << format_number(q.all_periods.lower) << "," << format_number(q.all_periods.upper) << "\n";
  return o.str();
}

std::string fan_csv(const Scenario& s, const RobustnessResult& r) {
  std::ostringstream o;
  o << "room,step,q05,q25,q50,q75,q95,mean\n";
  for (size_t i = 0; i < r.rooms.size(); ++i)
    for (size_t t = 0; t < r.rooms[i].fan.size(); ++t) {
      const auto& f = r.rooms[i].fan[t];
      o << csv_text(s.rooms[i].name) << "," << t;
      for (double v : f) o << "," << format_number(v);
      o << "\n";
    }
  return o.str();
}

}  // namespace recur::scenario
