// The resolved values come from the Scenario (so they are exactly what the planners see);
// the YAML tree is read again only for the line of each key the file gives.
#include "recur/scenario/explain_values.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "recur/scenario/format_number.h"
#include "recur/scenario/units.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::scenario {

namespace {

struct Line {
  std::string key, value, origin;
};

// The node at a path of map keys, or an undefined node.
YAML::Node at(const YAML::Node& root, const std::vector<std::string>& path) {
  // Node::operator= would assign through to the node it refers to (yaml-cpp's reference
  // semantics); reset() rebinds, so the walk never modifies the tree and keeps its marks.
  YAML::Node n;
  n.reset(root);
  for (const std::string& k : path) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    bool found = false;
    for (const auto& kv : n)
      if (!found && kv.first.IsScalar() && kv.first.Scalar() == k) {
        n.reset(kv.second);
        found = true;
      }
    if (!found) return YAML::Node(YAML::NodeType::Undefined);
  }
  return n;
}

std::string default_meaning(const std::string& generic_key) {
  for (const DefaultValue& d : scenario_defaults())
    if (d.key == generic_key) return "default: " + d.meaning;
  return "default";
}

std::string steps_text(const std::vector<uint32_t>& steps) {
  if (steps.empty()) return "no step";
  std::string o;
  for (size_t i = 0; i < steps.size();) {
    size_t j = i;
    while (j + 1 < steps.size() && steps[j + 1] == steps[j] + 1) ++j;
    if (!o.empty()) o += ", ";
    o += std::to_string(steps[i]);
    if (j > i) o += ".." + std::to_string(steps[j]);
    i = j + 1;
  }
  return (steps.size() == 1 ? "step " : "steps ") + o;
}

// v/unit as the file would write it ("0.5", "1/3").
std::string fraction_of(int64_t v, int64_t unit) {
  const int64_t g = std::gcd(v, unit);
  return fraction_text({v / g, unit / g});
}

std::string duration_text(int64_t minutes) {
  if (minutes % 60 == 0) return std::to_string(minutes / 60) + "h";
  return std::to_string(minutes) + "m";
}

}  // namespace

std::string explain_values(const SourceFile& file, const Scenario& s) {
  const YAML::Node root = YAML::Load(file.text);
  std::vector<Line> lines;
  // One resolved field: its line in the file when the file gives it, else its default.
  auto field = [&](const std::string& key, const std::vector<std::string>& path,
                   const std::string& value, const std::string& generic_key) {
    const YAML::Node n = at(root, path);
    std::string origin;
    if (n.IsDefined() && !n.IsNull())
      origin = file.name + ":" + std::to_string(n.Mark().line + 1);
    else
      origin = default_meaning(generic_key);
    lines.push_back({key, value, origin});
  };
  auto given = [&](const std::vector<std::string>& path) {
    const YAML::Node n = at(root, path);
    return n.IsDefined() && !n.IsNull();
  };

  field("name", {"name"}, "\"" + s.name + "\"", "name");
  if (!given({"name"})) lines.back().origin = "the file's name";
  field("time.step", {"time", "step"}, duration_text(s.time.step_minutes), "time.step");
  field("time.period", {"time", "period"},
        std::to_string(s.time.period) + " steps (" +
            duration_text(s.time.step_minutes * s.time.period) + ")",
        "time.period");
  field("time.start", {"time", "start"}, "\"" + clock_text(s.time.start_minute) + "\"",
        "time.start");
  if (s.time.start_day) {
    static const char* kDays[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
    field("time.start_day", {"time", "start_day"}, kDays[*s.time.start_day], "");
  }
  if (s.time.speed || given({"time", "speed"}))
    field("time.speed", {"time", "speed"},
          s.time.speed ? format_number(*s.time.speed) + " m/s" : "none", "time.speed");
  for (const Room& r : s.rooms) {
    if (r.transit) continue;  // shown with its door below
    const std::string k = "building.rooms." + r.name;
    const std::vector<std::string> p = {"building", "rooms", r.name};
    auto sub = [&](const char* name) {
      std::vector<std::string> q = p;
      q.push_back(name);
      return q;
    };
    // Scaled values say their unit and the file's value per step they stand for.
    const std::string unit = r.unit > 1 ? " (in 1/" + std::to_string(r.unit) + " units: " : "";
    field(k + ".rate", sub("rate"),
          std::to_string(r.rate) + " per step" +
              (r.unit > 1 ? unit + fraction_of(r.rate, r.unit) + " per step)" : ""),
          "building.rooms.<room>.rate");
    field(k + ".threshold", sub("threshold"),
          std::to_string(r.threshold) +
              (r.unit > 1 ? unit + fraction_of(r.threshold, r.unit) + ")" : ""),
          "");
    field(k + ".pr", sub("pr"), format_number(r.pr) + (r.pr_given ? "" : " (= rate/threshold)"),
          "building.rooms.<room>.pr");
    field(k + ".omega", sub("omega"),
          r.omega ? std::to_string(*r.omega) +
                        (r.unit > 1 ? unit + fraction_of(*r.omega, r.unit) + ")" : "")
                  : "auto",
          "building.rooms.<room>.omega");
    if (!r.windows.empty()) {
      std::string w;
      for (const Window& win : r.windows) w += (w.empty() ? "" : ", ") + win.text;
      field("timetable." + r.name, {"timetable", r.name},
            w + " -> in use at " + steps_text(r.blocked_steps), "timetable");
    }
  }
  for (const Robot& r : s.robots) {
    const std::string k = "robots." + r.name;
    auto sub = [&](const char* name) { return std::vector<std::string>{"robots", r.name, name}; };
    field(k + ".start", sub("start"), s.places[r.start].name, "");
    // All robots share one battery unit (energies add up across robots).
    const int64_t bu = s.battery_unit;
    auto battery = [&](int64_t v, const char* per) {
      return std::to_string(v) + per +
             (bu > 1 ? " (in 1/" + std::to_string(bu) + " units: " + fraction_of(v, bu) + per + ")"
                     : "");
    };
    field(k + ".capacity", sub("capacity"), battery(r.capacity, ""), "");
    field(k + ".charge", sub("charge"), battery(r.charge, " per step"), "");
    field(k + ".discharge", sub("discharge"), battery(r.discharge, " per step"),
          "robots.<robot>.discharge");
    field(k + ".omega", sub("omega"), r.omega ? battery(*r.omega, "") : "auto",
          "robots.<robot>.omega");
    if (r.speed) field(k + ".speed", sub("speed"), format_number(*r.speed) + " m/s", "");
  }
  // The file's doors: a door of N > 1 steps became a chain of N one-step doors.
  size_t file_doors = s.doors.size();
  for (const Travel& t : s.travels)
    if (t.steps > 1) file_doors -= t.steps - 1;
  field("building.doors", {"building", "doors"}, std::to_string(file_doors) + " doors",
        "building.doors");
  // Each door with a travel time: its steps, its transit places and how the steps were found.
  for (const Travel& t : s.travels) {
    std::string v = std::to_string(t.steps) + (t.steps == 1 ? " step" : " steps");
    for (size_t i = 0; i < t.transit.size(); ++i)
      v += (i ? ", " : " (through ") + s.places[t.transit[i]].name;
    if (!t.transit.empty()) v += ")";
    lines.push_back({"door " + t.from + "-" + t.to, v,
                     file.name + ":" + std::to_string(line_col(file.text, t.where.begin).line) +
                         (t.basis == "given" ? "" : " (" + t.basis + ")")});
  }
  field("synthesis.a_lot", {"synthesis", "a_lot"}, format_number(s.synthesis.a_lot),
        "synthesis.a_lot");
  field("synthesis.a_bit", {"synthesis", "a_bit"}, format_number(s.synthesis.a_bit),
        "synthesis.a_bit");
  field("synthesis.grid", {"synthesis", "grid"}, std::to_string(s.synthesis.grid),
        "synthesis.grid");

  size_t w = 0;
  for (const Line& l : lines) w = std::max(w, l.key.size() + l.value.size() + 3);
  std::string o =
      "Values of " + file.name + " as recur resolves them (format: docs/scenario-format.md):\n";
  for (const Line& l : lines) {
    std::string kv = l.key + " = " + l.value;
    kv.resize(w, ' ');
    o += "  " + kv + "  " + l.origin + "\n";
  }
  return o;
}

}  // namespace recur::scenario
