#include "recur/scenario/outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "recur/scenario/format_number.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::scenario {

namespace {

std::string num(int64_t v) { return std::to_string(v); }

std::string requirement_json(const RequirementResult& q) {
  std::string o = "{\"id\": " + json_string(q.id) + ", \"subject\": " + json_string(q.subject) +
                  ", \"holds\": " + (q.holds ? "true" : "false");
  o += ", \"first_step\": " + (q.first_step ? num(*q.first_step) : std::string("null"));
  o += ", \"detail\": " + json_string(q.detail) + "}";
  return o;
}

std::string requirements_json(const RunSummary& r) {
  std::string o = "[";
  for (size_t i = 0; i < r.simulation.requirements.size(); ++i)
    o += (i ? ", " : "") + requirement_json(r.simulation.requirements[i]);
  return o + "]";
}

std::string omega_json(const Scenario& s, const Omega& w) {
  std::string o = "{\"robots\": {";
  for (size_t i = 0; i < s.robots.size(); ++i)
    o += (i ? ", " : "") + json_string(s.robots[i].name) + ": " + num(w.robot_charge[i]);
  o += "}, \"rooms\": {";
  for (size_t i = 0; i < s.rooms.size(); ++i)
    o += (i ? ", " : "") + json_string(s.rooms[i].name) + ": " + num(w.room_contamination[i]);
  return o + "}}";
}

std::string megabytes(size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", static_cast<double>(bytes) / 1048576.0);
  return buf;
}

std::string str_list(const std::vector<std::string>& v) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + json_string(v[i]);
  return o + "]";
}

std::string exact_json(const ExactReport& x) {
  std::string o = "{\"status\": " + json_string(x.status) +
                  ", \"objective\": " + json_string(x.objective) +
                  ", \"reason\": " + json_string(x.reason) +
                  ", \"omega_settings\": " + json_string(x.omega_settings);
  o += ", \"energy\": " + (x.energy ? num(*x.energy) : std::string("null"));
  o += ", \"lower_bound\": " + num(x.lower_bound);
  o += ", \"worst_contamination\": " +
       (x.worst_contamination >= 0 ? num(x.worst_contamination) : std::string("null"));
  o += ", \"worst_contamination_share\": " +
       (x.worst_share >= 0 ? format_number(x.worst_share) : std::string("null")) +
       ", \"worst_contamination_room\": " +
       (x.worst_share >= 0 ? json_string(x.worst_share_room) : std::string("null"));
  if (!x.max_contamination.empty())
    o += ", \"max_contamination\": " + json_string(x.max_contamination);
  o += ", \"states_expanded\": " + num(static_cast<int64_t>(x.states_expanded)) +
       ", \"states_kept\": " + num(static_cast<int64_t>(x.states_kept)) +
       ", \"peak_memory_mb\": " + megabytes(x.peak_memory_bytes) + ", \"solves\": " + num(x.solves);
  if (x.time_limit_s > 0) o += ", \"time_limit_s\": " + format_number(x.time_limit_s);
  o += ", \"method\": " + json_string(x.method);
  if (x.large_scale_ran)
    o += ", \"large_scale\": {\"rounds\": " + num(x.large_scale_rounds) +
         ", \"columns\": " + num(x.large_scale_columns) +
         ", \"converged\": " + (x.large_scale_converged ? "true" : "false") +
         ", \"first_schedule_s\": " +
         (x.first_schedule_s >= 0 ? format_number(x.first_schedule_s) : std::string("null")) +
         ", \"mip_solves\": " + num(x.mip_solves) +
         ", \"time_s\": {\"lp\": " + format_number(x.lp_s) +
         ", \"pricing\": " + format_number(x.pricing_s) + ", \"mip\": " + format_number(x.mip_s) +
         "}}";
  if (x.milp_ran) o += ", \"milp\": {\"time_s\": " + format_number(x.milp_s) + "}";
  if (!x.blocking.empty()) o += ", \"blocking\": " + str_list(x.blocking);
  if (x.status == "infeasible") o += ", \"changes\": " + str_list(x.changes);
  if (x.min_robots)
    o += ", \"min_robots\": {\"count\": " +
         (x.robot_count ? num(x.robot_count) : std::string("null")) +
         ", \"robots\": " + str_list(x.robots_used) +
         ", \"complete\": " + (x.min_robots_complete ? "true" : "false") +
         ", \"cheapest\": " + (x.min_robots_cheapest ? "true" : "false") + "}";
  if (!x.pareto.empty() || x.objective != "energy") {
    o += ", \"pareto\": {\"complete\": " + std::string(x.pareto_complete ? "true" : "false") +
         ", \"points\": [";
    for (size_t i = 0; i < x.pareto.size(); ++i)
      o += (i ? ", " : "") + std::string("{\"worst_contamination\": ") +
           num(x.pareto[i].worst_contamination) + ", \"energy\": " + num(x.pareto[i].energy) +
           ", \"status\": " + json_string(x.pareto[i].status) +
           ", \"verdict\": " + json_string(x.pareto[i].verdict) +
           ", \"worst_contamination_share\": " +
           (x.pareto[i].worst_share >= 0 ? format_number(x.pareto[i].worst_share)
                                         : std::string("null")) +
           ", \"worst_contamination_room\": " + json_string(x.pareto[i].worst_share_room) +
           ", \"schedule\": " + json_string(pareto_file_name(x.pareto[i])) + "}";
    o += "]}";
  }
  return o + "}";
}

// The planning method's answer in a sentence, for the terminal and report.md. Each claim
// is what the method checked: the exact search's completeness, or the large-scale method's
// lower bound (column generation's Lagrangian bound) meeting the schedule's energy.
std::string exact_sentence(const ExactReport& x) {
  const bool ls = x.method == "large-scale";
  const bool milp = x.method == "milp";
  const std::string energy = x.energy ? num(*x.energy) : std::string("-");
  if (x.status == "optimal" && milp)
    return "optimal: " + x.reason + ", so no recurrent schedule uses less energy (" + energy + ")";
  if (x.status == "optimal")
    return ls ? "optimal: the schedule's energy (" + energy +
                    ") meets the large-scale method's lower bound, so no recurrent schedule "
                    "uses less"
              : "optimal: the search was complete, so no recurrent schedule uses less energy (" +
                    energy + ")";
  if (x.status == "infeasible") {
    std::string o = "infeasible: no recurrent schedule exists at these omega values (" +
                    x.omega_settings + ")" +
                    (x.max_contamination.empty()
                         ? std::string()
                         : " with every room at most " + x.max_contamination +
                               (x.max_contamination.back() == '%' ? " of its threshold" : "")) +
                    ": " + x.reason;
    if (ls) {
      for (const std::string& b : x.blocking) o += "; " + b;
    } else if (milp) {
      if (!x.milp_bound_only) o += "; CBC's branch and bound over every schedule was complete";
      for (const std::string& b : x.blocking) o += "; " + b;
    } else {
      o += "; the search over every schedule was complete";
    }
    if (!x.changes.empty()) {
      o += ". A schedule exists if you ";
      for (size_t i = 0; i < x.changes.size(); ++i)
        o += (i ? (i + 1 == x.changes.size() ? ", or " : ", ") : "") + x.changes[i];
    } else {
      o += ". No single change found a schedule (tried: each room's threshold, its use windows, "
           "each robot's capacity and charge rate, one robot more on a free charger)";
    }
    return o;
  }
  if (x.status == "feasible")
    return "best found within the budget (" + x.reason + "): energy " + energy +
           ", and no recurrent schedule uses less than " + num(x.lower_bound) + " (lower bound" +
           (x.energy && *x.energy > 0
                ? ", gap " +
                      format_number(
                          std::round(1000.0 * static_cast<double>(*x.energy - x.lower_bound) /
                                     static_cast<double>(*x.energy)) /
                          10.0) +
                      "%"
                : std::string()) +
           ")";
  return "unknown: " + x.reason + ", before any schedule was found";
}

// "80% (R2)": the share of its threshold that the room closest to it reaches; "-" unknown.
std::string share_text(double share, const std::string& room) {
  if (share < 0) return "-";
  return format_number(std::round(share * 1000.0) / 10.0) + "% (" + room + ")";
}

std::string pareto_markdown(const ExactReport& x) {
  std::string o =
      "| worst contamination | share of threshold | energy | status | verdict | schedule |\n"
      "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : x.pareto)
    o += "| " + num(p.worst_contamination) + " | " + share_text(p.worst_share, p.worst_share_room) +
         " | " + num(p.energy) + " | " + p.status + " | " + p.verdict + " | " +
         pareto_file_name(p) + " |\n";
  return o;
}

std::string pareto_text(const ExactReport& x) {
  std::string o = "Pareto front (energy against worst contamination)" +
                  std::string(x.pareto_complete ? "" : ", incomplete (budget)") + ":\n";
  o += "  worst contamination  share of threshold  energy  status    verdict\n";
  for (const auto& p : x.pareto) {
    std::string a = num(p.worst_contamination), s = share_text(p.worst_share, p.worst_share_room),
                b = num(p.energy), c = p.status;
    a.resize(19, ' ');
    s.resize(std::max<size_t>(18, s.size()), ' ');
    b.resize(6, ' ');
    c.resize(8, ' ');
    o += "  " + a + "  " + s + "  " + b + "  " + c + "  " + p.verdict + "\n";
  }
  return o;
}

// "11; R2 comes closest to its threshold, at 91.7% of it".
std::string worst_sentence(const ExactReport& x) {
  return num(x.worst_contamination) + "; " + x.worst_share_room +
         " comes closest to its threshold, at " +
         format_number(std::round(x.worst_share * 1000.0) / 10.0) + "% of it";
}

std::string cap_sentence(const ExactReport& x) {
  if (x.max_contamination.empty()) return "";
  return "contamination cap: every room at most " +
         (x.max_contamination.back() == '%' ? x.max_contamination + " of its threshold"
                                            : x.max_contamination) +
         " at every step (--max-contamination)";
}

std::string method_markdown(const RunSummary& r) {
  if (r.method.empty()) return "";
  std::string o = "## Method\n\n";
  if (!r.exact) {
    o += "The paper's method: the POMDP M solved with the fixed-grid approximation at g = " +
         num(r.grid) + ", the schedule read off the strategy.\n\n";
    return o;
  }
  const ExactReport& x = *r.exact;
  o += (x.method == "large-scale" ? "Large-scale method (docs/large-scale-method.md), objective "
        : x.method == "milp"
            ? "Time-expanded MILP on CBC (docs/large-scale-method.md, \"Small awkward "
              "buildings\"), objective "
            : "Exact search (docs/exact-method.md), objective ") +
       x.objective + ": **" + exact_sentence(x) + "**.\n\n";
  if (x.min_robots && x.robot_count) {
    std::string names;
    for (size_t i = 0; i < x.robots_used.size(); ++i) names += (i ? ", " : "") + x.robots_used[i];
    o += "Least number of robots with a recurrent schedule: **" + num(x.robot_count) + "** (" +
         names + ")" +
         (x.min_robots_complete ? ", every smaller subset infeasible (complete searches)"
                                : ", but a budget left a smaller subset undecided") +
         (x.min_robots_cheapest
              ? "; no other subset of this size has a recurrent schedule with less energy"
              : "; a budget cut the search of another subset of this size, which may have a "
                "recurrent schedule with less energy") +
         ".\n\n";
  } else if (x.min_robots) {
    o += "No subset of the robots admits a recurrent schedule.\n\n";
  }
  if (!x.pareto.empty())
    o += "Pareto front of energy against the worst contamination" +
         std::string(x.pareto_complete ? " (complete: every point optimal, the next limit "
                                         "infeasible by a complete search)"
                                       : " (incomplete: a budget cut a solve)") +
         ":\n\n" + pareto_markdown(x) + "\n";
  if (!x.max_contamination.empty()) o += "- " + cap_sentence(x) + "\n";
  if (x.worst_share >= 0 && (x.objective != "energy" || !x.max_contamination.empty()))
    o += "- worst contamination: " + worst_sentence(x) + "\n";
  // (The Pareto front's solves report no state counts.)
  o += "- search: " +
       (x.states_expanded ? num(static_cast<int64_t>(x.states_expanded)) + " states expanded, " +
                                num(static_cast<int64_t>(x.states_kept)) + " kept, "
                          : std::string()) +
       num(x.solves) + " solve(s), peak memory " + megabytes(x.peak_memory_bytes) + " MB\n";
  if (x.time_limit_s > 0) o += "- search budget: " + format_number(x.time_limit_s) + " s\n";
  return o + "\n";
}

// Batteries given in decimals or per hour are counted in 1/battery_unit (yaml_reader): the
// energy then also in the file's units, beside the models' integer.
std::string energy_json(const Scenario& s, const RunSummary& r) {
  std::string o =
      ", \"energy\": " + (r.has_schedule() ? num(r.simulation.energy) : std::string("null"));
  if (s.battery_unit > 1 && r.has_schedule())
    o += ", \"battery_unit\": " + num(s.battery_unit) + ", \"energy_file_units\": " +
         format_number(static_cast<double>(r.simulation.energy) /
                       static_cast<double>(s.battery_unit));
  return o;
}

std::string energy_text(const Scenario& s, int64_t e) {
  if (s.battery_unit <= 1) return num(e);
  return num(e) + " (" +
         format_number(static_cast<double>(e) / static_cast<double>(s.battery_unit)) +
         " in the file's units: the models count charge in 1/" + num(s.battery_unit) + ")";
}

// Top-level "lower_bound" and "gap" ((energy - lower_bound) / energy): null where no
// planning method bounded the optimum (the grid method, verify) or no schedule exists.
std::string bound_json(const RunSummary& r) {
  if (!r.exact || r.exact->status == "infeasible") return ", \"lower_bound\": null, \"gap\": null";
  std::string o = ", \"lower_bound\": " + num(r.exact->lower_bound);
  if (!r.has_schedule()) return o + ", \"gap\": null";
  const int64_t e = r.simulation.energy;
  const double gap =
      e > 0 ? static_cast<double>(e - std::min(e, r.exact->lower_bound)) / static_cast<double>(e)
            : 0.0;
  return o + ", \"gap\": " + format_number(gap);
}

// When a battery empties the collective stops (as in M^sigma): which robot, where, and what
// the bracketed cells of the schedule table mean. "" when no battery empties.
std::string stopped_sentence(const Scenario& s, const SimulationResult& sim) {
  if (!sim.trace.stopped) return "";
  const uint32_t t = *sim.trace.stopped;
  std::string who;
  for (size_t r = 0; r < s.robots.size(); ++r)
    if (sim.trace.charge[t][r] == 0)
      who += (who.empty() ? "" : " and ") + s.robots[r].name + "'s battery is empty in " +
             s.places[sim.trace.position[t][r]].name;
  return "stopped at step " + num(t) + " (" +
         clock_text(s.time.start_minute + t * s.time.step_minutes) + "): " + who +
         "; no robot moves after it (the places in brackets are where they stay)\n";
}

}  // namespace

std::string pareto_file_name(const ParetoRow& row) {
  return "pareto-worst-" + num(row.worst_contamination) + "-energy-" + num(row.energy) + ".csv";
}

std::string run_verdict(const RunSummary& r) {
  if (!r.has_schedule() && r.exact) return r.exact->status;
  return verdict_name(r.simulation.verdict);
}

std::string summary_json(const Scenario& s, const RunSummary& r) {
  const bool sched = r.has_schedule();
  std::string o = "{\"verdict\": " + json_string(run_verdict(r));
  if (!r.method.empty()) o += ", \"method\": " + json_string(r.method);
  o += energy_json(s, r);
  o += bound_json(r);
  o += ", \"requirements\": " + requirements_json(r);
  o += ", \"schedule\": " + (sched ? schedule_json(s, r.schedule) : std::string("null"));
  o += ", \"omega\": " + (sched ? omega_json(s, r.simulation.omega) : std::string("null"));
  if (r.exact) o += ", \"exact\": " + exact_json(*r.exact);
  o += ", \"model\": {\"states\": " + num(static_cast<int64_t>(r.model_states)) +
       ", \"transitions\": " + num(static_cast<int64_t>(r.model_transitions)) + "}";
  o += ", \"msigma\": {\"states\": " + num(static_cast<int64_t>(r.msigma_states)) +
       ", \"transitions\": " + num(static_cast<int64_t>(r.msigma_transitions)) + "}";
  if (r.bounds)
    o += ", \"bounds\": {\"lower\": " + format_number(r.bounds->first) +
         ", \"upper\": " + format_number(r.bounds->second) + ", \"grid\": " + num(r.grid) + "}";
  o += ", \"model_checked\": " + std::string(r.model_checked ? "true" : "false");
  o += ", \"time_s\": {\"synthesis\": " + format_number(r.synthesis_seconds) +
       ", \"verification\": " + format_number(r.verification_seconds) + "}}";
  return o + "\n";
}

std::string verdicts_json(const Scenario& s, const RunSummary& r) {
  const bool sched = r.has_schedule();
  std::string o = "{\"scenario\": " + json_string(s.name);
  o += ", \"verdict\": " + json_string(run_verdict(r));
  if (!r.method.empty()) o += ", \"method\": " + json_string(r.method);
  o += energy_json(s, r);
  o += ", \"omega\": " + (sched ? omega_json(s, r.simulation.omega) : std::string("null"));
  if (r.exact) o += ", \"exact\": " + exact_json(*r.exact);
  o += ", \"requirements\": " + requirements_json(r);
  if (r.model_checked) {
    o += ", \"model_checker\": {";
    for (size_t i = 0; i < r.model_checked->size(); ++i)
      o += (i ? ", " : "") + json_string((*r.model_checked)[i].first) + ": " +
           ((*r.model_checked)[i].second ? "true" : "false");
    o += "}";
  }
  return o + "}\n";
}

std::string summary_text(const Scenario& s, const RunSummary& r) {
  if (!r.has_schedule()) {
    std::string o = r.exact ? r.exact->method + " method: " + exact_sentence(*r.exact) + "\n" : "";
    if (r.exact && r.exact->min_robots && !r.exact->robot_count)
      o += "no subset of the robots admits a recurrent schedule\n";
    return o + "verdict: " + run_verdict(r) + "\n";
  }
  std::string o = schedule_table(s, r.schedule, r.simulation.trace.stopped);
  o += stopped_sentence(s, r.simulation);
  // In time order, so that the cause (a room entered in use at step 12) comes before its
  // consequences (not back on the charger at the end).
  const std::vector<RequirementResult> failures = failures_in_time_order(r.simulation.requirements);
  for (const auto& q : failures)
    o += q.id + " fails for " + q.subject + " at step " + num(*q.first_step) + ": " + q.detail +
         "\n";
  if (failures.empty()) o += "every requirement holds (MOVE, FR, omegaR, omegaC, BC, CT, UT)\n";
  o += "omega: ";
  for (size_t i = 0; i < s.robots.size(); ++i)
    o += s.robots[i].name + "=" + num(r.simulation.omega.robot_charge[i]) + " ";
  std::string rooms;  // transit places inside doors are always 0: left out
  for (size_t i = 0; i < s.rooms.size(); ++i)
    if (!s.rooms[i].transit)
      rooms += (rooms.empty() ? "" : " ") + s.rooms[i].name + "=" +
               num(r.simulation.omega.room_contamination[i]);
  o += rooms;
  o += "\nenergy: " + energy_text(s, r.simulation.energy) + "\n";
  o += std::string("model checker: ") +
       (r.model_checked ? "agrees with the simulator on every requirement"
                        : "not run (simulator only)") +
       "\n";
  if (r.exact) {
    if (r.exact->min_robots)
      o += "least number of robots: " + num(r.exact->robot_count) +
           (r.exact->min_robots_complete ? "" : " (a smaller subset is undecided: budget)") +
           (r.exact->min_robots_cheapest
                ? ""
                : " (not established as the least-energy subset of this size: a budget cut "
                  "another subset's search)") +
           "\n";
    if (!r.exact->pareto.empty()) o += pareto_text(*r.exact);
    if (!r.exact->max_contamination.empty()) o += cap_sentence(*r.exact) + "\n";
    if (r.exact->worst_share >= 0 &&
        (r.exact->objective != "energy" || !r.exact->max_contamination.empty()))
      o += "worst contamination: " + worst_sentence(*r.exact) + "\n";
    o += r.exact->method + " method: " + exact_sentence(*r.exact) + "\n";
  }
  o += "verdict: " + verdict_text(r.simulation.verdict) + "\n";
  return o;
}

std::string report_markdown(const Scenario& s, const RunSummary& r) {
  std::string o = "# recur report" + (s.name.empty() ? std::string() : ": " + s.name) + "\n\n";
  if (!r.has_schedule()) {
    o += "Verdict: **" + run_verdict(r) + "** (no schedule).\n\n" + method_markdown(r);
    o += "- time: synthesis " + format_number(r.synthesis_seconds) + " s\n";
    for (const auto& n : r.notes) o += "- " + n + "\n";
    return o;
  }
  o += r.simulation.verdict == Verdict::Recurrent
           ? "Verdict: **recurrent** (safe, and the schedule can repeat every period).\n\n"
       : r.simulation.verdict == Verdict::Correct
           ? "Verdict: **not recurrent** (JSON verdict \"correct\"): safe for one period, but "
             "it does not end in omega, so it cannot repeat.\n\n"
           : "Verdict: **unsafe** (JSON verdict \"incorrect\"): a safety requirement fails.\n\n";
  o += method_markdown(r);
  o += "## Schedule (the paper's Figure 4c)\n\n" +
       schedule_markdown(s, r.schedule, r.simulation.trace.stopped) + "\n" +
       stopped_sentence(s, r.simulation) + (r.simulation.trace.stopped ? "\n" : "");
  o += "## Requirements (the paper's Table 2), from the worst state of omega\n\n";
  o += "| id | subject | holds | first failing step | detail |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& q : r.simulation.requirements)
    o += "| " + q.id + " | " + q.subject + " | " + (q.holds ? "yes" : "**no**") + " | " +
         (q.first_step ? num(*q.first_step) : std::string()) + " | " + q.detail + " |\n";
  o += "\n## Omega\n\n| subject | omega |\n| --- | --- |\n";
  for (size_t i = 0; i < s.robots.size(); ++i)
    o += "| " + s.robots[i].name + " (charge) | " + num(r.simulation.omega.robot_charge[i]) +
         (s.robots[i].omega ? "" : " (auto)") + " |\n";
  for (size_t i = 0; i < s.rooms.size(); ++i)
    o += "| " + s.rooms[i].name + " (contamination) | " +
         num(r.simulation.omega.room_contamination[i]) + (s.rooms[i].omega ? "" : " (auto)") +
         " |\n";
  o += "\n## Numbers\n\n";
  o += "- energy: " + energy_text(s, r.simulation.energy) + "\n";
  if (r.model_states)
    o += "- M: " + num(static_cast<int64_t>(r.model_states)) + " states, " +
         num(static_cast<int64_t>(r.model_transitions)) + " transitions\n";
  if (r.bounds)
    o += "- synthesis bounds at g = " + num(r.grid) + ": [" + format_number(r.bounds->first) +
         ", " + format_number(r.bounds->second) + "]\n";
  if (r.msigma_states)
    o += "- M^sigma: " + num(static_cast<int64_t>(r.msigma_states)) + " states, " +
         num(static_cast<int64_t>(r.msigma_transitions)) + " transitions\n";
  o +=
      "- model checker: " + std::string(r.model_checked ? "agrees with the simulator" : "not run") +
      "\n";
  o += "- time: synthesis " + format_number(r.synthesis_seconds) + " s, verification " +
       format_number(r.verification_seconds) + " s\n";
  for (const auto& n : r.notes) o += "- " + n + "\n";
  return o;
}

}  // namespace recur::scenario
