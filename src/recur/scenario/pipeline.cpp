#include "recur/scenario/pipeline.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "recur/base/error.h"
#include "recur/logic/session.h"
#include "recur/scenario/simulate.h"
#include "recur/solve/pomdp/fixed_grid.h"

namespace recur::scenario {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RunSummary verify_schedule(const Scenario& s, const Schedule& schedule,
                           const logic::EngineOptions& opts, bool model_check,
                           GeneratedModel* msigma_out) {
  auto t0 = std::chrono::steady_clock::now();
  RunSummary out;
  out.schedule = schedule;
  out.simulation = simulate(s, schedule);
  if (!out.simulation.legal) {
    out.notes.push_back("M^sigma was not built: the schedule's moves are not legal (MOVE), and "
                        "M's joint actions cannot express them");
    out.verification_seconds = seconds_since(t0);
    return out;
  }
  GeneratedModel ms = generate_msigma(s, schedule, out.simulation.omega, opts.memory_limit);
  if (msigma_out) *msigma_out = ms;
  if (!model_check) {
    out.verification_seconds = seconds_since(t0);
    return out;
  }
  logic::LoadedModel lm = logic::load_model(SourceFile{"Msigma.prism", ms.prism}, "", opts);
  out.msigma_states = lm.states();
  out.msigma_transitions = lm.transitions();
  auto results = logic::check_properties(lm, SourceFile{"Msigma.props", ms.props}, opts);
  std::map<std::string, bool> by_name;
  for (const auto& r : results)
    if (const bool* b = std::get_if<bool>(&r.value)) by_name[r.name] = *b;
  std::vector<std::pair<std::string, bool>> checked;
  std::string disagreements;
  for (const auto& q : out.simulation.requirements) {
    if (q.id == "MOVE") continue;
    const std::string name = q.id + "_" + q.subject;
    auto it = by_name.find(name);
    if (it == by_name.end())
      throw Error::internal("M^sigma has no boolean result for property \"" + name + "\"");
    checked.emplace_back(name, it->second);
    if (it->second != q.holds)
      disagreements += " " + name + " (model checker " + (it->second ? "true" : "false") +
                       ", simulator " + (q.holds ? "true" : "false") + ")";
  }
  if (!disagreements.empty())
    throw Error::internal("the model checker and the simulator disagree on M^sigma:" +
                          disagreements);
  out.model_checked = checked;
  out.verification_seconds = seconds_since(t0);
  return out;
}

Schedule schedule_from_strategy(const Scenario& s, const solve::pomdp::BeliefStrategy& st) {
  const uint32_t T = s.period();
  Schedule out;
  std::vector<PlaceId> start;
  for (const auto& r : s.robots) start.push_back(r.start);
  out.place.push_back(start);
  if (st.num_states() == 0) throw Error::internal("the synthesised strategy is empty");
  std::vector<uint32_t> layer{0};
  for (uint32_t t = 0; t < T; ++t) {
    std::string action;
    std::vector<uint32_t> next;
    for (uint32_t b : layer) {
      const std::string& a = st.action_name(b);
      if (a.empty()) continue;  // a target belief: the period is over
      if (action.empty()) action = a;
      if (a != action)
        throw Error::internal("the strategy takes " + action + " and " + a + " at step " +
                              std::to_string(t) + ": it depends on hidden state");
      for (uint32_t q : st.successors(b))
        if (std::find(next.begin(), next.end(), q) == next.end()) next.push_back(q);
    }
    if (action.empty() || action == "fin") {
      out.place.push_back(out.place.back());
    } else {
      auto tg = parse_action(s, action);
      if (!tg) throw Error::internal("the strategy takes \"" + action + "\", not an action of M");
      out.place.push_back(*tg);
    }
    layer = std::move(next);
  }
  return out;
}

std::string strategy_text(const Scenario& s, const Schedule& schedule) {
  std::string o = "// The synthesised strategy on M, as one joint action per step (its observable\n"
                  "// part is deterministic, so it depends on t only).\n";
  for (uint32_t t = 0; t + 1 < schedule.place.size(); ++t) {
    const auto& tg = schedule.place[t + 1];
    o += "t=" + std::to_string(t) + " " + action_name(tg) + "  (";
    for (size_t r = 0; r < tg.size(); ++r)
      o += (r ? ", " : "") + s.robots[r].name + (s.is_charger(tg[r]) ? " charges on " : " cleans ") +
           s.places[tg[r]].name;
    o += ")\n";
  }
  return o;
}

SynthResult synthesise(const Scenario& s, const logic::EngineOptions& opts) {
  SynthResult out;
  auto t0 = std::chrono::steady_clock::now();
  out.m = generate_m(s, opts.memory_limit);
  if (opts.progress) opts.progress("building M");
  logic::LoadedModel lm = logic::load_model(SourceFile{"M.prism", out.m.prism}, "", opts);
  if (opts.progress)
    opts.progress("M: " + std::to_string(lm.states()) + " states, " +
                  std::to_string(lm.transitions()) + " transitions; synthesising at g = " +
                  std::to_string(opts.grid_resolution));
  auto results = logic::check_properties(lm, SourceFile{"M.props", out.m.props}, opts);
  if (results.empty() || !results.back().belief_strategy)
    throw Error::internal("the synthesis query gave no strategy");
  const logic::PropertyResult& r = results.back();
  Schedule schedule = schedule_from_strategy(s, *r.belief_strategy);
  const double synth_s = seconds_since(t0);
  out.strategy = strategy_text(s, schedule);
  if (opts.progress) opts.progress("verifying the schedule on M^sigma");
  out.summary = verify_schedule(s, schedule, opts, true, &out.msigma);
  out.summary.model_states = lm.states();
  out.summary.model_transitions = lm.transitions();
  if (const logic::Bounds* b = std::get_if<logic::Bounds>(&r.value))
    out.summary.bounds = std::make_pair(b->lower, b->upper);
  out.summary.grid = r.grid_resolution ? r.grid_resolution : opts.grid_resolution;
  out.summary.synthesis_seconds = synth_s;
  return out;
}

}  // namespace recur::scenario
