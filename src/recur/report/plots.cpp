// The three gnuplot pictures: the study's figure, the Pareto front and the schedule chart.
// Each script holds its data as datablocks, so it can be rerun by hand (gnuplot study.gp); it
// draws the picture twice, once per terminal (svg, pngcairo).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>

#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/base/error.h"
#include "recur/report/pictures.h"
#include "recur/report/tools.h"

namespace recur::report {

namespace {

std::string path_in(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

std::string two_terminals(const std::string& data, const std::string& body, int w, int h,
                          const std::string& svg, const std::string& png) {
  std::ostringstream o;
  // The outputs are named relative to the script's folder, where gnuplot runs (tools.h).
  o << "# written by recur report; rerun in this folder with: gnuplot "
    << std::filesystem::path(file_name_of(svg)).replace_extension(".gp").string() << "\n"
    << data;
  o << "set terminal svg size " << w << "," << h
    << " dynamic noenhanced font 'DejaVu Sans,11' background rgb 'white'\n";
  o << "set output " << gnuplot_quote(file_name_of(svg)) << "\n" << body << "unset multiplot\n";
  o << "set terminal pngcairo size " << w << "," << h
    << " noenhanced font 'DejaVu Sans,10' background rgb 'white'\n";
  o << "set output " << gnuplot_quote(file_name_of(png)) << "\n"
    << body << "unset multiplot\nset output\n";
  return o.str();
}

void run_gnuplot(const std::string& script_path) {
  run_tool_beside(script_path, {"gnuplot", file_name_of(script_path)}, "gnuplot-nox");
}

namespace {

std::string rgb_int(const std::string& hex) {
  return std::to_string(std::stoul(hex.substr(1), nullptr, 16));
}

// gnuplot wants "quoted" strings in datablocks; names are plain here but may hold spaces.
std::string data_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' ? '\'' : c);
  return out + "\"";
}

const char* kClassColour[] = {"#d62728", "#1f77b4", "#2ca02c", "#7f7f7f"};
const char* kClassName[] = {"incorrect", "correct", "recurrent", "stopped (limit or error)"};

int class_index(const std::string& cls) {
  if (cls == "incorrect") return 0;
  if (cls == "correct") return 1;
  if (cls == "recurrent") return 2;
  return 3;
}

}  // namespace

Picture study_figure(const SweepSummary& s, const std::string& dir) {
  Picture pic{"study", "", path_in(dir, "study.svg"), path_in(dir, "study.png"),
              path_in(dir, "study.csv"), path_in(dir, "study.gp")};
  pic.title = "Class of the synthesised strategy per setting (" + s.scenario + ")";
  // The data beside the picture.
  std::string csv = "grid,a_bit,pr,cumulative_pr,class,energy,best,border\n";
  for (const auto& r : s.results)
    csv += std::to_string(r.grid) + "," + number_text(r.a_bit) + "," + number_text(r.pr) + "," +
           number_text(r.cumulative_pr) + "," + r.cls + "," +
           (r.energy ? std::to_string(*r.energy) : "") + "," + (r.best ? "1" : "0") + "," +
           (r.border ? "1" : "0") + "\n";
  write_file_atomic(pic.csv, csv);

  double amin = 1, amax = 10, cmin = 0, cmax = 1;
  if (!s.spec.a_bits.empty()) {
    amin = *std::min_element(s.spec.a_bits.begin(), s.spec.a_bits.end());
    amax = *std::max_element(s.spec.a_bits.begin(), s.spec.a_bits.end());
  }
  if (!s.spec.prs.empty()) {
    cmin = *std::min_element(s.spec.prs.begin(), s.spec.prs.end()) * static_cast<double>(s.rooms);
    cmax = *std::max_element(s.spec.prs.begin(), s.spec.prs.end()) * static_cast<double>(s.rooms);
  }
  amin = std::max(amin, 1e-9);
  const double cpad = cmax > cmin ? (cmax - cmin) * 0.08 : 0.05;
  std::ostringstream data, body;
  data << "$DUMMY << EOD\n" << amax * 1e6 << " " << cmax * 1e6 << "\nEOD\n";
  const size_t n = s.grids.size();
  const size_t cols = n > 1 ? 2 : 1, rows = (n + cols - 1) / cols;
  // No figure title: the keys sit above the panels (across, not beside them, which would take
  // half the width) where a multiplot title would overlap them; each panel's title names the
  // scenario instead.
  body << "set multiplot layout " << rows << "," << cols << "\n";
  body << "set logscale x\nset xrange [" << amin / 1.8 << ":" << amax * 1.8 << "]\n";
  body << "set yrange [" << cmin - cpad << ":" << cmax + cpad << "]\n";
  body << "set xlabel 'a_bit (log scale)'\nset ylabel 'cumulative contamination probability'\n";
  body << "set grid\nset key outside top center horizontal font ',9' samplen 1\nset format y '%g'\n";
  for (size_t gi = 0; gi < n; ++gi) {
    const GridSummary& g = s.grids[gi];
    std::ostringstream blocks[4], border, best;
    for (const auto& r : s.results) {
      if (r.grid != g.grid) continue;
      blocks[class_index(r.cls)] << number_text(r.a_bit) << " " << number_text(r.cumulative_pr)
                                 << "\n";
      if (r.border) border << number_text(r.a_bit) << " " << number_text(r.cumulative_pr) << "\n";
    }
    std::string title = s.scenario + ", g = " + std::to_string(g.grid);
    body << "unset label\n";
    if (g.best) {
      const PointResult& b = s.results[*g.best];
      best << number_text(b.a_bit) << " " << number_text(b.cumulative_pr) << "\n";
      title += ": least energy " + std::to_string(*b.energy);
      body << "set label 1 " << gnuplot_quote(std::to_string(*b.energy)) << " at "
           << number_text(b.a_bit) << "," << number_text(b.cumulative_pr)
           << " offset char 1.4,0.9 front font ',10'\n";
    } else {
      title += ": no recurrent strategy";
    }
    body << "set title " << gnuplot_quote(title) << "\n";
    body << "plot $DUMMY using 1:2 notitle with points pt 7 lc rgb 'white'";
    for (int c = 0; c < 4; ++c) {
      const std::string text = blocks[c].str();
      if (text.empty()) continue;
      const std::string name = "$G" + std::to_string(gi) + "C" + std::to_string(c);
      data << name << " << EOD\n" << text << "EOD\n";
      body << ", \\\n  " << name << " using 1:2 with points pt 7 ps 1.5 lc rgb '" << kClassColour[c]
           << "' title '" << kClassName[c] << "'";
    }
    if (!border.str().empty()) {
      const std::string name = "$G" + std::to_string(gi) + "BORDER";
      data << name << " << EOD\n" << border.str() << "EOD\n";
      body << ", \\\n  " << name
           << " using 1:2 with points pt 6 ps 2.0 lw 1 lc rgb '#444444' title 'border'";
    }
    if (!best.str().empty()) {
      const std::string name = "$G" + std::to_string(gi) + "BEST";
      data << name << " << EOD\n" << best.str() << "EOD\n";
      body << ", \\\n  " << name
           << " using 1:2 with points pt 12 ps 3.2 lw 2.5 lc rgb 'black' title 'least energy'";
    }
    body << "\n";
  }
  const int w = cols == 1 ? 720 : 1240;
  const int h = static_cast<int>(rows) * 430 + 40;
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), w, h, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

Picture pareto_plot(const ParetoView& p, const std::string& dir) {
  if (p.points.empty()) throw Error::internal("pareto_plot: the front has no point");
  Picture pic{"pareto", "", path_in(dir, "pareto.svg"), path_in(dir, "pareto.png"),
              path_in(dir, "pareto.csv"), path_in(dir, "pareto.gp")};
  pic.title = "Pareto front of energy against worst contamination (" + p.scenario + ")" +
              (p.complete ? "" : ", incomplete: a budget cut a solve");
  // The data beside the picture, in the front's order (decreasing worst contamination).
  std::string csv = "worst_contamination,energy,status,verdict,chosen\n";
  for (size_t i = 0; i < p.points.size(); ++i) {
    const scenario::ParetoRow& r = p.points[i];
    csv += std::to_string(r.worst_contamination) + "," + std::to_string(r.energy) + "," +
           csv_text(r.status) + "," + csv_text(r.verdict) + "," + (p.chosen == i ? "1" : "0") +
           "\n";
  }
  write_file_atomic(pic.csv, csv);

  // By increasing worst contamination, so that `with steps` draws the staircase: from each
  // point across to the next one's contamination, then down to its energy.
  std::vector<size_t> order(p.points.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return p.points[a].worst_contamination < p.points[b].worst_contamination;
  });
  int64_t xmin = p.points[order.front()].worst_contamination;
  int64_t xmax = p.points[order.back()].worst_contamination;
  int64_t ymin = p.points.front().energy, ymax = ymin;
  std::ostringstream data, body, hollow, chosen;
  data << "$FRONT << EOD\n";
  for (size_t i : order) {
    const scenario::ParetoRow& r = p.points[i];
    ymin = std::min(ymin, r.energy);
    ymax = std::max(ymax, r.energy);
    const std::string xy = std::to_string(r.worst_contamination) + " " + std::to_string(r.energy);
    data << xy << " " << data_string("energy " + std::to_string(r.energy)) << "\n";
    if (r.status != "optimal") hollow << xy << "\n";
    if (p.chosen == i) chosen << xy << "\n";
  }
  data << "EOD\n";
  const double ypad = std::max(1.0, static_cast<double>(ymax - ymin) * 0.15);
  body << "set title " << gnuplot_quote(pic.title) << "\n";
  body << "set xrange [" << xmin - 1 << ":" << xmax + 1 << "]\n";
  body << "set yrange [" << static_cast<double>(ymin) - ypad << ":"
       << static_cast<double>(ymax) + ypad << "]\n";
  if (xmax - xmin <= 30) body << "set xtics 1\n";
  body << "set xlabel 'worst contamination (max over rooms and steps, from the worst state of "
          "omega)'\nset ylabel 'energy'\n";
  body << "set grid\nset key outside right top vertical font ',9' samplen 1\nset format y '%g'\n";
  body << "plot $FRONT using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'Pareto front', \\\n"
          "  $FRONT using 1:2 with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'optimal point', \\\n"
          "  $FRONT using 1:2:3 with labels offset char 0,1.8 font ',9' notitle";
  if (!hollow.str().empty()) {
    data << "$HOLLOW << EOD\n" << hollow.str() << "EOD\n";
    body << ", \\\n  $HOLLOW using 1:2 with points pt 7 ps 1.2 lc rgb 'white' notitle, \\\n"
            "  $HOLLOW using 1:2 with points pt 6 ps 1.5 lw 1.5 lc rgb '#1f77b4' "
            "title 'best found (budget)'";
  }
  if (!chosen.str().empty()) {
    data << "$CHOSEN << EOD\n" << chosen.str() << "EOD\n";
    body << ", \\\n  $CHOSEN using 1:2 with points pt 12 ps 3.2 lw 2.5 lc rgb 'black' "
            "title 'the schedule shown'";
  }
  body << "\n";
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), 900, 480, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

Picture schedule_chart(const scenario::Scenario& s, const scenario::SimulationResult& sim,
                       const std::string& dir) {
  Picture pic{"schedule", "", path_in(dir, "schedule.svg"), path_in(dir, "schedule.png"),
              path_in(dir, "schedule.csv"), path_in(dir, "schedule.gp")};
  pic.title = "One period from the worst state of omega (" + s.name + ", verdict " +
              scenario::verdict_name(sim.verdict) + ", energy " + std::to_string(sim.energy) + ")";
  const scenario::Trace& tr = sim.trace;
  const uint32_t T = s.period();
  const size_t steps = tr.position.size();
  // The data beside the picture: one row per step.
  std::string csv = "step,clock";
  for (const auto& b : s.robots)
    csv += "," + csv_text(b.name + "_place") + "," + csv_text(b.name + "_charge");
  for (const auto& r : s.rooms)
    csv += "," + csv_text(r.name + "_contamination") + "," + csv_text(r.name + "_in_use");
  csv += "\n";
  for (size_t t = 0; t < steps; ++t) {
    csv += std::to_string(t) + "," +
           scenario::clock_text(s.time.start_minute + static_cast<int64_t>(t) * s.time.step_minutes);
    for (size_t b = 0; b < s.robots.size(); ++b)
      csv += "," + csv_text(s.places[tr.position[t][b]].name) + "," +
             std::to_string(tr.charge[t][b]);
    for (size_t r = 0; r < s.rooms.size(); ++r)
      csv += "," + std::to_string(tr.contamination[t][r]) + "," +
             (t < T && s.blocked(static_cast<uint32_t>(r), static_cast<uint32_t>(t)) ? "1" : "0");
    csv += "\n";
  }
  write_file_atomic(pic.csv, csv);

  const size_t k = s.robots.size(), m = s.rooms.size(), nrows = k + m;
  std::ostringstream data, body;
  // Cells: x y xlow xhigh ylow yhigh colour label. Robots on top, then the rooms' use rows.
  data << "$CELLS << EOD\n";
  for (size_t b = 0; b < k; ++b) {
    const double y = static_cast<double>(nrows - b);
    for (uint32_t t = 0; t < T && t < steps; ++t) {
      const scenario::Place& p = s.places[tr.position[t][b]];
      const std::string colour =
          p.kind == scenario::PlaceKind::Charger ? charger_colour(p.index) : room_colour(p.index);
      data << t + 0.5 << " " << y << " " << t << " " << t + 1 << " " << y - 0.4 << " " << y + 0.4
           << " " << rgb_int(colour) << " " << data_string(p.name) << "\n";
    }
  }
  bool any_use = false;
  for (size_t r = 0; r < m; ++r) {
    const double y = static_cast<double>(m - r);
    for (uint32_t t : s.rooms[r].blocked_steps) {
      any_use = true;
      data << t + 0.5 << " " << y << " " << t << " " << t + 1 << " " << y - 0.3 << " " << y + 0.3
           << " " << rgb_int("#9a9a9a") << " " << data_string("use") << "\n";
    }
  }
  if (!any_use) data << "-10 -10 -11 -10 -11 -10 0 \"\"\n";
  data << "EOD\n$TRACE << EOD\n";
  for (size_t t = 0; t < steps; ++t) {
    data << t;
    for (size_t r = 0; r < m; ++r) data << " " << tr.contamination[t][r];
    for (size_t b = 0; b < k; ++b) data << " " << tr.charge[t][b];
    data << "\n";
  }
  data << "EOD\n";

  const double lm = 0.11, rm = 0.83;
  body << "set multiplot title " << gnuplot_quote(pic.title) << "\n";
  body << "set lmargin at screen " << lm << "\nset rmargin at screen " << rm << "\n";
  body << "set xrange [0:" << T << "]\nset xtics 0,1 font ',8'\nset grid xtics\n";
  body << "set key outside right top font ',9'\n";
  // Panel 1: places and room use.
  body << "set tmargin at screen 0.92\nset bmargin at screen 0.64\n";
  body << "set yrange [0.4:" << nrows + 0.6 << "]\nset ytics (";
  for (size_t b = 0; b < k; ++b) body << (b ? ", " : "") << gnuplot_quote(s.robots[b].name) << " " << nrows - b;
  for (size_t r = 0; r < m; ++r)
    body << ", " << gnuplot_quote(s.rooms[r].name + " in use") << " " << m - r;
  body << ")\nset title 'place of each robot at step t (until t+1); rooms in use shaded' font ',10'\n";
  body << "unset xlabel\nset ylabel ''\n";
  body << "plot $CELLS using 1:2:3:4:5:6:7 with boxxyerror fs solid 0.9 noborder lc rgb variable "
          "notitle, \\\n  $CELLS using 1:2:8 with labels font ',7' notitle\n";
  // Panels 2 and 3: one line per room (robot) with its omega in the key, omega dotted in its
  // colour, the thresholds grey and dashed with a label naming who shares them.
  auto levels = [&](const std::map<int64_t, std::string>& by_value, const std::string& what) {
    int n = 0;
    for (const auto& [v, names] : by_value) {
      body << "set label " << ++n << " " << gnuplot_quote(what + " " + std::to_string(v) + ": " + names)
           << " at graph 0.005, first " << v << " offset 0,0.55 left font ',8' textcolor rgb '#444444'\n";
    }
  };
  auto plot_lines = [&](size_t first_column, const std::vector<std::string>& names,
                        const std::vector<int64_t>& omega, const std::map<int64_t, std::string>& lv) {
    body << "plot ";
    for (size_t i = 0; i < names.size(); ++i) {
      const std::string om = i < omega.size() ? std::to_string(omega[i]) : "?";
      body << (i ? ", \\\n  " : "") << "$TRACE using 1:" << first_column + i
           << " with linespoints pt 7 ps 0.5 lw 2 lc rgb '" << robot_colour(i) << "' title "
           << gnuplot_quote(names[i] + " (omega " + om + ")");
    }
    for (size_t i = 0; i < names.size() && i < omega.size(); ++i)
      body << ", \\\n  " << omega[i] << " with lines dt 3 lw 1 lc rgb '" << robot_colour(i)
           << "' notitle";
    for (const auto& level : lv)
      body << ", \\\n  " << level.first << " with lines dt 2 lw 1.5 lc rgb '#555555' notitle";
  };
  std::map<int64_t, std::string> thresholds, capacities;
  std::vector<std::string> room_names, robot_names;
  int64_t cmax = 1, qmax = 1;
  for (const auto& r : s.rooms) {
    thresholds[r.threshold] += (thresholds[r.threshold].empty() ? "" : " ") + r.name;
    room_names.push_back(r.name);
    cmax = std::max(cmax, r.threshold);
  }
  for (const auto& b : s.robots) {
    capacities[b.capacity] += (capacities[b.capacity].empty() ? "" : " ") + b.name;
    robot_names.push_back(b.name);
    qmax = std::max(qmax, b.capacity);
  }
  body << "set tmargin at screen 0.555\nset bmargin at screen 0.35\n";
  body << "set yrange [0:" << cmax + 2 << "]\nset ytics autofreq font ',8'\nset ylabel 'contamination'\n";
  body << "set title 'contamination of each room from its omega (dotted); CT thresholds dashed' font ',10'\n";
  levels(thresholds, "threshold");
  plot_lines(2, room_names, sim.omega.room_contamination, thresholds);
  body << "\nunset label\n";
  body << "set tmargin at screen 0.265\nset bmargin at screen 0.07\n";
  body << "set yrange [-0.5:" << qmax + 2 << "]\nset ylabel 'charge'\nset xlabel 'step t'\n";
  body << "set title 'charge of each battery from its omega (dotted); capacity dashed, empty (BC) red' font ',10'\n";
  levels(capacities, "capacity");
  plot_lines(m + 2, robot_names, sim.omega.robot_charge, capacities);
  body << ", \\\n  0 with lines lw 1.5 lc rgb '#d62728' title 'empty'\nunset label\n";
  const int w = std::max(900, static_cast<int>(T) * 34 + 360);
  const int h = 720 + static_cast<int>(nrows) * 18;
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), w, h, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

}  // namespace recur::report
