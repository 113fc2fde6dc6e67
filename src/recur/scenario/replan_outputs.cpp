// The documents of `recur replan` (replan.h): terminal text, --json and the schedule CSV.
// Pure functions from a ReplanResult to text.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "recur/base/csv.h"
#include "recur/scenario/format_number.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/replan.h"
#include "recur/scenario/schedule.h"

namespace recur::scenario {

namespace {

std::string num(int64_t v) { return std::to_string(v); }

// (energy - lower bound) / energy, as synth reports it (0 when the energy is 0).
double gap_share(int64_t energy, int64_t bound) {
  return energy > 0
             ? static_cast<double>(energy - std::min(energy, bound)) / static_cast<double>(energy)
             : 0.0;
}

std::string gap_text(int64_t energy, int64_t bound) {
  return format_number(std::round(1000.0 * gap_share(energy, bound)) / 10.0) + "%";
}

std::string clock_of(const Scenario& s, uint32_t t) {
  return clock_text(s.time.start_minute + t * s.time.step_minutes);
}

bool is_down(const ReplanResult& r, uint32_t robot) {
  return std::find(r.down.begin(), r.down.end(), robot) != r.down.end();
}

// "t | 10 11 ... 24" and a row per robot, columns aligned (the paper's Figure 4c from t0 on).
std::string rest_table(const Scenario& s, const ReplanResult& r) {
  std::vector<std::vector<std::string>> rows(1 + s.robots.size());
  rows[0].push_back("t");
  for (uint32_t r2 = 0; r2 < s.robots.size(); ++r2) rows[1 + r2].push_back(s.robots[r2].name);
  for (size_t i = 0; i < r.rest.place.size(); ++i) {
    rows[0].push_back(num(static_cast<int64_t>(r.state.step + i)));
    for (uint32_t b = 0; b < s.robots.size(); ++b)
      rows[1 + b].push_back(s.places[r.rest.place[i][b]].name);
  }
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (size_t i = 0; i < rows.size(); ++i) {
    std::string ln;
    for (size_t c = 0; c < rows[i].size(); ++c) {
      std::string cell = rows[i][c];
      cell.resize(width[c], ' ');
      ln += cell + (c == 0 ? " | " : " ");
    }
    while (!ln.empty() && ln.back() == ' ') ln.pop_back();
    if (i > 0 && is_down(r, static_cast<uint32_t>(i - 1))) ln += "  (down)";
    out += ln + "\n";
  }
  return out;
}

std::string target_text(const Scenario& s, const ReplanResult& r) {
  std::string out;
  for (uint32_t b = 0; b < s.robots.size(); ++b)
    if (!is_down(r, b))
      out += (out.empty() ? "" : ", ") + s.robots[b].name + " on " +
             s.places[s.robots[b].start].name + " with charge >= " + num(r.target.robot_charge[b]);
  for (uint32_t j = 0; j < s.rooms.size(); ++j)
    out += ", " + s.rooms[j].name + " <= " + num(r.target.room_contamination[j]);
  return out;
}

std::string down_text(const Scenario& s, const ReplanResult& r) {
  std::string out;
  for (uint32_t b : r.down)
    out += (out.empty() ? "" : ", ") + s.robots[b].name + " down in " +
           s.places[r.state.place[b]].name;
  return out;
}

std::string status_name(const ReplanResult& r) {
  return r.status == ReplanStatus::Replanned ? "replanned" : "cannot-keep";
}

std::string schedule_rows_json(const Scenario& s, const ReplanResult& r) {
  std::string o = "[";
  for (size_t i = 0; i < r.rest.place.size(); ++i)
    for (uint32_t b = 0; b < s.robots.size(); ++b) {
      if (o.size() > 1) o += ", ";
      o += "{\"step\": " + num(static_cast<int64_t>(r.state.step + i)) +
           ", \"robot\": " + json_string(s.robots[b].name) +
           ", \"place\": " + json_string(s.places[r.rest.place[i][b]].name) + "}";
    }
  return o + "]";
}

}  // namespace

std::string replan_csv(const Scenario& s, const ReplanResult& r) {
  std::string out = "step,robot,place\n";
  for (size_t i = 0; i < r.rest.place.size(); ++i)
    for (uint32_t b = 0; b < s.robots.size(); ++b)
      out += num(static_cast<int64_t>(r.state.step + i)) + "," + csv_text(s.robots[b].name) + "," +
             csv_text(s.places[r.rest.place[i][b]].name) + "\n";
  return out;
}

std::string replan_text(const Scenario& s, const ReplanResult& r) {
  const uint32_t t0 = r.state.step, T = s.period();
  std::string out = "Replanning " + (s.name.empty() ? std::string("the scenario") : s.name) +
                    " from step " + num(t0) + " (" + clock_of(s, t0) + ") to step " + num(T);
  if (!r.down.empty()) out += "; " + down_text(s, r) + " (out of service, blocking its place)";
  out += "\n";
  if (!r.target.room_contamination.empty())
    out += "rejoins " + r.rejoin + " at step " + num(T) + ": " + target_text(s, r) + "\n";
  if (r.status == ReplanStatus::CannotKeep) {
    out += "cannot keep every requirement: " + r.reason + "\n";
    for (const LostRoom& lost : r.rooms)
      out += "  " + lost.room + ": " + lost.requirement + " from step " + num(lost.step) + " (" +
             clock_of(s, lost.step) + "): " + lost.detail + "\n";
    for (const std::string& why : r.robots) out += "  " + why + "\n";
    out += "verdict: cannot-keep\n";
    return out;
  }
  out += rest_table(s, r);
  std::string failing;
  for (const RequirementResult& q : r.checks)
    if (!q.holds) failing += "  " + q.id + " " + q.subject + ": " + q.detail + "\n";
  out += failing.empty() ? "every requirement holds from step " + num(t0) +
                               " (MOVE, BC, CT, UT) and the end state rejoins the cycle (FR, "
                               "omegaR, omegaC)\n"
                         : failing;
  out += "energy: " + num(r.energy) + " (steps " + num(t0) + ".." + num(T - 1) +
         ", robots in service)\n";
  const bool search = r.method != "large-scale";
  if (r.optimal)
    out += search ? "optimal: the search was complete, so no such schedule uses less energy\n"
                  : "optimal: the large-scale method's lower bound meets the energy, so no "
                    "such schedule uses less\n";
  else
    out += std::string(search ? "best found: a budget stopped the search"
                              : "best found by the large-scale method within its budget") +
           "; lower bound " + num(r.lower_bound) + " (gap " + gap_text(r.energy, r.lower_bound) +
           ")\n";
  if (r.model_checked)
    out += "model checker: agrees with the simulator (M^sigma of the rest of the period, " +
           num(static_cast<int64_t>(r.msigma_states)) + " states)\n";
  if (r.next && r.next_scenario) {
    out += "next periods: " + r.rejoin + ", energy " + num(r.next->summary.simulation.energy) +
           ", " + verdict_name(r.next->summary.simulation.verdict) + "\n";
    out += schedule_table(*r.next_scenario, r.next->summary.schedule);
  }
  out += "verdict: replanned\n";
  return out;
}

std::string replan_json(const Scenario& s, const ReplanResult& r) {
  const bool ok = r.status == ReplanStatus::Replanned;
  std::string o = "{\"verdict\": " + json_string(status_name(r));
  o += ", \"at\": {\"step\": " + num(r.state.step) +
       ", \"time\": " + json_string(clock_of(s, r.state.step)) + "}";
  o += ", \"down\": [";
  for (size_t i = 0; i < r.down.size(); ++i)
    o += (i ? ", " : "") + std::string("{\"robot\": ") + json_string(s.robots[r.down[i]].name) +
         ", \"place\": " + json_string(s.places[r.state.place[r.down[i]]].name) + "}";
  o += "]";
  o += ", \"state\": {\"robots\": {";
  for (uint32_t b = 0; b < s.robots.size(); ++b)
    o += (b ? ", " : "") + json_string(s.robots[b].name) +
         ": {\"place\": " + json_string(s.places[r.state.place[b]].name) +
         ", \"charge\": " + num(r.state.charge[b]) + "}";
  o += "}, \"rooms\": {";
  for (uint32_t j = 0; j < s.rooms.size(); ++j)
    o += (j ? ", " : "") + json_string(s.rooms[j].name) + ": " + num(r.state.contamination[j]);
  o += "}}";
  o += ", \"rejoin\": {\"cycle\": " + json_string(r.rejoin);
  if (!r.target.room_contamination.empty()) {
    o += ", \"robots\": {";
    bool first = true;
    for (uint32_t b = 0; b < s.robots.size(); ++b) {
      if (is_down(r, b)) continue;
      o += (first ? "" : ", ") + json_string(s.robots[b].name) + ": " +
           num(r.target.robot_charge[b]);
      first = false;
    }
    o += "}, \"rooms\": {";
    for (uint32_t j = 0; j < s.rooms.size(); ++j)
      o += (j ? ", " : "") + json_string(s.rooms[j].name) + ": " +
           num(r.target.room_contamination[j]);
    o += "}";
  }
  o += "}";
  o += ", \"energy\": " + (ok ? num(r.energy) : std::string("null"));
  o += ", \"optimal\": " + std::string(ok && r.optimal ? "true" : "false");
  o += ", \"lower_bound\": " + (ok ? num(r.lower_bound) : std::string("null"));
  o += ", \"gap\": " +
       (ok ? format_number(gap_share(r.energy, r.lower_bound)) : std::string("null"));
  o += ", \"method\": " + (r.method.empty() ? std::string("null") : json_string(r.method));
  o += ", \"schedule\": " + (ok ? schedule_rows_json(s, r) : std::string("null"));
  o += ", \"requirements\": [";
  for (size_t i = 0; i < r.checks.size(); ++i) {
    const RequirementResult& q = r.checks[i];
    o += (i ? ", " : "") + std::string("{\"id\": ") + json_string(q.id) +
         ", \"subject\": " + json_string(q.subject) +
         ", \"holds\": " + (q.holds ? "true" : "false") +
         ", \"first_step\": " + (q.first_step ? num(*q.first_step) : std::string("null")) + "}";
  }
  o += "], \"model_checked\": " + std::string(r.model_checked ? "true" : "false");
  o += ", \"reason\": " + (ok ? std::string("null") : json_string(r.reason));
  o += ", \"lost_rooms\": [";
  for (size_t i = 0; i < r.rooms.size(); ++i) {
    const LostRoom& l = r.rooms[i];
    o += (i ? ", " : "") + std::string("{\"room\": ") + json_string(l.room) +
         ", \"requirement\": " + json_string(l.requirement) + ", \"step\": " + num(l.step) +
         ", \"time\": " + json_string(clock_of(s, l.step)) +
         ", \"alone\": " + (l.alone ? "true" : "false") + ", \"detail\": " + json_string(l.detail) +
         "}";
  }
  o += "], \"robots\": [";
  for (size_t i = 0; i < r.robots.size(); ++i) o += (i ? ", " : "") + json_string(r.robots[i]);
  o += "]";
  if (r.next && r.next_scenario) {  // the schedule of the next periods, as verified
    const RunSummary& n = r.next->summary;
    o += ", \"next\": {\"verdict\": " + json_string(run_verdict(n)) +
         ", \"energy\": " + num(n.simulation.energy) +
         ", \"model_checked\": " + (n.model_checked ? "true" : "false") +
         ", \"schedule\": " + schedule_json(*r.next_scenario, n.schedule) + "}";
  }
  o += ", \"seconds\": " + std::to_string(r.seconds) + "}\n";
  return o;
}

}  // namespace recur::scenario
