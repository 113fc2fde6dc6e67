#include "recur/scenario/travel.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace recur::scenario {

std::string transit_name(const std::string& from, const std::string& to, uint32_t k) {
  return from + "~" + to + "." + std::to_string(k);
}

uint64_t travel_steps(double length_m, double speed_mps, int64_t step_minutes) {
  const double q = length_m / (speed_mps * 60.0 * static_cast<double>(step_minutes));
  const double whole = std::round(q);
  const double steps = std::fabs(q - whole) <= 1e-9 * std::max(1.0, whole) ? whole : std::ceil(q);
  return steps < 1 ? 1 : static_cast<uint64_t>(steps);
}

void add_transit_places(Scenario& s) {
  // Names survive re-indexing; PlaceIds of the chargers after the first do not.
  std::vector<std::string> old_names;
  for (const Place& p : s.places) old_names.push_back(p.name);
  const size_t first_transit = s.rooms.size();
  for (const Travel& tr : s.travels)
    for (uint32_t k = 1; k < tr.steps; ++k) {
      Room r;
      r.name = transit_name(tr.from, tr.to, k);
      r.rate = 0;
      r.threshold = 1;
      r.pr = 0;
      r.pr_given = true;
      r.omega = 0;
      r.transit = true;
      r.where = tr.where;
      s.rooms.push_back(r);
    }
  if (s.rooms.size() == first_transit) return;
  index_places(s);
  std::map<std::string, PlaceId> now;
  for (PlaceId p = 0; p < s.places.size(); ++p) now.emplace(s.places[p].name, p);
  auto moved = [&](PlaceId old) { return now.at(old_names[old]); };
  for (Door& d : s.doors) {
    const PlaceId a = moved(d.a), b = moved(d.b);
    d = {std::min(a, b), std::max(a, b)};
  }
  for (Robot& r : s.robots) r.start = moved(r.start);
  for (Travel& tr : s.travels) {
    if (tr.steps <= 1) continue;
    PlaceId prev = now.at(tr.from);
    for (uint32_t k = 1; k <= tr.steps; ++k) {
      const PlaceId next = k < tr.steps ? now.at(transit_name(tr.from, tr.to, k)) : now.at(tr.to);
      if (k < tr.steps) tr.transit.push_back(next);
      s.doors.push_back({std::min(prev, next), std::max(prev, next)});
      prev = next;
    }
  }
}

}  // namespace recur::scenario
