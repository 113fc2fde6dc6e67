// The kept-room analysis of replan_rooms.h: feasibility solves of the exact search (each
// complete), one per room in file order, plus one per lost room to tell "not with the others"
// from "not even alone", and one optimal solve for the steps at which the lost rooms break.
#include "recur/scenario/replan_rooms.h"

#include <algorithm>
#include <string>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

// `p` with the requirements of every room outside `kept` dropped: such a room gets no
// contamination (rate 0) and may end anywhere below its threshold.
PlanProblem keeping(const PlanProblem& p, const std::vector<bool>& kept) {
  PlanProblem q = p;
  for (size_t j = 0; j < q.rooms.size(); ++j) {
    if (kept[j]) continue;
    q.rooms[j].rate = 0;
    // A start state needs fixed ω values; without one, auto with rate 0 means ω = 0.
    if (q.initial)
      q.rooms[j].omega = q.rooms[j].threshold - 1;
    else
      q.rooms[j].omega.reset();
  }
  return q;
}

std::optional<ExactSchedule> solve(const PlanProblem& p, ExactOptions eo, bool feasibility) {
  eo.feasibility_only = feasibility;
  ExactResult r = solve_exact(p, eo);
  if (r.status == ExactStatus::Unknown)
    throw Error::limit(
        "replan: a budget stopped a search before it decided which rooms can be kept");
  return r.schedule;
}

std::string step_text(const Scenario& s, int t) {
  return "step " + std::to_string(t) + " (" +
         clock_text(s.time.start_minute + static_cast<int64_t>(t) * s.time.step_minutes) + ")";
}

}  // namespace

RoomAnalysis rooms_not_kept(const PlanProblem& p, const Scenario& s, const ExactOptions& eo) {
  RoomAnalysis out;
  const size_t m = p.rooms.size();
  std::vector<bool> kept(m, false);
  if (!solve(keeping(p, kept), eo, true)) {
    for (size_t r = 0; r < p.robots.size(); ++r)
      if (!solve(keeping(with_robots(p, {static_cast<int>(r)}), kept), eo, true))
        out.robots.push_back(
            p.robots[r].name + " cannot reach " + p.places[p.robots[r].start].name +
            " with charge >= " + std::to_string(p.robots[r].omega.value_or(p.robots[r].capacity)) +
            " by the end of the period without an empty battery (a robot that "
            "is down may block its way)");
    if (out.robots.empty())
      out.robots.push_back(
          "the robots in service get in each other's way: no joint schedule keeps "
          "their batteries and brings them home with their omega");
    return out;
  }
  for (size_t j = 0; j < m; ++j) {
    kept[j] = true;
    if (!solve(keeping(p, kept), eo, true)) kept[j] = false;
  }
  const std::optional<ExactSchedule> best = solve(keeping(p, kept), eo, false);
  RECUR_REQUIRE(best.has_value(), "the kept rooms have a schedule");
  const int t0 = p.initial ? p.initial->step : 0;
  for (size_t j = 0; j < m; ++j) {
    if (kept[j]) continue;
    const PlanRoom& room = p.rooms[j];
    const std::string& name = p.places[room.place].name;
    // The room's contamination on `best` with its real rate, from the start state (or from
    // its ω, 0 when auto, at step 0).
    int c = p.initial ? p.initial->contamination[j] : room.omega.value_or(0);
    LostRoom lost{name, "omegaC", static_cast<uint32_t>(p.period), "", false};
    for (size_t i = 1; i < best->place.size(); ++i) {
      const auto& row = best->place[i];
      c = std::find(row.begin(), row.end(), room.place) != row.end() ? 0 : c + room.rate;
      if (c >= room.threshold) {
        lost.requirement = "CT";
        lost.step = static_cast<uint32_t>(t0 + static_cast<int>(i));
        lost.detail = name + " reaches its threshold " + std::to_string(room.threshold) + " at " +
                      step_text(s, t0 + static_cast<int>(i));
        break;
      }
    }
    if (lost.requirement == "omegaC")
      lost.detail = name + " ends the period with contamination " + std::to_string(c) +
                    ", above the " + std::to_string(room.omega.value_or(0)) +
                    " the next period starts from";
    std::vector<bool> alone(m, false);
    alone[j] = true;
    lost.alone = !solve(keeping(p, alone), eo, true);
    lost.detail += lost.alone ? " (it cannot be kept even alone)"
                              : " (on the least-energy schedule that keeps the other rooms)";
    out.rooms.push_back(lost);
  }
  return out;
}

}  // namespace recur::scenario
