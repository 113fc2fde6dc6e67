#include "recur/report/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "recur/base/csv.h"
#include "recur/base/error.h"
#include "recur/scenario/format_number.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/simulate.h"

namespace recur::report {

using json = nlohmann::ordered_json;

namespace {

double round12(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

double parse_number(const std::string& flag, const std::string& word) {
  size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(word, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos == 0 || pos != word.size() || !std::isfinite(v))
    throw Error::usage("error: " + flag + ": not a number: \"" + word + "\"");
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The position of v among the sorted distinct values of an axis.
size_t rank_of(const std::vector<double>& sorted, double v) {
  return static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin());
}

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// results.csv's list cells (docs/csv-files.md). Names hold no commas (the scenario reader
// refuses them) but may hold spaces, '|' or ';', so a comma is the one separator that cannot
// occur in a name: the failing requirements "ID:subject" are joined by commas (the subject
// is everything after the first ':'; ids have none), and the schedule lists each robot's
// places at t = 0..T joined by commas, robots in scenario order separated by an empty item
// (two commas; place names are never empty). csv_text then quotes the cell.
std::string failing_cell(const PointResult& r) {
  std::string out;
  for (size_t i = 0; i < r.failing.size(); ++i) out += (i ? "," : "") + r.failing[i];
  return out;
}

std::string schedule_cell(const PointResult& r) {
  std::string out;
  for (size_t b = 0; b < r.schedule.size(); ++b) {
    if (b) out += ",,";
    for (size_t t = 0; t < r.schedule[b].size(); ++t) out += (t ? "," : "") + r.schedule[b][t];
  }
  return out;
}

}  // namespace

SweepSpec paper_spec() {
  return {{1, 3, 6, 10, 17, 32, 100, 316, 1000, 3162},
          {0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16},
          {1, 2, 3, 4}};
}

std::string number_text(double v) { return scenario::format_number(v); }

std::vector<double> parse_values(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : split(text, ',')) {
    if (item.empty()) throw Error::usage("error: " + flag + ": empty value in \"" + text + "\"");
    std::vector<std::string> parts = split(item, ':');
    if (parts.size() == 1) {
      out.push_back(parse_number(flag, parts[0]));
      continue;
    }
    if (parts.size() > 3)
      throw Error::usage("error: " + flag + ": a range is from:to or from:to:step, not \"" +
                         item + "\"");
    const double from = parse_number(flag, parts[0]);
    const double to = parse_number(flag, parts[1]);
    const double step = parts.size() == 3 ? parse_number(flag, parts[2]) : 1.0;
    if (step <= 0 || to < from)
      throw Error::usage("error: " + flag + ": the range \"" + item +
                         "\" needs from <= to and a positive step");
    const double n = std::floor((to - from) / step + 1e-9);
    if (n > 100000) throw Error::usage("error: " + flag + ": the range \"" + item + "\" is too long");
    for (int64_t k = 0; k <= static_cast<int64_t>(n); ++k)
      out.push_back(round12(from + static_cast<double>(k) * step));
  }
  std::set<double> seen;
  for (double v : out)
    if (!seen.insert(v).second)
      throw Error::usage("error: " + flag + ": the value " + number_text(v) + " is given twice");
  return out;
}

std::vector<uint32_t> parse_grids(const std::string& flag, const std::string& text) {
  std::vector<uint32_t> out;
  for (double v : parse_values(flag, text)) {
    if (v < 1 || v > 1000 || v != std::floor(v))
      throw Error::usage("error: " + flag + ": a grid resolution is a whole number from 1, not " +
                         number_text(v));
    out.push_back(static_cast<uint32_t>(v));
  }
  return out;
}

std::vector<SweepPoint> points(const SweepSpec& spec) {
  std::vector<SweepPoint> out;
  for (uint32_t g : spec.grids)
    for (double pr : spec.prs)
      for (double a : spec.a_bits)
        out.push_back({static_cast<uint32_t>(out.size()), g, a, pr});
  return out;
}

std::string point_key(uint32_t grid, double a_bit, double pr) {
  return "g=" + std::to_string(grid) + " a_bit=" + number_text(a_bit) + " pr=" + number_text(pr);
}

Shard parse_shard(const std::string& text) {
  auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t p1 = 0, p2 = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    const unsigned long i = std::stoul(a, &p1), n = std::stoul(b, &p2);
    if (p1 != a.size() || p2 != b.size() || a.empty() || b.empty() || a[0] == '-' || b[0] == '-')
      throw std::invalid_argument("trailing");
    s.index = static_cast<uint32_t>(i);
    s.count = static_cast<uint32_t>(n);
  } catch (const std::exception&) {
    throw Error::usage("error: --shard: expected i/n (e.g. 2/8), not \"" + text + "\"");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw Error::usage("error: --shard " + text + ": i must lie in 1..n");
  return s;
}

bool in_shard(const SweepPoint& p, const Shard& shard) {
  return p.index % shard.count == shard.index - 1;
}

size_t swept_rooms(const scenario::Scenario& s) {
  size_t n = 0;
  for (const auto& room : s.rooms) n += room.transit ? 0 : 1;
  return n;
}

scenario::Scenario scenario_at(const scenario::Scenario& base, const SweepPoint& p) {
  scenario::Scenario s = base;
  const size_t rooms = swept_rooms(s);
  if (p.pr < 0 || scenario::pr_sum_exceeds_one(std::vector<double>(rooms, p.pr)))
    throw Error::usage("error: pr " + number_text(p.pr) + " on " + std::to_string(rooms) +
                       " rooms gives a cumulative probability above 1");
  for (auto& room : s.rooms) {
    if (room.transit) continue;  // inside a door: never dirty, pr stays 0
    room.pr = p.pr;
    room.pr_given = true;
  }
  s.synthesis.a_bit = p.a_bit;
  s.synthesis.grid = p.grid;
  return s;
}

namespace {

PointResult base_result(const scenario::Scenario& s, const SweepPoint& p) {
  PointResult r;
  r.grid = p.grid;
  r.a_bit = p.a_bit;
  r.pr = p.pr;
  r.cumulative_pr = round12(static_cast<double>(swept_rooms(s)) * p.pr);
  return r;
}

}  // namespace

PointResult result_of(const scenario::Scenario& s, const SweepPoint& p,
                      const scenario::RunSummary& rs, double wall_s) {
  PointResult r = base_result(s, p);
  r.cls = scenario::verdict_name(rs.simulation.verdict);
  r.energy = rs.simulation.energy;
  r.model_states = rs.model_states;
  r.model_transitions = rs.model_transitions;
  r.msigma_states = rs.msigma_states;
  r.msigma_transitions = rs.msigma_transitions;
  if (rs.bounds) {
    r.lower = rs.bounds->first;
    r.upper = rs.bounds->second;
  }
  r.synthesis_s = rs.synthesis_seconds;
  r.verification_s = rs.verification_seconds;
  r.wall_s = wall_s;
  for (const auto& q : rs.simulation.requirements)
    if (!q.holds) r.failing.push_back(q.id + ":" + q.subject);
  r.schedule.assign(s.robots.size(), {});
  for (const auto& row : rs.schedule.place)
    for (size_t b = 0; b < row.size() && b < r.schedule.size(); ++b)
      r.schedule[b].push_back(s.places[row[b]].name);
  return r;
}

PointResult stopped_result(const scenario::Scenario& s, const SweepPoint& p,
                           const std::string& cls, const std::string& message, double wall_s) {
  PointResult r = base_result(s, p);
  r.cls = cls;
  r.message = message;
  r.wall_s = wall_s;
  return r;
}

std::string to_json_line(const PointResult& r) {
  json j;
  j["key"] = point_key(r.grid, r.a_bit, r.pr);
  j["grid"] = r.grid;
  j["a_bit"] = r.a_bit;
  j["pr"] = r.pr;
  j["cumulative_pr"] = r.cumulative_pr;
  j["class"] = r.cls;
  j["energy"] = r.energy ? json(*r.energy) : json(nullptr);
  j["model"] = {{"states", r.model_states}, {"transitions", r.model_transitions}};
  j["msigma"] = {{"states", r.msigma_states}, {"transitions", r.msigma_transitions}};
  j["bounds"] = r.lower ? json::array({*r.lower, *r.upper}) : json(nullptr);
  j["failing"] = r.failing;
  j["schedule"] = r.schedule;
  j["message"] = r.message;
  j["time_s"] = {{"synthesis", r.synthesis_s}, {"verification", r.verification_s},
                 {"wall", r.wall_s}};
  return j.dump();
}

std::optional<PointResult> from_json_line(const std::string& line) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    PointResult r;
    r.grid = j.at("grid").get<uint32_t>();
    r.a_bit = j.at("a_bit").get<double>();
    r.pr = j.at("pr").get<double>();
    r.cumulative_pr = j.at("cumulative_pr").get<double>();
    r.cls = j.at("class").get<std::string>();
    if (!j.at("energy").is_null()) r.energy = j.at("energy").get<int64_t>();
    r.model_states = j.at("model").at("states").get<uint64_t>();
    r.model_transitions = j.at("model").at("transitions").get<uint64_t>();
    r.msigma_states = j.at("msigma").at("states").get<uint64_t>();
    r.msigma_transitions = j.at("msigma").at("transitions").get<uint64_t>();
    if (!j.at("bounds").is_null()) {
      r.lower = j.at("bounds").at(0).get<double>();
      r.upper = j.at("bounds").at(1).get<double>();
    }
    r.failing = j.at("failing").get<std::vector<std::string>>();
    r.schedule = j.at("schedule").get<std::vector<std::vector<std::string>>>();
    r.message = j.at("message").get<std::string>();
    r.synthesis_s = j.at("time_s").at("synthesis").get<double>();
    r.verification_s = j.at("time_s").at("verification").get<double>();
    r.wall_s = j.at("time_s").at("wall").get<double>();
    if (j.at("key").get<std::string>() != point_key(r.grid, r.a_bit, r.pr)) return std::nullopt;
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

scenario::Schedule schedule_of(const scenario::Scenario& s, const PointResult& r) {
  if (r.schedule.size() != s.robots.size())
    throw Error::input("error: the result of " + point_key(r.grid, r.a_bit, r.pr) + " has " +
                       std::to_string(r.schedule.size()) + " robots, the scenario " +
                       std::to_string(s.robots.size()));
  scenario::Schedule out;
  const size_t steps = r.schedule.empty() ? 0 : r.schedule[0].size();
  out.place.assign(steps, std::vector<scenario::PlaceId>(s.robots.size(), 0));
  for (size_t b = 0; b < r.schedule.size(); ++b) {
    if (r.schedule[b].size() != steps) throw Error::input("error: a stored schedule is ragged");
    for (size_t t = 0; t < steps; ++t) {
      auto p = s.find_place(r.schedule[b][t]);
      if (!p) throw Error::input("error: a stored schedule names the unknown place \"" +
                                 r.schedule[b][t] + "\"");
      out.place[t][b] = *p;
    }
  }
  return out;
}

SweepSummary summarise(const std::string& scenario_name, size_t rooms, const SweepSpec& spec,
                       const std::vector<PointResult>& results) {
  SweepSummary out;
  out.scenario = scenario_name;
  out.rooms = rooms;
  out.spec = spec;
  const std::vector<SweepPoint> pts = points(spec);
  out.total = pts.size();
  std::map<std::string, const PointResult*> by_key;
  for (const auto& r : results) by_key.emplace(point_key(r.grid, r.a_bit, r.pr), &r);
  const std::vector<double> a_axis = sorted_unique(spec.a_bits), pr_axis = sorted_unique(spec.prs);
  for (uint32_t g : spec.grids) {
    GridSummary gs;
    gs.grid = g;
    // [pr rank][a rank] -> index into out.results
    std::vector<std::vector<std::optional<size_t>>> cell(
        pr_axis.size(), std::vector<std::optional<size_t>>(a_axis.size()));
    for (const auto& p : pts) {
      if (p.grid != g) continue;
      ++gs.points;
      auto it = by_key.find(point_key(p.grid, p.a_bit, p.pr));
      if (it == by_key.end()) continue;
      ++gs.done;
      const size_t idx = out.results.size();
      out.results.push_back(*it->second);
      out.results.back().best = out.results.back().border = false;
      const PointResult& r = out.results.back();
      if (r.cls == "incorrect") ++gs.incorrect;
      else if (r.cls == "correct") ++gs.correct;
      else if (r.cls == "recurrent") ++gs.recurrent;
      else ++gs.stopped;
      cell[rank_of(pr_axis, p.pr)][rank_of(a_axis, p.a_bit)] = idx;
      if (r.cls == "recurrent" && r.energy) {
        if (!gs.best || *r.energy < *out.results[*gs.best].energy) gs.best = idx;
      }
    }
    if (gs.best) out.results[*gs.best].best = true;
    auto recurrent = [&](size_t i) { return out.results[i].cls == "recurrent"; };
    std::set<size_t> border;
    for (size_t i = 0; i < pr_axis.size(); ++i)
      for (size_t k = 0; k < a_axis.size(); ++k) {
        if (!cell[i][k]) continue;
        const size_t here = *cell[i][k];
        const std::optional<size_t> next[2] = {k + 1 < a_axis.size() ? cell[i][k + 1] : std::nullopt,
                                               i + 1 < pr_axis.size() ? cell[i + 1][k] : std::nullopt};
        for (const auto& nb : next) {
          if (!nb || recurrent(here) == recurrent(*nb)) continue;
          out.results[here].border = out.results[*nb].border = true;
          border.insert(recurrent(here) ? here : *nb);
        }
      }
    gs.border.assign(border.begin(), border.end());
    out.grids.push_back(gs);
  }
  return out;
}

std::string results_csv(const SweepSummary& s) {
  std::string out =
      "index,grid,a_bit,pr,cumulative_pr,class,energy,best,border,model_states,"
      "model_transitions,msigma_states,msigma_transitions,lower,upper,synthesis_s,"
      "verification_s,wall_s,failing,schedule,message\n";
  std::map<std::string, uint32_t> index;
  for (const auto& p : points(s.spec)) index[point_key(p.grid, p.a_bit, p.pr)] = p.index;
  for (const auto& r : s.results) {
    out += std::to_string(index[point_key(r.grid, r.a_bit, r.pr)]) + "," +
           std::to_string(r.grid) + "," + number_text(r.a_bit) + "," + number_text(r.pr) + "," +
           number_text(r.cumulative_pr) + "," + csv_text(r.cls) + "," +
           (r.energy ? std::to_string(*r.energy) : "") + "," + (r.best ? "1" : "0") + "," +
           (r.border ? "1" : "0") + "," + std::to_string(r.model_states) + "," +
           std::to_string(r.model_transitions) + "," + std::to_string(r.msigma_states) + "," +
           std::to_string(r.msigma_transitions) + "," + (r.lower ? number_text(*r.lower) : "") +
           "," + (r.upper ? number_text(*r.upper) : "") + "," + fixed(r.synthesis_s, 4) + "," +
           fixed(r.verification_s, 4) + "," + fixed(r.wall_s, 4) + "," + csv_text(failing_cell(r)) +
           "," + csv_text(schedule_cell(r)) + "," + csv_text(r.message) + "\n";
  }
  return out;
}

std::string results_jsonl(const SweepSummary& s) {
  std::string out;
  for (const auto& r : s.results) out += to_json_line(r) + "\n";
  return out;
}

namespace {

std::string point_text(const PointResult& r) {
  return "a_bit=" + number_text(r.a_bit) + ", pr=" + number_text(r.pr) + " (cumulative " +
         number_text(r.cumulative_pr) + ")";
}

char class_letter(const PointResult& r) {
  if (r.cls == "recurrent") return 'R';
  if (r.cls == "correct") return 'c';
  if (r.cls == "incorrect") return 'x';
  return '!';
}

}  // namespace

std::string summary_markdown(const SweepSummary& s) {
  std::ostringstream o;
  o << "# Sweep of " << s.scenario << "\n\n";
  size_t done = 0;
  for (const auto& g : s.grids) done += g.done;
  o << done << " of " << s.total << " points done. Per-room pr is spread evenly: the cumulative "
    << "probability is " << s.rooms << " x pr.\n\n";
  o << "| g | done | incorrect | correct | recurrent | stopped | least-energy recurrent | energy |"
       " border points |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& g : s.grids) {
    o << "| " << g.grid << " | " << g.done << "/" << g.points << " | " << g.incorrect << " | "
      << g.correct << " | " << g.recurrent << " | " << g.stopped << " | "
      << (g.best ? point_text(s.results[*g.best]) : "none") << " | "
      << (g.best ? std::to_string(*s.results[*g.best].energy) : "-") << " | " << g.border.size()
      << " |\n";
  }
  const std::vector<double> a_axis = sorted_unique(s.spec.a_bits), pr_axis = sorted_unique(s.spec.prs);
  o << "\nClass map per g (R recurrent, c correct, x incorrect, ! stopped, . not done; * marks the "
       "least-energy recurrent point, a trailing ' the border):\n";
  for (const auto& g : s.grids) {
    std::map<std::pair<size_t, size_t>, const PointResult*> at;
    for (const auto& r : s.results)
      if (r.grid == g.grid) at[{rank_of(pr_axis, r.pr), rank_of(a_axis, r.a_bit)}] = &r;
    o << "\n## g = " << g.grid << "\n\n| cumulative pr \\ a_bit |";
    for (double a : a_axis) o << " " << number_text(a) << " |";
    o << "\n| ---";
    for (size_t k = 0; k < a_axis.size(); ++k) o << " | ---";
    o << " |\n";
    for (size_t i = pr_axis.size(); i-- > 0;) {
      o << "| " << number_text(round12(pr_axis[i] * static_cast<double>(s.rooms))) << " |";
      for (size_t k = 0; k < a_axis.size(); ++k) {
        auto it = at.find({i, k});
        if (it == at.end()) {
          o << " . |";
          continue;
        }
        const PointResult& r = *it->second;
        o << " " << class_letter(r) << (r.best ? "*" : "") << (r.border ? "'" : "") << " |";
      }
      o << "\n";
    }
  }
  return o.str();
}

std::string summary_json(const SweepSummary& s) {
  json j;
  j["scenario"] = s.scenario;
  j["rooms"] = s.rooms;
  j["points"] = s.total;
  size_t done = 0;
  for (const auto& g : s.grids) done += g.done;
  j["done"] = done;
  j["grids"] = json::array();
  for (const auto& g : s.grids) {
    json jg;
    jg["grid"] = g.grid;
    jg["points"] = g.points;
    jg["done"] = g.done;
    jg["counts"] = {{"incorrect", g.incorrect}, {"correct", g.correct},
                    {"recurrent", g.recurrent}, {"stopped", g.stopped}};
    if (g.best) {
      const PointResult& r = s.results[*g.best];
      jg["best"] = {{"a_bit", r.a_bit}, {"pr", r.pr}, {"cumulative_pr", r.cumulative_pr},
                    {"energy", *r.energy}};
    } else {
      jg["best"] = nullptr;
    }
    jg["border"] = json::array();
    for (size_t i : g.border)
      jg["border"].push_back({{"a_bit", s.results[i].a_bit}, {"pr", s.results[i].pr},
                              {"energy", s.results[i].energy ? json(*s.results[i].energy)
                                                             : json(nullptr)}});
    j["grids"].push_back(jg);
  }
  return j.dump(2) + "\n";
}

std::string summary_text(const SweepSummary& s) {
  std::ostringstream o;
  size_t done = 0;
  for (const auto& g : s.grids) done += g.done;
  o << "sweep of " << s.scenario << ": " << done << " of " << s.total << " points done\n";
  for (const auto& g : s.grids) {
    o << "  g=" << g.grid << ": " << g.recurrent << " recurrent, " << g.correct << " correct, "
      << g.incorrect << " incorrect";
    if (g.stopped) o << ", " << g.stopped << " stopped";
    if (g.best)
      o << "; least energy " << *s.results[*g.best].energy << " at "
        << point_text(s.results[*g.best]);
    else
      o << "; no recurrent point";
    o << "\n";
  }
  // The times (only here: the documents stay identical between runs).
  o << "  g  points  wall s (sum)  synthesis s (mean, max)  verification s (mean)\n";
  for (const auto& g : s.grids) {
    double wall = 0, syn = 0, syn_max = 0, ver = 0;
    size_t n = 0;
    for (const auto& r : s.results) {
      if (r.grid != g.grid) continue;
      ++n;
      wall += r.wall_s;
      syn += r.synthesis_s;
      syn_max = std::max(syn_max, r.synthesis_s);
      ver += r.verification_s;
    }
    const double d = n ? static_cast<double>(n) : 1.0;
    char line[160];
    std::snprintf(line, sizeof line, "  %-2u %6zu  %12.1f  %10.3f %10.3f  %12.4f\n", g.grid, n,
                  wall, syn / d, syn_max, ver / d);
    o << line;
  }
  return o.str();
}

std::string text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string manifest_json(const std::string& scenario_name, const std::string& scenario_text,
                          size_t rooms, const SweepSpec& spec) {
  json j;
  j["format"] = 1;
  j["kind"] = "recur-sweep";
  j["scenario"] = scenario_name;
  j["scenario_hash"] = text_hash(scenario_text);
  j["rooms"] = rooms;
  j["a_bit"] = spec.a_bits;
  j["pr"] = spec.prs;
  j["grid"] = spec.grids;
  return j.dump(2) + "\n";
}

Manifest read_manifest(const std::string& path, const std::string& text) {
  json j = json::parse(text, nullptr, false);
  try {
    if (j.is_discarded() || j.at("kind").get<std::string>() != "recur-sweep")
      throw Error::input(path + ": error: not a sweep manifest (sweep.json of recur sweep)");
    Manifest m;
    m.scenario = j.at("scenario").get<std::string>();
    m.scenario_hash = j.at("scenario_hash").get<std::string>();
    m.rooms = j.at("rooms").get<size_t>();
    m.spec.a_bits = j.at("a_bit").get<std::vector<double>>();
    m.spec.prs = j.at("pr").get<std::vector<double>>();
    m.spec.grids = j.at("grid").get<std::vector<uint32_t>>();
    return m;
  } catch (const json::exception& e) {
    throw Error::input(path + ": error: malformed sweep manifest: " + e.what());
  }
}

}  // namespace recur::report
