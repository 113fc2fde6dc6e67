// The step of the disturbed chain. Order within a step (docs/robustness.md, "Meaning"):
// overruns are drawn first (they decide which rooms are in use), then each robot fails,
// waits out a delayed move or follows its plan, then each room not cleaned grows by its
// rate plus its extra contamination. A robot that lags behind its plan catches up by
// skipping the plan's waits.
#include "recur/scenario/robustness_model.h"

#include <algorithm>

#include "recur/base/error.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

DisturbedModel::DisturbedModel(const Scenario& s, const Schedule& plan, const Omega& omega)
    : s_(s), plan_(plan), omega_(omega), T_(s.period()) {
  RECUR_REQUIRE(plan.place.size() == T_ + 1, "a schedule has T+1 rows");
  const Disturbances& d = s.disturbances;
  rooms_ = d.rooms;
  rooms_.resize(s.rooms.size());
  robots_ = d.robots;
  robots_.resize(s.robots.size());
  delay_ = d.move_delay;
  nominal_use_.assign(s.rooms.size(), std::vector<bool>(T_, false));
  for (uint32_t i = 0; i < s.rooms.size(); ++i)
    for (uint32_t t : s.rooms[i].blocked_steps) nominal_use_[i][t] = true;
  for (const std::string& id : requirement_ids()) {
    const bool room = id == "omegaC" || id == "CT" || id == "UT";
    const size_t n = room ? s.rooms.size() : s.robots.size();
    for (uint32_t i = 0; i < n; ++i)
      subjects_.push_back({id, room ? s.rooms[i].name : s.robots[i].name, i, room});
  }
}

PlaceId DisturbedModel::place_at(uint32_t robot, int64_t index) const {
  // The plan repeats: index T is the plan's last row, index T + u (u >= 1) its row u
  // (the constructor's caller guarantees row T = row 0 when more than one period is run).
  if (index <= static_cast<int64_t>(T_)) return plan_.place[static_cast<size_t>(index)][robot];
  const int64_t u = index % T_;
  return plan_.place[u == 0 ? T_ : static_cast<size_t>(u)][robot];
}

DisturbedState DisturbedModel::initial() const {
  DisturbedState x;
  const size_t k = s_.robots.size(), m = s_.rooms.size();
  x.index.assign(k, 0);
  x.down.assign(k, 0);
  x.charge = omega_.robot_charge;
  x.contamination = omega_.room_contamination;
  x.overrun.assign(m, 0);
  x.stopped = std::find(x.charge.begin(), x.charge.end(), 0) != x.charge.end();
  return x;
}

bool DisturbedModel::in_use(const DisturbedState& x, uint32_t room, uint64_t g) const {
  return nominal_use_[room][g % T_] || x.overrun[room] > 0;
}

DisturbedState DisturbedModel::step(const DisturbedState& x, uint64_t g,
                                    const Chooser& choose) const {
  if (x.stopped) return x;
  DisturbedState y = x;
  const uint64_t g1 = g + 1;
  const uint32_t s1 = static_cast<uint32_t>(g1 % T_);
  const size_t k = s_.robots.size(), m = s_.rooms.size();
  // Overruns: a window that ended at s1 - 1 draws how long it overruns; none crosses the
  // end of the period.
  for (size_t i = 0; i < m; ++i) {
    int64_t left = std::max<int64_t>(x.overrun[i] - 1, 0);
    if (s1 == 0) {
      left = 0;
    } else if (nominal_use_[i][s1 - 1] && !nominal_use_[i][s1] && !rooms_[i].overrun.trivial()) {
      const auto& o = rooms_[i].overrun.outcomes;
      std::vector<double> p;
      p.reserve(o.size());
      for (const auto& [v, q] : o) p.push_back(q);
      const size_t c = o.size() == 1 ? 0 : choose(p);
      left = std::max(left, o[c].first);
    }
    y.overrun[i] = left;
  }
  std::vector<bool> cleaned(m, false);
  for (uint32_t r = 0; r < k; ++r) {
    const Robot& b = s_.robots[r];
    bool working = true;
    if (x.down[r] > 0) {
      working = false;
      y.down[r] = x.down[r] == kDownDay ? (s1 == 0 ? 0 : kDownDay) : x.down[r] - 1;
    } else if (robots_[r].probability > 0) {
      const double q = robots_[r].probability;
      if (choose({1 - q, q}) == 1) {
        working = false;
        const auto& d = robots_[r].down_steps;
        y.down[r] = d ? static_cast<int64_t>(*d) - 1 : (s1 == 0 ? 0 : kDownDay);
      }
    }
    if (!working) continue;  // stays, neither cleans nor uses its battery
    int64_t i = x.index[r];
    const PlaceId here = place_at(r, i), next = place_at(r, i + 1);
    if (next == here || delay_ <= 0 || choose({1 - delay_, delay_}) == 0) ++i;
    // Catch up: the plan's waits where the robot already is are skipped while it lags.
    while (i < static_cast<int64_t>(g1) && place_at(r, i + 1) == place_at(r, i)) ++i;
    y.index[r] = i;
    const PlaceId p = place_at(r, i);
    if (s_.is_charger(p)) {
      y.charge[r] = std::min(x.charge[r] + b.charge, b.capacity);
    } else {
      y.charge[r] = std::max<int64_t>(x.charge[r] - b.discharge, 0);
      cleaned[s_.places[p].index] = true;
    }
  }
  for (uint32_t i = 0; i < m; ++i) {
    const Room& room = s_.rooms[i];
    if (cleaned[i]) {
      y.contamination[i] = 0;
      continue;
    }
    int64_t extra = 0;
    const RoomDisturbance& rd = rooms_[i];
    if (!rd.extra.trivial() && (!rd.extra_in_use_only || in_use(y, i, g1))) {
      const auto& o = rd.extra.outcomes;
      std::vector<double> p;
      p.reserve(o.size());
      for (const auto& [v, q] : o) p.push_back(q);
      extra = o[o.size() == 1 ? 0 : choose(p)].first;
    }
    y.contamination[i] = std::min(x.contamination[i] + room.rate + extra, room.threshold);
  }
  y.stopped = std::find(y.charge.begin(), y.charge.end(), 0) != y.charge.end();
  return y;
}

bool DisturbedModel::violated(const RiskSubject& who, const DisturbedState& x,
                              const DisturbedState& y, uint64_t g) const {
  const bool period_end = g > 0 && g % T_ == 0;
  const uint32_t i = who.index;
  const std::string& id = who.id;
  if (id == "BC") return y.charge[i] == 0;
  if (id == "CT") return y.contamination[i] >= s_.rooms[i].threshold;
  if (id == "UT") {
    if (!in_use(y, i, g)) return false;
    for (uint32_t r = 0; r < s_.robots.size(); ++r)
      if (place(y, r) == s_.rooms[i].place) return true;
    return false;
  }
  if (id == "FR") return period_end && place(y, i) != s_.robots[i].start;
  if (id == "omegaR") return period_end && y.charge[i] < omega_.robot_charge[i];
  if (id == "omegaC") return period_end && y.contamination[i] > omega_.room_contamination[i];
  if (id == "MOVE") {
    const PlaceId a = place(x, i), z = place(y, i);
    for (uint32_t q = 0; q < s_.robots.size(); ++q) {
      if (q == i) continue;
      const PlaceId qa = place(x, q), qz = place(y, q);
      if (qz == z || (a != z && qa == z && qz == a)) return true;
    }
    return false;
  }
  return false;
}

bool DisturbedModel::any_violated(const DisturbedState& x, const DisturbedState& y, uint64_t g,
                                  bool safety_only) const {
  for (const RiskSubject& who : subjects_)
    if ((!safety_only || who.safety()) && violated(who, x, y, g)) return true;
  return false;
}

}  // namespace recur::scenario
