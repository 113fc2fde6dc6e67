// Replanning (replan.h, docs/replan.md). The rejoin condition is the worst state of the ω of
// the cycle the collective follows from the next period on: the dynamics are monotone (more
// charge and less contamination never hurt a fixed schedule), so an end state with every
// robot in service home with at least its ω charge and every room at most its ω
// contamination lets that cycle's schedule run from there exactly as verified.
#include "recur/scenario/replan.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "recur/base/error.h"
#include "recur/scenario/exact/exact_search.h"
#include "recur/scenario/exact/plan_from_scenario.h"
#include "recur/scenario/pipeline_replan.h"
#include "recur/scenario/replan_rooms.h"

namespace recur::scenario {

namespace {

std::string num(int64_t v) { return std::to_string(v); }

std::string step_text(const Scenario& s, uint32_t t) {
  return "step " + num(t) + " (" + clock_text(s.time.start_minute + t * s.time.step_minutes) + ")";
}

bool is_down(const ReplanOptions& o, uint32_t r) {
  return std::find(o.down.begin(), o.down.end(), r) != o.down.end();
}

// What the state already breaks at the replanning step (nothing a schedule can change).
void broken_now(const Scenario& s, const ReplanState& st, const ReplanOptions& o,
                ReplanResult& out) {
  const uint32_t t = st.step;
  for (uint32_t r = 0; r < s.robots.size(); ++r)
    if (!is_down(o, r) && st.charge[r] <= 0)
      out.robots.push_back(s.robots[r].name + "'s battery is empty at " + step_text(s, t));
  for (uint32_t j = 0; j < s.rooms.size(); ++j) {
    const Room& room = s.rooms[j];
    if (st.contamination[j] >= room.threshold)
      out.rooms.push_back({room.name, "CT", t,
                           room.name + " is at its threshold " + num(room.threshold) + " already",
                           true});
    for (uint32_t r = 0; r < s.robots.size(); ++r)
      if (!is_down(o, r) && st.place[r] == room.place && s.blocked(j, t))
        out.rooms.push_back({room.name, "UT", t,
                             s.robots[r].name + " is in " + room.name + " while it is in use",
                             true});
  }
}

// The exact search's problem: the robots in service from the observed state, the down robots'
// places closed, every ω fixed to the rejoin target.
PlanProblem replan_problem(const Scenario& s, const ReplanState& st, const ReplanOptions& o,
                           const Omega& target) {
  PlanProblem p = plan_problem_from(s);
  std::vector<int> keep;
  PlanStart start;
  start.step = static_cast<int>(st.step);
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    if (is_down(o, r)) {
      start.closed.push_back(static_cast<int>(st.place[r]));
      continue;
    }
    keep.push_back(static_cast<int>(r));
    p.robots[r].omega = static_cast<int>(target.robot_charge[r]);
    start.place.push_back(static_cast<int>(st.place[r]));
    start.charge.push_back(static_cast<int>(st.charge[r]));
  }
  for (uint32_t j = 0; j < s.rooms.size(); ++j) {
    p.rooms[j].omega = static_cast<int>(target.room_contamination[j]);
    start.contamination.push_back(static_cast<int>(st.contamination[j]));
  }
  p = with_robots(p, keep);
  start.place.resize(keep.size());
  p.initial = start;
  return p;
}

// The rest of the period as a scenario of its own, for the standard verification: period
// T - step from the replanning clock time, the robots in service starting where they are
// with their charge as ω, rooms with their contamination as ω (so the worst state of ω is
// the observed state), blocked steps shifted, and the rooms where a down robot stands in
// use throughout (nobody may enter them).
Scenario rest_scenario(const Scenario& s, const ReplanState& st, const ReplanOptions& o) {
  Scenario d = s;
  const uint32_t t0 = st.step, T = s.period();
  d.time.period = T - t0;
  d.time.start_minute = s.time.start_minute + t0 * s.time.step_minutes;
  d.disturbances = Disturbances{};
  d.robots.clear();
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    if (is_down(o, r)) continue;
    Robot b = s.robots[r];
    b.start = st.place[r];
    b.omega = st.charge[r];
    d.robots.push_back(b);
  }
  for (uint32_t j = 0; j < s.rooms.size(); ++j) {
    Room& room = d.rooms[j];
    room.omega = st.contamination[j];
    room.blocked_steps.clear();
    bool parked = false;
    for (uint32_t r : o.down) parked = parked || st.place[r] == room.place;
    for (uint32_t t = t0; t < T; ++t)
      if (parked || s.blocked(j, t)) room.blocked_steps.push_back(t - t0);
  }
  return d;
}

// Verifies `rest` (rows t0..T, robots of s) the way every schedule is: the simulator and
// M^sigma on the rest-of-period scenario for MOVE, BC, CT, UT, then the rejoin condition and
// the closed places on the simulator's trace. Any failure is a bug of the search.
void verify_rest(const Scenario& s, const ReplanOptions& o, const logic::EngineOptions& opts,
                 ReplanResult& out) {
  const ReplanState& st = out.state;
  const Scenario d = rest_scenario(s, st, o);
  Schedule sub;
  for (const auto& row : out.rest.place) {
    sub.place.emplace_back();
    for (uint32_t r = 0; r < s.robots.size(); ++r)
      if (!is_down(o, r)) sub.place.back().push_back(row[r]);
  }
  const RunSummary sum = verify_schedule(d, sub, opts, o.model_check);
  out.model_checked = sum.model_checked.has_value();
  out.msigma_states = sum.msigma_states;
  std::string failure;
  for (const RequirementResult& q : sum.simulation.requirements) {
    if (q.id != "MOVE" && q.id != "BC" && q.id != "CT" && q.id != "UT") continue;
    RequirementResult shifted = q;
    if (shifted.first_step) *shifted.first_step += st.step;
    if (!q.holds && failure.empty()) failure = q.id + " " + q.subject + ": " + q.detail;
    out.checks.push_back(shifted);
  }
  const Trace& tr = sum.simulation.trace;
  const uint32_t end = d.period(), T = s.period();
  for (uint32_t i = 0, r = 0; r < s.robots.size(); ++r) {
    if (is_down(o, r)) continue;
    const Robot& b = s.robots[r];
    const PlaceId p = tr.position[end][i];
    const int64_t c = tr.charge[end][i++];
    RequirementResult fr{"FR", b.name, p == b.start, std::nullopt, ""};
    if (!fr.holds) fr = {"FR", b.name, false, T, b.name + " ends in " + s.places[p].name};
    RequirementResult w{"omegaR", b.name, c >= out.target.robot_charge[r], std::nullopt, ""};
    if (!w.holds)
      w = {"omegaR", b.name, false, T,
           b.name + " ends with charge " + num(c) + ", below " + num(out.target.robot_charge[r])};
    RequirementResult closed{"MOVE", b.name, true, std::nullopt, ""};
    for (uint32_t t = 1; t <= end && closed.holds; ++t)
      for (uint32_t q : o.down)
        if (tr.position[t][i - 1] == st.place[q])
          closed = {"MOVE", b.name, false, st.step + t,
                    b.name + " enters " + s.places[st.place[q]].name + ", where " +
                        s.robots[q].name + " is down"};
    if (!closed.holds) failure = "MOVE " + closed.detail;
    for (const RequirementResult* q : {&fr, &w}) {
      if (!q->holds && failure.empty()) failure = q->id + " " + q->subject + ": " + q->detail;
      out.checks.push_back(*q);
    }
  }
  for (uint32_t j = 0; j < s.rooms.size(); ++j) {
    const int64_t c = tr.contamination[end][j];
    RequirementResult w{"omegaC", s.rooms[j].name, c <= out.target.room_contamination[j],
                        std::nullopt, ""};
    if (!w.holds) {
      w.first_step = T;
      w.detail = s.rooms[j].name + " ends with contamination " + num(c) + ", above " +
                 num(out.target.room_contamination[j]);
      if (failure.empty()) failure = "omegaC " + w.detail;
    }
    out.checks.push_back(w);
  }
  if (!failure.empty())
    throw Error::internal("replan: verification rejects the search's schedule: " + failure);
  int64_t energy = 0;
  for (uint32_t t = 0; t < end; ++t)
    for (size_t i = 0; i < d.robots.size(); ++i) energy += d.robots[i].capacity - tr.charge[t][i];
  if (energy != out.energy)
    throw Error::internal("replan: the simulator's energy " + num(energy) +
                          " differs from the search's " + num(out.energy));
}

}  // namespace

Scenario without_robots(const Scenario& s, const std::vector<uint32_t>& robots) {
  Scenario out = s;
  out.robots.clear();
  if (!out.disturbances.robots.empty()) out.disturbances.robots.clear();
  for (uint32_t r = 0; r < s.robots.size(); ++r) {
    if (std::find(robots.begin(), robots.end(), r) != robots.end()) continue;
    out.robots.push_back(s.robots[r]);
    if (!s.disturbances.robots.empty()) out.disturbances.robots.push_back(s.disturbances.robots[r]);
  }
  return out;
}

ReplanResult replan(const Scenario& s, const Schedule& plan, const ReplanState& state,
                    const ReplanOptions& o, const logic::EngineOptions& opts) {
  const auto t_begin = std::chrono::steady_clock::now();
  RECUR_REQUIRE(state.step < s.period(), "replanning step within the period");
  ReplanResult out;
  out.state = state;
  out.down = o.down;
  auto done = [&]() -> ReplanResult {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
    return out;
  };
  if (o.down.size() >= s.robots.size())
    throw Error::usage("error: --down takes every robot out of service; nothing is left to replan");

  // The cycle to rejoin and its ω.
  if (o.down.empty()) {
    const SimulationResult sim = simulate(s, plan);
    out.rejoin = "the schedule (--schedule)";
    if (sim.verdict != Verdict::Recurrent) {
      std::string why;
      for (const RequirementResult& q : sim.requirements)
        if (!q.holds && why.empty()) why = q.id + " " + q.subject + ": " + q.detail;
      out.reason = "the schedule is " + verdict_name(sim.verdict) +
                   ", not recurrent, so there is no cycle to rejoin (" + why + ")";
      return done();
    }
    out.target = sim.omega;
  } else {
    // On a large building a room a robot that is down stands in may break before T whatever
    // the next periods' cycle is (CT does not depend on the rejoin target): a proof that
    // needs no cycle, which the large-scale method may not find within its budget.
    ReplanResult now;
    broken_now(s, state, o, now);
    if (now.rooms.empty() && now.robots.empty()) {
      Omega loose;
      loose.robot_charge.assign(s.robots.size(), 1);
      for (const Room& room : s.rooms) loose.room_contamination.push_back(room.threshold - 1);
      const PlanProblem any_cycle = replan_problem(s, state, o, loose);
      if (!auto_tries_exact(any_cycle) && o.method != "exact")
        out.rooms = rooms_breaking_anyway(s, any_cycle);
      if (!out.rooms.empty()) {
        out.rejoin = "any cycle";
        out.reason = "from " + step_text(s, state.step) +
                     " a room reaches its threshold before the end of the period whatever "
                     "the robots in service do";
        return done();
      }
    }
    Scenario next = without_robots(s, o.down);
    // The next periods' cycle by the same method choice as `recur synth`'s.
    const PlanProblem next_problem = plan_problem_from(next);
    const bool next_small = o.method == "exact" || auto_tries_exact(next_problem);
    ExactSynthOptions xo;
    xo.method = o.method;
    xo.time_limit_s =
        o.time_limit_s > 0 ? o.time_limit_s : (next_small ? 0 : kReplanLargeScaleBudget);
    xo.max_states = o.max_states;
    xo.threads = o.threads;
    SynthResult syn = synthesise_exact(next, xo, opts);
    std::string names;
    for (const Robot& b : next.robots) names += (names.empty() ? "" : ", ") + b.name;
    out.rejoin = "the recurrent schedule of the robots in service (" + names + ")";
    if (!syn.summary.has_schedule()) {
      if (syn.summary.exact && syn.summary.exact->status == "unknown")
        throw Error::limit(
            "replan: a budget stopped the " +
            std::string(syn.summary.exact->method == "large-scale" ? "large-scale method"
                                                                   : "search") +
            " before it found the next periods' schedule (the recurrent schedule without the "
            "robots that are down) or proved that none exists (lower bound " +
            num(syn.summary.exact->lower_bound) + "); give it more --timeout");
      const bool by_search = !syn.summary.exact || syn.summary.exact->method != "large-scale";
      out.reason = "without the robots that are down, no recurrent schedule exists for " + names +
                   (by_search ? " (the complete search found none)"
                              : " (the large-scale method's relaxation has no solution)");
      if (next_small) {
        const RoomAnalysis a = rooms_not_kept(next_problem, next, search_options(o));
        out.rooms = a.rooms;
        out.robots = a.robots;
      } else if (syn.summary.exact) {
        out.robots = syn.summary.exact->blocking;  // what the proof names
      }
      out.next_scenario = std::move(next);
      return done();
    }
    out.target.robot_charge.assign(s.robots.size(), 0);
    for (uint32_t r = 0, i = 0; r < s.robots.size(); ++r)
      if (!is_down(o, r))
        out.target.robot_charge[r] = syn.summary.simulation.omega.robot_charge[i++];
    out.target.room_contamination = syn.summary.simulation.omega.room_contamination;
    out.next_scenario = std::move(next);
    out.next = std::move(syn);
  }

  broken_now(s, state, o, out);
  if (!out.rooms.empty() || !out.robots.empty()) {
    out.reason = "the state at " + step_text(s, state.step) + " already breaks a requirement";
    return done();
  }

  const PlanProblem p = replan_problem(s, state, o, out.target);
  // Without robots down the plan in force, from t0 on, is a schedule to start from (it keeps
  // every requirement from the state it reaches itself; the large-scale method checks it).
  std::optional<std::vector<std::vector<int>>> candidate;
  if (o.down.empty()) {
    candidate.emplace();
    for (uint32_t t = state.step; t < plan.place.size(); ++t)
      candidate->emplace_back(plan.place[t].begin(), plan.place[t].end());
  }
  const ReplanSolve res = solve_replan(p, o, candidate, opts);
  out.method = res.method;
  if (res.status == ExactStatus::Unknown)
    throw Error::limit("replan: a budget stopped the " +
                       std::string(res.method == "exact" ? "search" : "large-scale method") +
                       " before it found a schedule or proved that none exists (" + res.reason +
                       "; lower bound " + num(res.lower_bound) + "); give it more --timeout");
  if (!res.schedule) {
    RoomAnalysis a;
    if (res.method == "exact" || auto_tries_exact(p))
      a = rooms_not_kept(p, s, search_options(o));
    else
      a = {res.proof_rooms, res.proof_robots};
    out.rooms = a.rooms;
    for (LostRoom& lost : out.rooms)  // the plain cause, where there is one
      for (uint32_t r : o.down)
        if (s.places[state.place[r]].name == lost.room)
          lost.detail += "; " + s.robots[r].name + " is down in it, so nobody can clean it";
    out.robots = a.robots;
    const std::string proof = res.method == "exact" ? " (the search was complete)"
                                                    : " (the large-scale method's relaxation "
                                                      "has no solution)";
    out.reason = a.robots.empty()
                     ? "no schedule from " + step_text(s, state.step) +
                           " keeps every room and rejoins " + out.rejoin + proof
                     : "no schedule from " + step_text(s, state.step) +
                           " keeps the batteries and brings the robots home with their omega, "
                           "even with no room kept";
    return done();
  }
  // Rows t0..T for every robot: the search's robots in service, the down robots standing.
  out.status = ReplanStatus::Replanned;
  out.energy = res.schedule->energy;
  out.optimal = res.status == ExactStatus::Optimal;
  out.lower_bound = res.lower_bound;
  for (const auto& row : res.schedule->place) {
    std::vector<PlaceId> full(s.robots.size());
    for (uint32_t r = 0, i = 0; r < s.robots.size(); ++r)
      full[r] = is_down(o, r) ? state.place[r] : static_cast<PlaceId>(row[i++]);
    out.rest.place.push_back(std::move(full));
  }
  verify_rest(s, o, opts, out);
  return done();
}

}  // namespace recur::scenario
