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
#include "recur/report/gnuplot.h"
#include "recur/report/pictures.h"
#include "recur/report/tools.h"

namespace recur::report {

namespace {

std::string path_in(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

// The script: datablocks, then the body once per terminal.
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

// "correct" (safe for one period, cannot repeat) is a failure for a facility: orange, a
// warning, never the blue or green of a pass.
const char* kClassColour[] = {"#d62728", "#ff7f0e", "#2ca02c", "#7f7f7f"};
const char* kClassName[] = {"incorrect (unsafe)", "correct (not recurrent)", "recurrent",
                            "stopped (limit or error)"};

int class_index(const std::string& cls) {
  if (cls == "incorrect") return 0;
  if (cls == "correct") return 1;
  if (cls == "recurrent") return 2;
  return 3;
}

// The name cut to at most `chars` characters ("Kitche.."), "" when not even one fits.
std::string fit_label(const std::string& name, double chars) {
  const size_t n = chars < 1 ? 0 : static_cast<size_t>(chars);
  if (name.size() <= n) return name;
  if (n < 3) return n ? name.substr(0, n) : "";
  return name.substr(0, n - 2) + "..";
}

// "set xtics ("00:00" 0, "01:00" 1, ...)": the clock time of every n-th step, n the least
// that leaves a label ("23:30", about 32 px at ',8') its room.
std::string clock_tics(const scenario::Scenario& s, uint32_t T, double step_px) {
  const uint32_t every = std::max<uint32_t>(1, static_cast<uint32_t>(std::ceil(36.0 / step_px)));
  std::string o = "set xtics (";
  for (uint32_t t = 0; t <= T; t += every)
    o += (t ? ", " : "") +
         gnuplot_quote(scenario::clock_text(s.time.start_minute +
                                            static_cast<int64_t>(t) * s.time.step_minutes)) +
         " " + std::to_string(t);
  return o + ") font ',8'\n";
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
  const int w = cols == 1 ? 720 : 1240;
  const int h = static_cast<int>(rows) * 430 + 70;
  // One legend for every panel, across the top of the figure: the first panel carries every
  // entry that any panel draws (a class it lacks through an off-range point), the others
  // none, and the layout's fixed margins keep the panels the same size. No figure title: each
  // panel's title names the scenario.
  bool any_class[4] = {false, false, false, false};
  bool any_border = false, any_best = false;
  for (const auto& r : s.results) {
    any_class[class_index(r.cls)] = true;
    any_border = any_border || r.border;
  }
  for (const auto& g : s.grids) any_best = any_best || g.best.has_value();
  body << "set multiplot layout " << rows << "," << cols << " margins 0.08,0.97," << 50.0 / h << ","
       << 1.0 - 70.0 / h << " spacing 0.08," << 90.0 / h << "\n";
  body << "set logscale x\nset xrange [" << amin / 1.8 << ":" << amax * 1.8 << "]\n";
  body << "set yrange [" << cmin - cpad << ":" << cmax + cpad << "]\n";
  body << "set xlabel 'a_bit (log scale)'\nset ylabel 'cumulative contamination probability'\n";
  body << "set grid\nset format y '%g'\n";
  for (size_t gi = 0; gi < n; ++gi) {
    const bool keyed = gi == 0;  // the panel whose key is the figure's legend
    if (keyed)
      body << "set key at screen 0.5," << 1.0 - 8.0 / h
           << " center top horizontal font ',9' samplen 1 width 1\n";
    else
      body << "unset key\n";
    // A panel's entry: titled in the keyed panel, else without a title.
    const auto entry = [&](const std::string& title) {
      return keyed ? " title " + gnuplot_quote(title) : std::string(" notitle");
    };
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
    // Data of this panel, or the off-range $DUMMY for a legend entry it has no point of.
    const auto source = [&](const std::string& suffix, const std::string& text, bool wanted) {
      if (!text.empty()) {
        std::string name = "$G" + std::to_string(gi) + suffix;
        data << name << " << EOD\n" << text << "EOD\n";
        return name;
      }
      return keyed && wanted ? std::string("$DUMMY") : std::string();
    };
    for (int c = 0; c < 4; ++c) {
      const std::string name = source("C" + std::to_string(c), blocks[c].str(), any_class[c]);
      if (name.empty()) continue;
      body << ", \\\n  " << name << " using 1:2 with points pt 7 ps 1.5 lc rgb '" << kClassColour[c]
           << "'" << entry(kClassName[c]);
    }
    const std::string border_name = source("BORDER", border.str(), any_border);
    if (!border_name.empty())
      body << ", \\\n  " << border_name
           << " using 1:2 with points pt 6 ps 2.0 lw 1 lc rgb '#444444'" << entry("border");
    const std::string best_name = source("BEST", best.str(), any_best);
    if (!best_name.empty())
      body << ", \\\n  " << best_name << " using 1:2 with points pt 12 ps 3.2 lw 2.5 lc rgb 'black'"
           << entry("least energy");
    body << "\n";
  }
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
              scenario::verdict_label(sim.verdict) + ", energy " + std::to_string(sim.energy) + ")";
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
  const int w = std::max(900, static_cast<int>(T) * 34 + 360);
  const int h = 720 + static_cast<int>(nrows) * 18;
  // The left margin holds the row names ("Kitchen in use"): wide enough for the longest.
  size_t longest = 0;
  for (const auto& b : s.robots) longest = std::max(longest, b.name.size());
  for (const auto& r : s.rooms) longest = std::max(longest, r.name.size() + 7);
  const double lm = std::min(0.3, std::max(0.11, (static_cast<double>(longest) * 6.5 + 40) / w));
  // The right margin holds the keys ("Kitchen (omega 12)", the line sample beside it).
  size_t key = 0;
  for (const auto& b : s.robots) key = std::max(key, b.name.size() + 12);
  for (const auto& r : s.rooms) key = std::max(key, r.name.size() + 12);
  const double rm = std::max(0.6, std::min(0.83, 1.0 - (static_cast<double>(key) * 6.5 + 60) / w));
  // Pixels per step in the plot, and per character of the cells' font (',7': about 5.5 px,
  // DejaVu Sans being wide).
  const double step_px = (rm - lm) * w / std::max<uint32_t>(T, 1);
  std::ostringstream data, body;
  // Cells: x y xlow xhigh ylow yhigh colour label. Robots on top, then the rooms' use rows.
  // A robot's stay in one place is one cell, its name fitted into it (cut with ".." when
  // longer), so that names never run into the next cell.
  data << "$CELLS << EOD\n";
  for (size_t b = 0; b < k; ++b) {
    const double y = static_cast<double>(nrows - b);
    for (uint32_t t = 0; t < T && t < steps;) {
      const scenario::PlaceId at = tr.position[t][b];
      uint32_t end = t + 1;
      while (end < T && end < steps && tr.position[end][b] == at) ++end;
      const scenario::Place& p = s.places[at];
      const std::string colour =
          p.kind == scenario::PlaceKind::Charger ? charger_colour(p.index) : room_colour(p.index);
      data << (t + end) / 2.0 << " " << y << " " << t << " " << end << " " << y - 0.4 << " "
           << y + 0.4 << " " << rgb_int(colour) << " "
           << data_string(fit_label(p.name, static_cast<double>(end - t) * step_px / 5.5)) << "\n";
      t = end;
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

  body << "set multiplot title " << gnuplot_quote(pic.title) << "\n";
  body << "set lmargin at screen " << lm << "\nset rmargin at screen " << rm << "\n";
  // Clock time across (the scenario's time.start + t steps), every step while the labels
  // fit, else every n-th step; step numbers stay in the CSV.
  body << "set xrange [0:" << T << "]\n" << clock_tics(s, T, step_px) << "set grid xtics\n";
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
  body << "set yrange [-0.5:" << qmax + 2 << "]\nset ylabel 'charge'\nset xlabel "
       << gnuplot_quote("clock time (start " + scenario::clock_text(s.time.start_minute) +
                        ", one step = " + std::to_string(s.time.step_minutes) + " min)")
       << "\n";
  body << "set title 'charge of each battery from its omega (dotted); capacity dashed, empty (BC) red' font ',10'\n";
  levels(capacities, "capacity");
  plot_lines(m + 2, robot_names, sim.omega.robot_charge, capacities);
  body << ", \\\n  0 with lines lw 1.5 lc rgb '#d62728' title 'empty'\nunset label\n";
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), w, h, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

}  // namespace recur::report
