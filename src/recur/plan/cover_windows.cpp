#include "recur/plan/cover_windows.h"

#include <algorithm>

namespace recur::plan {

using scenario::PlanProblem;
using scenario::PlanRoom;

namespace {

// Runs of `length` consecutive steps of 1..T: all of them inside 1..T, and with `cyclic`
// also those wrapping from T to 1. A run longer than T is the whole period.
void add_runs(RoomCover& out, int room, int T, int length, bool cyclic, const char* why) {
  if (length >= T) {
    CoverWindow w{room, {}, why};
    for (int t = 1; t <= T; ++t) w.steps.push_back(t);
    out.windows.push_back(std::move(w));
    return;
  }
  const int last_start = cyclic ? T : T - length + 1;
  for (int s = 1; s <= last_start; ++s) {
    CoverWindow w{room, {}, why};
    for (int i = 0; i < length; ++i) w.steps.push_back((s - 1 + i) % T + 1);
    out.windows.push_back(std::move(w));
  }
}

// The windows of a problem with a start state (replanning): room j has contamination c at
// step t0 and may be visited at steps t0+1..T only; its ω is fixed (the rejoin target).
// Without a visit it reaches c + s * rate at step t0 + s, so the first visit is due by step
// t0 + F + 1 with F = (limit - 1 - c) / rate; every run of K + 1 steps within t0+1..T holds a
// visit; and with ωC a visit falls in T - ω/rate .. T unless c + (T - t0) * rate <= ω
// already. A place closed by a robot that is down can hold no visit: its room is kept only
// when it needs none.
void start_state_windows(const PlanProblem& problem, bool room_recurrence, int max_contamination,
                         RoomCover& out) {
  const scenario::PlanStart& start = *problem.initial;
  const int T = problem.period, t0 = start.step;
  for (size_t j = 0; j < problem.rooms.size(); ++j) {
    const PlanRoom& room = problem.rooms[j];
    const std::string& name = problem.places[room.place].name;
    int limit = room.threshold;
    if (max_contamination >= 0) limit = std::min(limit, max_contamination + 1);
    const int c = start.contamination[j];
    const int w = room.omega.value_or(limit - 1);
    const int room_index = static_cast<int>(j);
    const bool closed =
        std::find(start.closed.begin(), start.closed.end(), room.place) != start.closed.end();
    if (c >= limit) {
      out.impossible.push_back(name + ": its contamination " + std::to_string(c) + " at step " +
                               std::to_string(t0) + " is not below its limit " +
                               std::to_string(limit));
      out.impossible_at.push_back({room_index, t0, "CT", true});
      continue;
    }
    std::vector<CoverWindow> mine;
    if (room.rate <= 0) {
      // It keeps c until a visit cleans it (to 0 for good): above its ω, one visit is due.
      if (room_recurrence && c > w) {
        CoverWindow e{room_index, {}, "omegaC"};
        for (int t = t0 + 1; t <= T; ++t) e.steps.push_back(t);
        mine.push_back(std::move(e));
      }
    } else {
      const int first = t0 + (limit - 1 - c) / room.rate + 1;
      if (first <= T) {
        CoverWindow f{room_index, {}, "CT before the first visit"};
        for (int t = t0 + 1; t <= first; ++t) f.steps.push_back(t);
        mine.push_back(std::move(f));
      }
      const int K = (limit - 1) / room.rate;
      for (int s = t0 + 1; s + K <= T; ++s) {
        CoverWindow r{room_index, {}, "CT"};
        for (int t = s; t <= s + K; ++t) r.steps.push_back(t);
        mine.push_back(std::move(r));
      }
      if (room_recurrence && c + (T - t0) * room.rate > w) {
        CoverWindow e{room_index, {}, "omegaC"};
        for (int t = std::max(t0 + 1, T - w / room.rate); t <= T; ++t) e.steps.push_back(t);
        mine.push_back(std::move(e));
      }
    }
    if (closed && !mine.empty()) {
      const CoverWindow& due = mine.front();
      out.impossible.push_back(name +
                               ": a robot that is down stands in it, so nobody can clean "
                               "it, and it needs a visit by step " +
                               std::to_string(due.steps.back()) + " (" + due.why + ")");
      out.impossible_at.push_back({room_index, due.why == "omegaC" ? T : due.steps.back(),
                                   due.why == "omegaC" ? "omegaC" : "CT", true});
      continue;
    }
    for (CoverWindow& win : mine) out.windows.push_back(std::move(win));
  }
}

}  // namespace

RoomCover cover_windows(const PlanProblem& problem, bool room_recurrence, int max_contamination) {
  RoomCover out;
  if (problem.initial) {
    start_state_windows(problem, room_recurrence, max_contamination, out);
    return out;
  }
  const int T = problem.period;
  for (size_t j = 0; j < problem.rooms.size(); ++j) {
    const PlanRoom& room = problem.rooms[j];
    const std::string& name = problem.places[room.place].name;
    int limit = room.threshold;  // contamination must stay below this
    if (max_contamination >= 0) limit = std::min(limit, max_contamination + 1);
    const int room_index = static_cast<int>(j);
    if (room.rate <= 0) {
      if (room.omega && *room.omega >= limit)
        out.impossible.push_back(name + ": its omega " + std::to_string(*room.omega) +
                                 " is not below its limit " + std::to_string(limit));
      if (room.omega && *room.omega >= limit)
        out.impossible_at.push_back({room_index, 0, "CT", true});
      continue;
    }
    const int K = (limit - 1) / room.rate;  // longest run without a visit after one
    if (!room.omega && room_recurrence) {
      add_runs(out, room_index, T, K + 1, true, "CT");
      continue;
    }
    const int w = room.omega.value_or(0);
    if (w >= limit) {
      out.impossible.push_back(name + ": its omega " + std::to_string(w) +
                               " is not below its limit " + std::to_string(limit));
      out.impossible_at.push_back({room_index, 0, "CT", true});
      continue;
    }
    const int first = (limit - 1 - w) / room.rate + 1;  // the first visit is due by then
    if (first <= T) {
      CoverWindow c{room_index, {}, "CT before the first visit"};
      for (int t = 1; t <= first; ++t) c.steps.push_back(t);
      out.windows.push_back(std::move(c));
    }
    if (K + 1 <= T) add_runs(out, room_index, T, K + 1, false, "CT");
    if (room_recurrence) {
      CoverWindow e{room_index, {}, "omegaC"};
      for (int t = std::max(1, T - w / room.rate); t <= T; ++t) e.steps.push_back(t);
      out.windows.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<int> room_omega_of(const PlanProblem& problem,
                               const std::vector<std::vector<int>>& place, bool room_recurrence) {
  const int T = problem.period;
  std::vector<int> omega;
  for (const PlanRoom& room : problem.rooms) {
    if (room.omega) {
      omega.push_back(*room.omega);
      continue;
    }
    if (!room_recurrence || room.rate <= 0) {
      omega.push_back(0);
      continue;
    }
    int last = 0;  // last step in 1..T holding a robot
    for (int t = 1; t <= T; ++t)
      if (std::find(place[t].begin(), place[t].end(), room.place) != place[t].end()) last = t;
    omega.push_back(last == 0 ? 0 : (T - last) * room.rate);
  }
  return omega;
}

}  // namespace recur::plan
