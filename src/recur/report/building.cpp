// The strategy on the building (the paper's Figure 4a/4b) through Graphviz neato.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/report/pictures.h"
#include "recur/report/tools.h"

namespace recur::report {

Picture building_figure(const scenario::Scenario& s, const scenario::Schedule& schedule,
                        const std::string& dir, const std::set<std::string>& blocking) {
  auto in = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
  Picture pic{"building", "", in("building.svg"), in("building.png"), in("building.csv"),
              in("building.dot")};
  pic.title = schedule.place.empty()
                  ? "The building (" + s.name + "): doors grey, what blocks every schedule red"
                  : "The strategy on the building (" + s.name +
                        "): doors grey, each robot's moves in its colour, labelled with the "
                        "steps t";
  // Moves per robot and (from, to), with the steps at which they are taken.
  std::map<std::tuple<size_t, scenario::PlaceId, scenario::PlaceId>, std::vector<uint32_t>> moves;
  for (uint32_t t = 0; t + 1 < schedule.place.size(); ++t)
    for (size_t b = 0; b < s.robots.size(); ++b) {
      const scenario::PlaceId from = schedule.place[t][b], to = schedule.place[t + 1][b];
      if (from != to) moves[{b, from, to}].push_back(t);
    }
  std::string csv = "kind,robot,from,to,steps\n";
  for (const auto& d : s.doors)
    csv += "door,," + csv_text(s.places[d.a].name) + "," + csv_text(s.places[d.b].name) + ",\n";
  for (const auto& [key, steps] : moves) {
    std::string list;
    for (uint32_t t : steps) list += (list.empty() ? "" : " ") + std::to_string(t);
    csv += "move," + csv_text(s.robots[std::get<0>(key)].name) + "," +
           csv_text(s.places[std::get<1>(key)].name) + "," +
           csv_text(s.places[std::get<2>(key)].name) + "," + list + "\n";
  }
  write_file_atomic(pic.csv, csv);

  std::ostringstream d;
  d << "digraph building {\n"
    // overlap=scale spreads the whole layout (keeping its shape) until the nodes, with the
    // sep margin around each, are apart: the margin leaves the move labels around a hub
    // their room, where prism's shrinking (overlap=false) packed them onto each other.
    // xlabel with forcelabels places each label beside its arc, avoiding the other labels.
    << "  graph [layout=neato, overlap=scale, splines=true, sep=\"+24\", esep=\"+10\", "
       "forcelabels=true, "
       "fontname=\"DejaVu Sans\", label="
    << dot_quote(s.name) << ", labelloc=t, pad=0.3];\n"
    << "  node [fontname=\"DejaVu Sans\", style=filled, penwidth=1.2];\n"
    << "  edge [fontname=\"DejaVu Sans\", fontsize=9];\n";
  for (scenario::PlaceId q = 0; q < s.places.size(); ++q) {
    const auto& p = s.places[q];
    // A place that blocks every schedule (an infeasible result's list): red and bold.
    const std::string mark =
        blocking.count(p.name) ? ", color=\"#d62728\", penwidth=3.5, fontcolor=\"#d62728\"" : "";
    if (s.is_transit(q))  // a step inside a door of several steps: a dot on the door's way
      d << "  " << dot_quote(p.name) << " [shape=point, width=0.14, color=\"#909090\", "
        << "fillcolor=\"#909090\", tooltip=" << dot_quote(p.name) << "];\n";
    else if (p.kind == scenario::PlaceKind::Charger)
      d << "  " << dot_quote(p.name) << " [shape=box, fillcolor=\"" << charger_colour(p.index)
        << "\", label=" << dot_quote(p.name + "\ncharger") << mark << "];\n";
    else
      d << "  " << dot_quote(p.name) << " [shape=ellipse, fillcolor=\"" << room_colour(p.index)
        << "\"" << mark << "];\n";
  }
  // A door carries up to two labelled arcs per robot that uses it; lengthen it by the number
  // of robots beyond the first, so that neato has room to set their labels apart.
  std::map<std::pair<scenario::PlaceId, scenario::PlaceId>, std::set<size_t>> users;
  for (const auto& [key, steps] : moves) {
    const auto [b, from, to] = key;
    users[{std::min(from, to), std::max(from, to)}].insert(b);
  }
  // Around a hub (a corridor with many doors) the labels sit at the middle of its doors, all
  // close to the hub: a door's length grows with its ends' degree, so that the middles, and
  // with them the labels, lie on a circle wide enough to hold them side by side.
  std::map<scenario::PlaceId, size_t> degree;
  for (const auto& door : s.doors) {
    ++degree[door.a];
    ++degree[door.b];
  }
  for (const auto& door : s.doors) {
    const auto it = users.find({std::min(door.a, door.b), std::max(door.a, door.b)});
    const size_t k = it == users.end() ? 0 : it->second.size();
    const size_t hub = std::max(degree[door.a], degree[door.b]);
    const double len = 1.6 + 0.9 * static_cast<double>(k > 1 ? k - 1 : 0) +
                       (k > 0 && hub > 3 ? 0.35 * static_cast<double>(hub - 3) : 0.0);
    d << "  " << dot_quote(s.places[door.a].name) << " -> " << dot_quote(s.places[door.b].name)
      << " [dir=none, color=\"#b0b0b0\", penwidth=5, len=" << len << "];\n";
  }
  for (const auto& [key, steps] : moves) {
    std::string list;
    for (uint32_t t : steps) list += (list.empty() ? "" : ",") + std::to_string(t);
    const std::string colour = robot_colour(std::get<0>(key));
    const std::string who = s.robots.size() > 1 ? s.robots[std::get<0>(key)].name + ": " : "";
    d << "  " << dot_quote(s.places[std::get<1>(key)].name) << " -> "
      << dot_quote(s.places[std::get<2>(key)].name) << " [color=\"" << colour << "\", fontcolor=\""
      << colour << "\", penwidth=1.6, arrowsize=0.8, xlabel=" << dot_quote(who + list) << "];\n";
  }
  // A legend: one entry per robot.
  if (!s.robots.empty()) {
    d << "  legend [shape=plaintext, style=\"\", pos=\"0,0\", label=<<table border=\"0\" "
         "cellspacing=\"2\">";
    for (size_t b = 0; b < s.robots.size(); ++b)
      d << "<tr><td><font color=\"" << robot_colour(b) << "\">&#9632; "
        << html_escape(s.robots[b].name) << "</font></td></tr>";
    d << "</table>>];\n";
  }
  d << "}\n";
  write_file_atomic(pic.source, d.str());
  // In the picture's folder, with file names only (tools.h): no path reaches dot's argv.
  const std::string src = file_name_of(pic.source);
  run_tool_beside(pic.source, {"dot", "-Kneato", "-Tsvg", src, "-o" + file_name_of(pic.svg)},
                  "graphviz");
  run_tool_beside(pic.source,
                  {"dot", "-Kneato", "-Tpng", "-Gdpi=110", src, "-o" + file_name_of(pic.png)},
                  "graphviz");
  return pic;
}

}  // namespace recur::report
