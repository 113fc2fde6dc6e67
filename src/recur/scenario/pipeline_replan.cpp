// The planning methods of `recur replan` (pipeline_replan.h).
#include "recur/scenario/pipeline_replan.h"

#include <algorithm>
#include <chrono>

#include "recur/plan/cover_windows.h"
#include "recur/plan/large_scale.h"
#include "recur/scenario/pipeline.h"

namespace recur::scenario {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The exact search's share under auto without --timeout (it finishes on the examples in
// well under a second).
constexpr double kExactAutoShare = 10.0;

// The rooms and robots the large-scale method's proof of infeasibility names (it decides no
// kept set: that needs a complete search, which large buildings do not allow).
void proof_of(const plan::LargeScaleResult& ls, const PlanProblem& p, ReplanSolve& out) {
  for (size_t i = 0; i < ls.blocking_at.size() && i < ls.blocking.size(); ++i) {
    const plan::RoomBreak& b = ls.blocking_at[i];
    if (b.room < 0) {
      out.proof_robots.push_back(ls.blocking[i]);
      continue;
    }
    const std::string& name = p.places[p.rooms[b.room].place].name;
    out.proof_rooms.push_back(
        {name, b.requirement, static_cast<uint32_t>(std::max(b.step, 0)),
         ls.blocking[i] + (b.alone ? " (it cannot be kept even alone)"
                                   : " (the robots cannot give it this visit as well as "
                                     "the others')"),
         b.alone});
  }
}

}  // namespace

ExactOptions search_options(const ReplanOptions& o) {
  ExactOptions eo;
  eo.time_limit_s = o.time_limit_s;
  eo.max_states = o.max_states;
  eo.threads = o.threads;
  return eo;
}

// The exact search where it finishes (--method exact; auto on problems auto_tries_exact
// accepts, within its share of the budget), the large-scale method otherwise or on the rest
// of the budget; the best schedule of both with the best lower bound of both.
ReplanSolve solve_replan(const PlanProblem& p, const ReplanOptions& o,
                         const std::optional<std::vector<std::vector<int>>>& candidate,
                         const logic::EngineOptions& opts) {
  const auto t_begin = std::chrono::steady_clock::now();
  ReplanSolve out;
  if (o.method == "exact" || (o.method == "auto" && auto_tries_exact(p))) {
    ExactOptions eo = search_options(o);
    if (o.method == "auto")
      eo.time_limit_s = o.time_limit_s > 0 ? 0.5 * o.time_limit_s : kExactAutoShare;
    const ExactResult r = solve_exact(p, eo);
    out.schedule = r.schedule;
    out.status = r.status;
    out.lower_bound = r.lower_bound;
    out.method = "exact";
    out.reason = r.reason;
    if (o.method == "exact" || r.status == ExactStatus::Optimal ||
        r.status == ExactStatus::Infeasible)
      return out;
  }
  plan::LargeScaleOptions lo;
  lo.time_limit_s = o.time_limit_s > 0 ? std::max(0.5, o.time_limit_s - seconds_since(t_begin))
                                       : kReplanLargeScaleBudget;
  lo.threads = o.threads;
  lo.candidate = candidate;
  lo.progress = opts.progress;
  plan::LargeScaleResult ls = plan::solve_large_scale(p, lo);
  if (ls.status == ExactStatus::Infeasible) {
    out = ReplanSolve{};
    out.status = ExactStatus::Infeasible;
    out.method = "large-scale";
    out.reason = ls.reason;
    proof_of(ls, p, out);
    return out;
  }
  if (ls.schedule && (!out.schedule || ls.schedule->energy < out.schedule->energy)) {
    out.schedule = std::move(ls.schedule);
    out.method = "large-scale";
  }
  out.lower_bound = std::max(out.lower_bound, ls.lower_bound);
  if (!out.schedule) {
    out.status = ExactStatus::Unknown;
    out.method = "large-scale";
    out.reason = ls.reason;
    return out;
  }
  out.lower_bound = std::min(out.lower_bound, out.schedule->energy);
  out.status =
      out.schedule->energy <= out.lower_bound ? ExactStatus::Optimal : ExactStatus::Feasible;
  return out;
}

std::vector<LostRoom> rooms_breaking_anyway(const Scenario& s, const PlanProblem& p) {
  std::vector<LostRoom> out;
  const plan::RoomCover cover = plan::cover_windows(p);
  for (size_t i = 0; i < cover.impossible_at.size() && i < cover.impossible.size(); ++i) {
    const plan::RoomBreak& b = cover.impossible_at[i];
    if (b.room < 0 || b.requirement != "CT") continue;
    out.push_back({s.rooms[b.room].name, "CT", static_cast<uint32_t>(std::max(b.step, 0)),
                   cover.impossible[i] + " (it cannot be kept even alone)", true});
  }
  return out;
}

}  // namespace recur::scenario
