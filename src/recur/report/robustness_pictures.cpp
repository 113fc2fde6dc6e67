// The robustness pictures: the result read back from robustness.json, the bar chart of
// violation probabilities per room and the fan chart of contamination (gnuplot, as the
// report's other pictures: datablocks in the script, drawn once per terminal).
#include "recur/report/robustness_pictures.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/base/error.h"
#include "recur/report/tools.h"
#include "recur/scenario/format_number.h"

namespace recur::report {

namespace {

std::string path_in(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

scenario::Estimate estimate_of(const nlohmann::json& j) {
  return {j.at("value").get<double>(), j.at("lower").get<double>(), j.at("upper").get<double>()};
}

// The room requirements drawn as bars, with their colours.
constexpr const char* kRoomRequirements[] = {"CT", "UT", "omegaC"};
constexpr const char* kRequirementColour[] = {"#d62728", "#ff7f0e", "#9467bd"};

const scenario::RequirementRisk* find_risk(const scenario::RobustnessResult& r,
                                           const std::string& id, const std::string& subject) {
  for (const auto& q : r.requirements)
    if (q.id == id && q.subject == subject) return &q;
  return nullptr;
}

bool exact(const RobustnessView& v) { return v.result.method == "exact"; }

std::string method_text(const RobustnessView& v) {
  const scenario::RobustnessResult& r = v.result;
  if (r.method == "exact") return "exact (the induced Markov chain; bounds from rounding only)";
  return "Monte Carlo, " + std::to_string(r.samples) + " runs (seed " + std::to_string(r.seed) +
         "), 99 % intervals";
}

std::string probability_text(const scenario::Estimate& e, bool is_exact) {
  char buf[96];
  if (is_exact)
    std::snprintf(buf, sizeof buf, "%.6f", e.value);
  else
    std::snprintf(buf, sizeof buf, "%.4f [%.4f, %.4f]", e.value, e.lower, e.upper);
  return buf;
}

// The rooms of the fan chart, most likely to reach their threshold first.
std::vector<size_t> fan_rooms(const scenario::RobustnessResult& r) {
  std::vector<size_t> order(r.rooms.size());
  std::iota(order.begin(), order.end(), size_t{0});
  auto p_ct = [&](size_t i) {
    const auto* q = find_risk(r, "CT", r.rooms[i].name);
    return q ? q->first_period.value : 0.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (p_ct(a) != p_ct(b)) return p_ct(a) > p_ct(b);
    return r.rooms[a].expected_worst_first.value > r.rooms[b].expected_worst_first.value;
  });
  if (order.size() > kFanRooms) order.resize(kFanRooms);
  return order;
}

}  // namespace

RobustnessView read_robustness(const std::string& path, const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw Error::input(path + ": error: not a JSON document (robustness.json of recur robustness)");
  try {
    RobustnessView v;
    scenario::RobustnessResult& r = v.result;
    v.scenario = j.at("scenario").get<std::string>();
    r.method = j.at("method").get<std::string>();
    if (r.method != "exact" && r.method != "monte-carlo")
      throw Error::input(path + ": error: unknown method \"" + r.method + "\"");
    r.why = j.value("why", std::string());
    r.periods = j.at("periods").get<uint32_t>();
    r.disturbed = j.at("disturbed").get<bool>();
    if (r.method == "monte-carlo") {
      r.samples = j.at("samples").get<uint64_t>();
      r.seed = j.at("seed").get<uint64_t>();
    }
    for (const auto& q : j.at("requirements"))
      r.requirements.push_back({q.at("id").get<std::string>(), q.at("subject").get<std::string>(),
                                estimate_of(q.at("first_period")),
                                estimate_of(q.at("all_periods"))});
    size_t steps = 0;
    for (const auto& q : j.at("rooms")) {
      scenario::RoomRisk room;
      room.name = q.at("room").get<std::string>();
      room.threshold = q.at("threshold").get<int64_t>();
      room.nominal_worst = q.at("nominal_worst").get<int64_t>();
      room.slack_steps = q.at("slack_steps").get<int64_t>();
      room.expected_worst_first = estimate_of(q.at("expected_worst_first_period"));
      room.expected_worst_all = estimate_of(q.at("expected_worst_all_periods"));
      room.expected_slack_first = estimate_of(q.at("expected_slack_first_period"));
      room.expected_slack_all = estimate_of(q.at("expected_slack_all_periods"));
      room.least_slack_first = q.at("least_slack_first_period").get<int64_t>();
      room.least_slack_all = q.at("least_slack_all_periods").get<int64_t>();
      for (const auto& row : q.at("fan")) {
        std::array<double, 6> f{};
        if (row.size() != f.size())
          throw Error::input(path + ": error: room " + room.name +
                             ": a fan row has 6 numbers (5, 25, 50, 75, 95 % and the mean)");
        for (size_t c = 0; c < f.size(); ++c) f[c] = row.at(c).get<double>();
        room.fan.push_back(f);
      }
      if (room.fan.empty() || (steps != 0 && room.fan.size() != steps))
        throw Error::input(path + ": error: room " + room.name +
                           ": the fan needs one row per step 0..T, as the other rooms'");
      steps = room.fan.size();
      r.rooms.push_back(std::move(room));
    }
    for (const auto& q : j.at("robots"))
      r.robots.push_back({q.at("robot").get<std::string>(), q.at("capacity").get<int64_t>(),
                          q.at("nominal_least_charge").get<int64_t>(),
                          q.at("slack_steps").get<int64_t>()});
    if (r.rooms.empty()) throw Error::input(path + ": error: the result has no room");
    return v;
  } catch (const nlohmann::json::exception& e) {
    throw Error::input(path + ": error: malformed robustness result: " + e.what());
  }
}

Picture violation_chart(const RobustnessView& v, const std::string& dir) {
  Picture pic{"robustness-violation",
              "",
              path_in(dir, "robustness-violation.svg"),
              path_in(dir, "robustness-violation.png"),
              path_in(dir, "robustness-violation.csv"),
              path_in(dir, "robustness-violation.gp")};
  const scenario::RobustnessResult& r = v.result;
  pic.title = "Violation probability per room within one period (" + v.scenario + "; " +
              method_text(v) + ")";
  std::string csv = "room,requirement,method,p_first_period,lower,upper\n";
  std::ostringstream data, body;
  const size_t m = r.rooms.size(), kinds = std::size(kRoomRequirements);
  const double width = 0.8 / static_cast<double>(kinds);
  double ymax = 0;
  bool any_interval = false;
  for (size_t k = 0; k < kinds; ++k) {
    data << "$BARS" << k << " << EOD\n";
    for (size_t i = 0; i < m; ++i) {
      const auto* q = find_risk(r, kRoomRequirements[k], r.rooms[i].name);
      const scenario::Estimate e = q ? q->first_period : scenario::Estimate{};
      const double x = static_cast<double>(i) + (static_cast<double>(k) - 1) * width;
      data << x << " " << scenario::format_number(e.value) << " "
           << scenario::format_number(e.lower) << " " << scenario::format_number(e.upper) << " "
           << width * 0.9 << "\n";
      csv += csv_text(r.rooms[i].name) + "," + kRoomRequirements[k] + "," + r.method + "," +
             scenario::format_number(e.value) + "," + scenario::format_number(e.lower) + "," +
             scenario::format_number(e.upper) + "\n";
      ymax = std::max(ymax, exact(v) ? e.value : e.upper);
      any_interval = any_interval || e.upper > e.lower;
    }
    data << "EOD\n";
  }
  write_file_atomic(pic.csv, csv);
  body << "set title " << gnuplot_quote(pic.title) << " font ',10'\n";
  body << "set xrange [-0.6:" << static_cast<double>(m) - 0.4 << "]\n";
  body << "set yrange [0:" << std::max(0.01, ymax * 1.15) << "]\n";
  body << "set xtics (";
  for (size_t i = 0; i < m; ++i)
    body << (i ? ", " : "") << gnuplot_quote(r.rooms[i].name) << " " << i;
  body << ")" << (m > 12 ? " rotate by 90 right" : "") << "\n";
  body << "set ylabel 'probability of a violation within one period'\nset xlabel 'room'\n";
  body << "set grid ytics\nset key outside bottom center horizontal font ',9' samplen 1\n";
  body << "set style fill solid 0.85 noborder\nset boxwidth 0.9 absolute\n";
  body << "plot ";
  const char* names[] = {"CT: threshold reached", "UT: robot in the room while in use",
                         "omegaC: above omega at the period's end"};
  for (size_t k = 0; k < kinds; ++k)
    body << (k ? ", \\\n  " : "") << "$BARS" << k << " using 1:2:5 with boxes lc rgb '"
         << kRequirementColour[k] << "' title " << gnuplot_quote(names[k]);
  // Monte Carlo: the 99 % interval of each estimate (the exact bounds are too close to draw).
  if (!exact(v) && any_interval)
    for (size_t k = 0; k < kinds; ++k)
      body << ", \\\n  $BARS" << k << " using 1:2:3:4 with yerrorbars pt 7 ps 0 lw 1.2 lc rgb "
           << "'#222222' " << (k ? "notitle" : "title '99 % interval'");
  body << "\n";
  const int w = std::max(1000, static_cast<int>(m) * 60 + 200);
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), w, 500, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

Picture fan_chart(const RobustnessView& v, const std::string& dir) {
  Picture pic{"robustness-fan",
              "",
              path_in(dir, "robustness-fan.svg"),
              path_in(dir, "robustness-fan.png"),
              path_in(dir, "robustness-fan.csv"),
              path_in(dir, "robustness-fan.gp")};
  const scenario::RobustnessResult& r = v.result;
  const std::vector<size_t> rooms = fan_rooms(r);
  pic.title =
      "Contamination over period 1 under the disturbances (" + v.scenario + "; " + method_text(v) +
      (r.rooms.size() > rooms.size()
           ? "; the " + std::to_string(rooms.size()) + " rooms most likely to reach their threshold"
           : "") +
      ")";
  std::string csv = "room,step,q05,q25,q50,q75,q95,mean,threshold\n";
  std::ostringstream data, body;
  for (size_t n = 0; n < rooms.size(); ++n) {
    const scenario::RoomRisk& q = r.rooms[rooms[n]];
    data << "$FAN" << n << " << EOD\n";
    for (size_t t = 0; t < q.fan.size(); ++t) {
      data << t;
      csv += csv_text(q.name) + "," + std::to_string(t);
      for (double x : q.fan[t]) {
        data << " " << scenario::format_number(x);
        csv += "," + scenario::format_number(x);
      }
      data << "\n";
      csv += "," + std::to_string(q.threshold) + "\n";
    }
    data << "EOD\n";
  }
  write_file_atomic(pic.csv, csv);
  const size_t cols = rooms.size() > 1 ? 2 : 1, rows = (rooms.size() + cols - 1) / cols;
  const size_t T = r.rooms.front().fan.size() - 1;
  body << "set multiplot layout " << rows << "," << cols << " title " << gnuplot_quote(pic.title)
       << " font ',10'\n";
  body << "set xrange [0:" << T << "]\nset grid\nset xlabel 'step t'\n"
       << "set ylabel 'contamination'\nset key inside left top font ',8' samplen 1\n";
  for (size_t n = 0; n < rooms.size(); ++n) {
    const scenario::RoomRisk& q = r.rooms[rooms[n]];
    const auto* ct = find_risk(r, "CT", q.name);
    body << "set title "
         << gnuplot_quote(q.name + ": P(threshold reached in period 1) = " +
                          probability_text(ct ? ct->first_period : scenario::Estimate{}, exact(v)))
         << " font ',9'\n";
    body << "set yrange [0:" << static_cast<double>(q.threshold) * 1.25 + 1 << "]\n";
    const std::string d = "$FAN" + std::to_string(n);
    body << "plot " << d << " using 1:2:6 with filledcurves lc rgb '#c6dbef' title '5-95 %', \\\n  "
         << d << " using 1:3:5 with filledcurves lc rgb '#6baed6' title '25-75 %', \\\n  " << d
         << " using 1:4 with lines lw 2 lc rgb '#08306b' title 'median', \\\n  " << d
         << " using 1:7 with lines lw 1.5 dt 2 lc rgb '#000000' title 'mean', \\\n  " << q.threshold
         << " with lines lw 1.5 dt 4 lc rgb '#d62728' title "
         << gnuplot_quote("threshold " + std::to_string(q.threshold)) << "\n";
  }
  const int w = cols == 1 ? 760 : 1240;
  const int h = static_cast<int>(rows) * 330 + 50;
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), w, h, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

std::string robustness_table_html(const RobustnessView& v) {
  const scenario::RobustnessResult& r = v.result;
  const bool x = exact(v);
  std::ostringstream o;
  o << "<p>Method: " << html_escape(method_text(v));
  if (!r.why.empty()) o << " (" << html_escape(r.why) << ")";
  o << ". " << (r.disturbed ? "Under the scenario's disturbances" : "No disturbances")
    << "; probabilities within one period"
    << (r.periods > 1
            ? " (the analysis ran " + std::to_string(r.periods) + " periods: robustness.json)"
            : "")
    << ". Slack: steps before the threshold at the tightest point (-1: reached).</p>\n";
  for (const char* id : {"safety", "any"})
    if (const auto* q = find_risk(r, id, "all"))
      o << "<p>P("
        << (std::string(id) == "safety" ? "some MOVE, BC, CT or UT violation" : "some violation")
        << ") = " << html_escape(probability_text(q->first_period, x)) << "</p>\n";
  o << "<table class=\"robustness\"><thead><tr><th>room</th><th>threshold</th><th>P(CT)</th>"
       "<th>P(UT)</th><th>P(omegaC)</th><th>nominal worst</th><th>expected worst</th>"
       "<th>nominal slack</th><th>expected slack</th><th>least slack"
    << (x ? "" : " seen") << "</th></tr></thead><tbody>\n";
  auto cell = [&](const std::string& id, const std::string& room) {
    const auto* q = find_risk(r, id, room);
    return q ? html_escape(probability_text(q->first_period, x)) : std::string("&ndash;");
  };
  auto mean = [&](const scenario::Estimate& e) {
    char buf[96];
    if (x)
      std::snprintf(buf, sizeof buf, "%.3f", e.value);
    else
      std::snprintf(buf, sizeof buf, "%.3f [%.3f, %.3f]", e.value, e.lower, e.upper);
    return std::string(buf);
  };
  for (const scenario::RoomRisk& q : r.rooms)
    o << "<tr><td>" << html_escape(q.name) << "</td><td>" << q.threshold << "</td><td>"
      << cell("CT", q.name) << "</td><td>" << cell("UT", q.name) << "</td><td>"
      << cell("omegaC", q.name) << "</td><td>" << q.nominal_worst << "</td><td>"
      << mean(q.expected_worst_first) << "</td><td>" << q.slack_steps << "</td><td>"
      << mean(q.expected_slack_first) << "</td><td>" << q.least_slack_first << "</td></tr>\n";
  o << "</tbody></table>\n";
  return o.str();
}

}  // namespace recur::report
