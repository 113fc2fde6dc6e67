// The simulator: one pass over the schedule with integers only. Step t -> t+1 applies the
// paper's Table 1 to every robot and room at once (Ba..Db); a state with an empty battery is
// final, as error_or_final makes it in the models, so later steps repeat it.
#include "recur/scenario/simulate.h"

#include <algorithm>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

std::string num(int64_t v) { return std::to_string(v); }

int64_t step_charge(const Robot& r, bool on_charger, int64_t c) {
  return on_charger ? std::min(c + r.charge, r.capacity) : std::max<int64_t>(c - r.discharge, 0);
}

int64_t step_contamination(const Room& r, bool cleaned, int64_t d) {
  return cleaned ? 0 : std::min(d + r.rate, r.threshold);
}

bool fell_back(const std::vector<bool>& flags, size_t i) { return i < flags.size() && flags[i]; }

// At one step, the failure that causes others first: an illegal move, an empty battery
// (everything stops), a room entered while in use, a threshold reached; then the
// end-of-period requirements, which are consequences.
int causal_rank(const std::string& id) {
  static const std::vector<std::string> order = {"MOVE", "BC",     "UT",    "CT",
                                                 "FR",   "omegaR", "omegaC"};
  const auto it = std::find(order.begin(), order.end(), id);
  return static_cast<int>(it - order.begin());
}

void require_shape(const Scenario& s, const Schedule& schedule) {
  RECUR_REQUIRE(schedule.place.size() == s.period() + 1, "a schedule has T+1 rows");
  for (const auto& row : schedule.place) {
    RECUR_REQUIRE(row.size() == s.robots.size(), "a schedule row has one place per robot");
    for (PlaceId p : row) RECUR_REQUIRE(p < s.places.size(), "a schedule names known places");
  }
}

}  // namespace

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Incorrect:
      return "incorrect";
    case Verdict::Correct:
      return "correct";
    case Verdict::Recurrent:
      return "recurrent";
  }
  return "incorrect";
}

std::string verdict_label(Verdict v) {
  switch (v) {
    case Verdict::Incorrect:
      return "unsafe";
    case Verdict::Correct:
      return "not recurrent";
    case Verdict::Recurrent:
      return "recurrent";
  }
  return "unsafe";
}

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::Incorrect:
      return "unsafe: a safety requirement fails (JSON verdict \"incorrect\")";
    case Verdict::Correct:
      return "not recurrent: safe for one period only, the schedule cannot repeat (JSON verdict "
             "\"correct\")";
    case Verdict::Recurrent:
      return "recurrent: safe, and the schedule repeats every period";
  }
  return "unsafe";
}

std::vector<RequirementResult> failures_in_time_order(
    const std::vector<RequirementResult>& results) {
  std::vector<RequirementResult> out;
  for (const auto& q : results)
    if (!q.holds) out.push_back(q);
  std::stable_sort(out.begin(), out.end(),
                   [](const RequirementResult& a, const RequirementResult& b) {
                     const uint32_t sa = a.first_step.value_or(0), sb = b.first_step.value_or(0);
                     if (sa != sb) return sa < sb;
                     return causal_rank(a.id) < causal_rank(b.id);
                   });
  return out;
}

Trace run(const Scenario& s, const Schedule& schedule, const Omega& start) {
  require_shape(s, schedule);
  const uint32_t T = s.period();
  const size_t k = s.robots.size(), m = s.rooms.size();
  Trace tr;
  tr.position.push_back(schedule.place[0]);
  tr.charge.push_back(start.robot_charge);
  tr.contamination.push_back(start.room_contamination);
  for (uint32_t t = 0; t < T; ++t) {
    const auto& c = tr.charge.back();
    bool empty = std::find(c.begin(), c.end(), 0) != c.end();
    if (empty) {
      if (!tr.stopped) tr.stopped = t;
      tr.position.push_back(tr.position.back());
      tr.charge.push_back(tr.charge.back());
      tr.contamination.push_back(tr.contamination.back());
      continue;
    }
    const auto& next = schedule.place[t + 1];
    std::vector<int64_t> c2(k), d2(m);
    std::vector<bool> cleaned(m, false);
    for (size_t r = 0; r < k; ++r) {
      c2[r] = step_charge(s.robots[r], s.is_charger(next[r]), c[r]);
      if (!s.is_charger(next[r])) cleaned[s.places[next[r]].index] = true;
    }
    const auto& d = tr.contamination.back();
    for (size_t i = 0; i < m; ++i) d2[i] = step_contamination(s.rooms[i], cleaned[i], d[i]);
    tr.position.push_back(next);
    tr.charge.push_back(std::move(c2));
    tr.contamination.push_back(std::move(d2));
  }
  if (!tr.stopped) {
    const auto& c = tr.charge.back();
    if (std::find(c.begin(), c.end(), 0) != c.end()) tr.stopped = T;
  }
  return tr;
}

WorstShare worst_share(const Scenario& s, const Trace& trace) {
  WorstShare w;
  int64_t best_threshold = 1;
  for (size_t i = 0; i < s.rooms.size(); ++i) {
    int64_t peak = 0;
    for (const auto& row : trace.contamination) peak = std::max(peak, row[i]);
    const int64_t thr = std::max<int64_t>(1, s.rooms[i].threshold);
    // peak / thr > w.peak / best_threshold, exactly.
    if (i == 0 || peak * best_threshold > w.peak * thr) {
      w.room = i;
      w.peak = peak;
      best_threshold = thr;
    }
  }
  w.share = static_cast<double>(w.peak) / static_cast<double>(best_threshold);
  return w;
}

namespace {

// resolve_omega, and which auto values fell back to the most favourable start.
struct Resolved {
  Omega omega;
  std::vector<bool> robot_fell_back, room_fell_back;
};

Resolved resolve(const Scenario& s, const Schedule& schedule) {
  require_shape(s, schedule);
  const uint32_t T = s.period();
  Resolved out;
  Omega& o = out.omega;
  out.robot_fell_back.assign(s.robots.size(), false);
  out.room_fell_back.assign(s.rooms.size(), false);
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    const Robot& b = s.robots[r];
    if (b.omega) {
      o.robot_charge.push_back(*b.omega);
      continue;
    }
    // The charge map of one period, on the robot's own places (no stop: a fixed point of the
    // pure map; the check from it then reports any empty battery).
    auto f = [&](int64_t c) {
      for (uint32_t t = 0; t < T; ++t) c = step_charge(b, s.is_charger(schedule.place[t + 1][r]), c);
      return c;
    };
    // The greatest fixed point of f on [0, capacity]. Every step c -> min(c + charge,
    // capacity) or max(c - discharge, 0) is monotone with slope 0 or 1, and so is f; hence
    // f(c) - c never increases with c, the post-fixed points {c : f(c) >= c} are the
    // prefix [0, gfp], and a binary search finds gfp in O(T log capacity). Iterating
    // c <- f(c) from the capacity would take up to capacity / (net loss) periods: minutes
    // for a battery of 10^9 units.
    int64_t lo = 0, hi = b.capacity;  // f(lo) >= lo holds: f(0) >= 0
    while (lo < hi) {
      const int64_t mid = lo + (hi - lo + 1) / 2;
      if (f(mid) >= mid)
        lo = mid;
      else
        hi = mid - 1;
    }
    const int64_t c = lo;
    // Safe from the fixed point (the robot's own battery never empties)?
    bool safe = c >= 1;
    for (uint32_t t = 0, x = static_cast<uint32_t>(c); safe && t < T; ++t) {
      int64_t y = step_charge(b, s.is_charger(schedule.place[t + 1][r]), x);
      safe = y > 0;
      x = static_cast<uint32_t>(y);
    }
    o.robot_charge.push_back(safe ? c : b.capacity);
    out.robot_fell_back[r] = !safe;
  }
  for (uint32_t i = 0; i < s.rooms.size(); ++i) {
    const Room& room = s.rooms[i];
    if (room.omega) {
      o.room_contamination.push_back(*room.omega);
      continue;
    }
    auto g = [&](int64_t d) {
      for (uint32_t t = 0; t < T; ++t) {
        bool cleaned = false;
        for (PlaceId p : schedule.place[t + 1]) cleaned = cleaned || p == room.place;
        d = step_contamination(room, cleaned, d);
      }
      return d;
    };
    // The least fixed point of g on [0, threshold], by the same argument: g(d) - d never
    // increases, so the pre-fixed points {d : g(d) <= d} are the suffix [lfp, threshold]
    // (g(threshold) <= threshold, as contamination is capped there).
    int64_t lo = 0, hi = room.threshold;
    while (lo < hi) {
      const int64_t mid = lo + (hi - lo) / 2;
      if (g(mid) <= mid)
        hi = mid;
      else
        lo = mid + 1;
    }
    const int64_t d = lo;
    // Safe from the fixed point (the room never reaches its threshold)?
    bool safe = d < room.threshold;
    for (uint32_t t = 0, x = static_cast<uint32_t>(d); safe && t < T; ++t) {
      bool cleaned = false;
      for (PlaceId p : schedule.place[t + 1]) cleaned = cleaned || p == room.place;
      int64_t y = step_contamination(room, cleaned, x);
      safe = y < room.threshold;
      x = static_cast<uint32_t>(y);
    }
    o.room_contamination.push_back(safe ? d : 0);
    out.room_fell_back[i] = !safe;
  }
  return out;
}

}  // namespace

Omega resolve_omega(const Scenario& s, const Schedule& schedule) {
  return resolve(s, schedule).omega;
}

Verdict classify(const std::vector<RequirementResult>& results) {
  bool safe = true, recurrent = true;
  for (const auto& r : results) {
    if (r.holds) continue;
    if (r.id == "FR" || r.id == "omegaR" || r.id == "omegaC")
      recurrent = false;
    else
      safe = false;
  }
  return !safe ? Verdict::Incorrect : !recurrent ? Verdict::Correct : Verdict::Recurrent;
}

namespace {

SimulationResult judge(const Scenario& s, const Schedule& schedule, const Omega& omega,
                       const Resolved* resolved);

}  // namespace

SimulationResult simulate(const Scenario& s, const Schedule& schedule) {
  const Resolved r = resolve(s, schedule);
  return judge(s, schedule, r.omega, &r);
}

SimulationResult simulate(const Scenario& s, const Schedule& schedule, const Omega& omega) {
  return judge(s, schedule, omega, nullptr);
}

namespace {

// The simulation and every requirement's verdict; `resolved`, when ω was resolved here,
// says which auto values fell back, so that the messages can say so.
SimulationResult judge(const Scenario& s, const Schedule& schedule, const Omega& omega,
                       const Resolved* resolved) {
  require_shape(s, schedule);
  RECUR_REQUIRE(omega.robot_charge.size() == s.robots.size() &&
                    omega.room_contamination.size() == s.rooms.size(),
                "omega has one value per robot and room");
  const uint32_t T = s.period();
  const uint32_t k = static_cast<uint32_t>(s.robots.size());
  const uint32_t m = static_cast<uint32_t>(s.rooms.size());
  SimulationResult out;
  out.omega = omega;
  out.trace = run(s, schedule, omega);
  const Trace& tr = out.trace;
  auto name = [&](PlaceId p) { return s.places[p].name; };

  // MOVE: the start, doors, collisions and swaps.
  for (uint32_t r = 0; r < k; ++r) {
    RequirementResult res{"MOVE", s.robots[r].name, true, std::nullopt, ""};
    const Robot& b = s.robots[r];
    if (schedule.place[0][r] != b.start) {
      res = {"MOVE", b.name, false, 0u,
             b.name + " starts on " + name(schedule.place[0][r]) + ", not on its charger " +
                 name(b.start)};
    }
    for (uint32_t t = 0; t < T && res.holds; ++t) {
      PlaceId a = schedule.place[t][r], z = schedule.place[t + 1][r];
      if (a != z && !s.adjacent(a, z)) {
        res = {"MOVE", b.name, false, t + 1,
               b.name + " jumps from " + name(a) + " to " + name(z) + " without a door"};
        break;
      }
      for (uint32_t q = 0; q < k && res.holds; ++q) {
        if (q == r) continue;
        PlaceId qa = schedule.place[t][q], qz = schedule.place[t + 1][q];
        if (qz == z && q < r)
          res = {"MOVE", b.name, false, t + 1,
                 b.name + " and " + s.robots[q].name + " are both in " + name(z)};
        else if (a != z && qa == z && qz == a && q < r)
          res = {"MOVE", b.name, false, t + 1,
                 b.name + " and " + s.robots[q].name + " swap places through the door " +
                     name(a) + "-" + name(z)};
      }
    }
    out.legal = out.legal && res.holds;
    out.requirements.push_back(res);
  }
  // FR, omegaR: at T.
  for (uint32_t r = 0; r < k; ++r) {
    const Robot& b = s.robots[r];
    PlaceId p = tr.position[T][r];
    if (p == b.start)
      out.requirements.push_back({"FR", b.name, true, std::nullopt, ""});
    else
      out.requirements.push_back(
          {"FR", b.name, false, T, b.name + " ends in " + name(p) + ", not on " + name(b.start)});
  }
  for (uint32_t r = 0; r < k; ++r) {
    const Robot& b = s.robots[r];
    int64_t c = tr.charge[T][r];
    if (c >= omega.robot_charge[r])
      out.requirements.push_back({"omegaR", b.name, true, std::nullopt, ""});
    else
      out.requirements.push_back(
          {"omegaR", b.name, false, T,
           b.name + " ends with charge " + num(c) + ", below its omega " +
               num(omega.robot_charge[r]) +
               (resolved && fell_back(resolved->robot_fell_back, r)
                    ? " (omega fell back to the full battery: from every charge that repeats "
                      "each period, the battery empties)"
                    : "")});
  }
  for (uint32_t i = 0; i < m; ++i) {
    const Room& room = s.rooms[i];
    int64_t d = tr.contamination[T][i];
    if (d <= omega.room_contamination[i])
      out.requirements.push_back({"omegaC", room.name, true, std::nullopt, ""});
    else
      out.requirements.push_back(
          {"omegaC", room.name, false, T,
           room.name + " ends with contamination " + num(d) + ", above its omega " +
               num(omega.room_contamination[i]) +
               (resolved && fell_back(resolved->room_fell_back, i)
                    ? " (omega fell back to 0, a clean room: from every contamination that "
                      "repeats each period, the room reaches its threshold)"
                    : "")});
  }
  // BC, CT: the first step at which they fail.
  for (uint32_t r = 0; r < k; ++r) {
    RequirementResult res{"BC", s.robots[r].name, true, std::nullopt, ""};
    for (uint32_t t = 0; t <= T; ++t)
      if (tr.charge[t][r] == 0) {
        res = {"BC", s.robots[r].name, false, t,
               s.robots[r].name + "'s battery is empty in " + name(tr.position[t][r])};
        break;
      }
    out.requirements.push_back(res);
  }
  for (uint32_t i = 0; i < m; ++i) {
    const Room& room = s.rooms[i];
    RequirementResult res{"CT", room.name, true, std::nullopt, ""};
    for (uint32_t t = 0; t <= T; ++t)
      if (tr.contamination[t][i] >= room.threshold) {
        res = {"CT", room.name, false, t,
               room.name + " reaches its threshold " + num(room.threshold)};
        break;
      }
    out.requirements.push_back(res);
  }
  for (uint32_t i = 0; i < m; ++i) {
    const Room& room = s.rooms[i];
    RequirementResult res{"UT", room.name, true, std::nullopt, ""};
    for (uint32_t t : room.blocked_steps) {
      for (uint32_t r = 0; r < k && res.holds; ++r)
        if (tr.position[t][r] == room.place)
          res = {"UT", room.name, false, t,
                 s.robots[r].name + " is in " + room.name + " while it is in use (" +
                     clock_text(s.time.start_minute + t * s.time.step_minutes) + ")"};
      if (!res.holds) break;
    }
    out.requirements.push_back(res);
  }
  for (uint32_t t = 0; t < T; ++t)
    for (uint32_t r = 0; r < k; ++r) out.energy += s.robots[r].capacity - tr.charge[t][r];
  out.verdict = classify(out.requirements);
  return out;
}

}  // namespace

}  // namespace recur::scenario
