// Task requests in the shape of rmf_api_msgs/schemas/robot_task_request.json and
// task_request.json, with the descriptions of rmf_fleet_adapter's task_description__clean
// ({"zone"}) and task_description__patrol ({"places", "rounds"}). Each request is for one
// named robot of one fleet: the schedule decides who goes where, so no fleet should bid.
#include "recur/formats/rmf_tasks.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

namespace recur::formats {

namespace {

using json = nlohmann::ordered_json;

int64_t minute_of(const scenario::Scenario& s, uint32_t step) {
  return s.time.start_minute + static_cast<int64_t>(step) * s.time.step_minutes;
}

std::string hhmm(int64_t minute) {
  char b[8];
  std::snprintf(b, sizeof b, "%02d:%02d", static_cast<int>(minute % 1440 / 60),
                static_cast<int>(minute % 60));
  return b;
}

// A place where a robot does its work: a room, not a charger nor a transit place inside a
// door of several steps (there the robot is driving).
bool is_visit(const scenario::Scenario& s, scenario::PlaceId p) {
  return !s.is_charger(p) && !s.is_transit(p);
}

json robot_request(const scenario::Scenario& s, const TaskOptions& o, uint32_t robot,
                   const char* category, json description, uint32_t first, uint32_t end) {
  const int64_t a = minute_of(s, first), b = minute_of(s, end);
  json request = {
      {"category", category},
      {"description", std::move(description)},
      {"unix_millis_earliest_start_time", unix_millis(o.day, a)},
      {"requester", "recur"},
      {"labels",
       json::array({"recur", "scenario=" + s.name,
                    "steps=" + std::to_string(first) + "-" + std::to_string(end - 1),
                    "day=" + std::to_string(a / 1440 + 1), "start=" + hhmm(a), "end=" + hhmm(b)})},
  };
  return {{"type", "robot_task_request"},
          {"robot", s.robots[robot].name},
          {"fleet", o.fleet},
          {"request", std::move(request)}};
}

}  // namespace

int64_t unix_millis(const scenario::CalendarDate& day, int64_t minute) {
  return (scenario::days_since_epoch(day) * 1440 + minute) * 60 * 1000;
}

std::string rmf_clean_tasks(const scenario::Scenario& s, const scenario::Schedule& schedule,
                            const TaskOptions& o) {
  json out = json::array();
  for (const scenario::Stay& st : scenario::stays(s, schedule)) {
    if (!is_visit(s, st.place)) continue;
    out.push_back(robot_request(s, o, st.robot, "clean", {{"zone", s.places[st.place].name}},
                                st.first, st.end));
  }
  return out.dump(2) + "\n";
}

std::string rmf_patrol_tasks(const scenario::Scenario& s, const scenario::Schedule& schedule,
                             const TaskOptions& o) {
  json out = json::array();
  const std::vector<scenario::Stay> all = scenario::stays(s, schedule);
  // A trip: the stays of one robot between two stays on chargers (or the period's ends).
  for (size_t i = 0; i < all.size();) {
    if (s.is_charger(all[i].place)) {
      ++i;
      continue;
    }
    size_t j = i;
    json places = json::array();
    while (j < all.size() && all[j].robot == all[i].robot && !s.is_charger(all[j].place)) {
      if (is_visit(s, all[j].place))
        places.push_back({{"waypoint", s.places[all[j].place].name},
                          {"hold_for", (all[j].end - all[j].first) * s.time.step_minutes * 60}});
      ++j;
    }
    if (!places.empty())
      out.push_back(robot_request(s, o, all[i].robot, "patrol",
                                  {{"places", std::move(places)}, {"rounds", 1}}, all[i].first,
                                  all[j - 1].end));
    i = j;
  }
  return out.dump(2) + "\n";
}

}  // namespace recur::formats
