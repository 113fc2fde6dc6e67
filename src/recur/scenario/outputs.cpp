#include "recur/scenario/outputs.h"

#include <algorithm>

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

}  // namespace

std::string summary_json(const Scenario& s, const RunSummary& r) {
  std::string o = "{\"verdict\": " + json_string(verdict_name(r.simulation.verdict));
  o += ", \"energy\": " + num(r.simulation.energy);
  o += ", \"requirements\": " + requirements_json(r);
  o += ", \"schedule\": " + schedule_json(s, r.schedule);
  o += ", \"omega\": " + omega_json(s, r.simulation.omega);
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
  std::string o = "{\"scenario\": " + json_string(s.name);
  o += ", \"verdict\": " + json_string(verdict_name(r.simulation.verdict));
  o += ", \"energy\": " + num(r.simulation.energy);
  o += ", \"omega\": " + omega_json(s, r.simulation.omega);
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
  std::string o = schedule_table(s, r.schedule);
  int failing = 0;
  for (const auto& q : r.simulation.requirements) {
    if (q.holds) continue;
    ++failing;
    o += q.id + " fails for " + q.subject + " at step " + num(*q.first_step) + ": " + q.detail +
         "\n";
  }
  if (!failing) o += "every requirement holds (MOVE, FR, omegaR, omegaC, BC, CT, UT)\n";
  o += "omega: ";
  for (size_t i = 0; i < s.robots.size(); ++i)
    o += s.robots[i].name + "=" + num(r.simulation.omega.robot_charge[i]) + " ";
  for (size_t i = 0; i < s.rooms.size(); ++i)
    o += s.rooms[i].name + "=" + num(r.simulation.omega.room_contamination[i]) +
         (i + 1 < s.rooms.size() ? " " : "");
  o += "\nenergy: " + num(r.simulation.energy) + "\n";
  o += std::string("model checker: ") +
       (r.model_checked ? "agrees with the simulator on every requirement"
                        : "not run (simulator only)") +
       "\n";
  o += "verdict: " + verdict_name(r.simulation.verdict) + "\n";
  return o;
}

std::string report_markdown(const Scenario& s, const RunSummary& r) {
  std::string o = "# recur report" + (s.name.empty() ? std::string() : ": " + s.name) + "\n\n";
  o += "Verdict: **" + verdict_name(r.simulation.verdict) + "**";
  o += r.simulation.verdict == Verdict::Recurrent
           ? " (safe, and the schedule can repeat every period).\n\n"
       : r.simulation.verdict == Verdict::Correct
           ? " (safe for one period, but it does not end in omega, so it cannot repeat).\n\n"
           : " (a safety requirement fails).\n\n";
  o += "## Schedule (the paper's Figure 4c)\n\n" + schedule_markdown(s, r.schedule) + "\n";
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
  o += "- energy: " + num(r.simulation.energy) + "\n";
  if (r.model_states)
    o += "- M: " + num(static_cast<int64_t>(r.model_states)) + " states, " +
         num(static_cast<int64_t>(r.model_transitions)) + " transitions\n";
  if (r.bounds)
    o += "- synthesis bounds at g = " + num(r.grid) + ": [" + format_number(r.bounds->first) +
         ", " + format_number(r.bounds->second) + "]\n";
  if (r.msigma_states)
    o += "- M^sigma: " + num(static_cast<int64_t>(r.msigma_states)) + " states, " +
         num(static_cast<int64_t>(r.msigma_transitions)) + " transitions\n";
  o += "- model checker: " +
       std::string(r.model_checked ? "agrees with the simulator" : "not run") + "\n";
  o += "- time: synthesis " + format_number(r.synthesis_seconds) + " s, verification " +
       format_number(r.verification_seconds) + " s\n";
  for (const auto& n : r.notes) o += "- " + n + "\n";
  return o;
}

std::string defaults_text() {
  std::string o = "Defaults of the scenario format (design/scenario-format.md):\n";
  size_t w = 0;
  for (const auto& d : scenario_defaults()) w = std::max(w, d.key.size() + d.value.size() + 3);
  for (const auto& d : scenario_defaults()) {
    std::string kv = d.key + " = " + d.value;
    kv.resize(w, ' ');
    o += "  " + kv + "  " + d.meaning + "\n";
  }
  return o;
}

}  // namespace recur::scenario
