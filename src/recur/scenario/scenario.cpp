#include "recur/scenario/scenario.h"

#include <algorithm>
#include <cstdio>

namespace recur::scenario {

std::optional<PlaceId> Scenario::find_place(const std::string& n) const {
  for (PlaceId p = 0; p < places.size(); ++p)
    if (places[p].name == n) return p;
  return std::nullopt;
}

std::optional<uint32_t> Scenario::find_robot(const std::string& n) const {
  for (uint32_t r = 0; r < robots.size(); ++r)
    if (robots[r].name == n) return r;
  return std::nullopt;
}

namespace {

template <class Item>
std::vector<std::string> names_of(const std::vector<Item>& items) {
  std::vector<std::string> out;
  out.reserve(items.size());
  for (const Item& item : items) out.push_back(item.name);
  return out;
}

}  // namespace

std::vector<std::string> Scenario::place_names() const { return names_of(places); }
std::vector<std::string> Scenario::charger_names() const { return names_of(chargers); }
std::vector<std::string> Scenario::room_names() const { return names_of(rooms); }
std::vector<std::string> Scenario::robot_names() const { return names_of(robots); }

bool Scenario::adjacent(PlaceId p, PlaceId q) const {
  for (const Door& d : doors)
    if ((d.a == p && d.b == q) || (d.a == q && d.b == p)) return true;
  return false;
}

std::vector<PlaceId> Scenario::moves_from(PlaceId p) const {
  std::vector<PlaceId> out{p};
  for (const Door& d : doors) {
    if (d.a == p) out.push_back(d.b);
    if (d.b == p) out.push_back(d.a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool Scenario::blocked(uint32_t room, uint32_t step) const {
  const auto& b = rooms[room].blocked_steps;
  return std::binary_search(b.begin(), b.end(), step);
}

std::string clock_text(int64_t minute) {
  int64_t m = ((minute % 1440) + 1440) % 1440;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d:%02d", static_cast<int>(m / 60), static_cast<int>(m % 60));
  return buf;
}

void index_places(Scenario& s) {
  s.places.clear();
  auto add_charger = [&](uint32_t c) {
    s.chargers[c].place = static_cast<PlaceId>(s.places.size());
    s.places.push_back({s.chargers[c].name, PlaceKind::Charger, c});
  };
  if (!s.chargers.empty()) add_charger(0);
  for (uint32_t r = 0; r < s.rooms.size(); ++r) {
    s.rooms[r].place = static_cast<PlaceId>(s.places.size());
    s.places.push_back({s.rooms[r].name, PlaceKind::Room, r});
  }
  for (uint32_t c = 1; c < s.chargers.size(); ++c) add_charger(c);
}

bool windows_overlap(const Window& x, const Window& y, int64_t period_minutes) {
  for (int64_t shift : {-period_minutes, int64_t{0}, period_minutes})
    if (x.begin_minute < y.end_minute + shift && y.begin_minute + shift < x.end_minute) return true;
  return false;
}

std::vector<uint32_t> blocked_steps(const Time& time, const std::vector<Window>& windows) {
  std::vector<uint32_t> out;
  const int64_t length = static_cast<int64_t>(time.period) * time.step_minutes;
  for (uint32_t t = 0; t < time.period; ++t) {
    const Window step{time.start_minute + static_cast<int64_t>(t) * time.step_minutes,
                      time.start_minute + static_cast<int64_t>(t + 1) * time.step_minutes, ""};
    for (const Window& w : windows) {
      if (windows_overlap(step, w, length)) {
        out.push_back(t);
        break;
      }
    }
  }
  return out;
}

}  // namespace recur::scenario
