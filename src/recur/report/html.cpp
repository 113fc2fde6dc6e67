#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/base/error.h"
#include "recur/report/pareto_curve.h"
#include "recur/report/pictures.h"
#include "recur/report/report.h"
#include "recur/report/robustness_pictures.h"
#include "recur/report/tools.h"
#include "recur/scenario/simulate.h"

namespace recur::report {

namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string figure_html(const Picture& p) {
  std::ostringstream o;
  o << "<figure id=\"" << p.name << "\">\n<img class=\"picture\" alt=\"" << html_escape(p.title)
    << "\" src=\"data:image/svg+xml;base64," << base64(read_file(p.svg)) << "\">\n<figcaption>"
    << html_escape(p.title) << " &middot; files: <a href=\"" << html_escape(file_name(p.svg))
    << "\">SVG</a>, <a href=\"" << html_escape(file_name(p.png)) << "\">PNG</a>, <a href=\""
    << html_escape(file_name(p.csv)) << "\">data (CSV)</a>, <a href=\""
    << html_escape(file_name(p.source)) << "\">source</a></figcaption>\n</figure>\n";
  return o.str();
}

std::string verdict_table(const scenario::Scenario& s, const scenario::SimulationResult& sim,
                          std::string& csv) {
  csv = "requirement,subject,holds,first_step,detail\n";
  std::ostringstream o;
  o << "<table class=\"verdicts\"><thead><tr><th>requirement</th><th>subject</th><th>holds</th>"
       "<th>first failing step</th><th>detail</th></tr></thead><tbody>\n";
  for (const auto& q : sim.requirements) {
    const std::string step = q.first_step ? std::to_string(*q.first_step) : "";
    csv += csv_text(q.id) + "," + csv_text(q.subject) + "," + (q.holds ? "true" : "false") +
           "," + step + "," + csv_text(q.detail) + "\n";
    o << "<tr class=\"" << (q.holds ? "ok" : "fail") << "\"><td>" << html_escape(q.id)
      << "</td><td>" << html_escape(q.subject) << "</td><td>" << (q.holds ? "yes" : "no")
      << "</td><td>" << step << "</td><td>" << html_escape(q.detail) << "</td></tr>\n";
  }
  // The class is the JSON word (the colour), the text what it means for the facility.
  const std::string text = scenario::verdict_text(sim.verdict);
  const std::string label = scenario::verdict_label(sim.verdict);
  o << "</tbody></table>\n<p>Verdict: <b class=\"" << scenario::verdict_name(sim.verdict) << "\">"
    << html_escape(label) << "</b>" << html_escape(text.substr(label.size())) << ", energy "
    << sim.energy << ".</p>\n";
  (void)s;
  return o.str();
}

std::string sweep_table(const SweepSummary& s) {
  std::ostringstream o;
  o << "<table class=\"summary\"><thead><tr><th>g</th><th>done</th><th>incorrect</th>"
       "<th>correct</th><th>recurrent</th><th>stopped</th><th>least-energy recurrent</th>"
       "<th>energy</th><th>border points</th></tr></thead><tbody>\n";
  for (const auto& g : s.grids) {
    o << "<tr><td>" << g.grid << "</td><td>" << g.done << "/" << g.points << "</td><td>"
      << g.incorrect << "</td><td>" << g.correct << "</td><td>" << g.recurrent << "</td><td>"
      << g.stopped << "</td>";
    if (g.best) {
      const PointResult& b = s.results[*g.best];
      o << "<td>a_bit " << number_text(b.a_bit) << ", pr " << number_text(b.pr)
        << " (cumulative " << number_text(b.cumulative_pr) << ")</td><td>" << *b.energy << "</td>";
    } else {
      o << "<td>none</td><td>&ndash;</td>";
    }
    o << "<td>" << g.border.size() << "</td></tr>\n";
  }
  o << "</tbody></table>\n";
  return o.str();
}

constexpr const char* kStyle =
    "body{font-family:'DejaVu Sans',sans-serif;margin:2em auto;max-width:1200px;color:#222}"
    "h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ddd}"
    "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
    "font-size:0.9em;text-align:left}th{background:#f3f3f3}tr.fail td{background:#fde2e2}"
    "tr.ok td{background:#eef8ee}img.picture{max-width:100%;height:auto;border:1px solid #eee}"
    "figcaption{font-size:0.85em;color:#555}b.recurrent{color:#2ca02c}b.correct{color:#c55a00}"
    "b.incorrect{color:#d62728}p.fail{color:#d62728}";

}  // namespace

std::optional<ParetoView> read_pareto(const std::string& path, const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw Error::input(path + ": error: not a JSON document (verdicts.json of recur synth)");
  try {
    if (!j.contains("exact") || !j.at("exact").is_object() || !j.at("exact").contains("pareto"))
      return std::nullopt;
    const nlohmann::json& x = j.at("exact");
    const nlohmann::json& front = x.at("pareto");
    ParetoView v;
    v.scenario = j.value("scenario", std::string());
    v.complete = front.at("complete").get<bool>();
    for (const auto& q : front.at("points")) {
      scenario::ParetoRow row;
      row.worst_contamination = q.at("worst_contamination").get<int64_t>();
      row.energy = q.at("energy").get<int64_t>();
      row.status = q.at("status").get<std::string>();
      row.verdict = q.at("verdict").get<std::string>();
      if (q.contains("worst_contamination_share") &&
          q.at("worst_contamination_share").is_number()) {
        row.worst_share = q.at("worst_contamination_share").get<double>();
        row.worst_share_room = q.value("worst_contamination_room", std::string());
      }
      v.points.push_back(row);
    }
    if (v.points.empty()) return std::nullopt;
    if (x.at("energy").is_number_integer() && x.at("worst_contamination").is_number_integer()) {
      const int64_t energy = x.at("energy").get<int64_t>();
      const int64_t worst = x.at("worst_contamination").get<int64_t>();
      for (size_t i = 0; i < v.points.size(); ++i)
        if (v.points[i].energy == energy && v.points[i].worst_contamination == worst) v.chosen = i;
    }
    return v;
  } catch (const nlohmann::json::exception& e) {
    throw Error::input(path + ": error: malformed Pareto front: " + e.what());
  }
}

std::optional<size_t> featured_point(const SweepSummary& s) {
  std::optional<size_t> best;
  auto better = [&](size_t i, const std::string& cls) {
    const PointResult& r = s.results[i];
    if (r.cls != cls || !r.energy || r.schedule.empty()) return false;
    return !best || *r.energy < *s.results[*best].energy;
  };
  for (const char* cls : {"recurrent", "correct", "incorrect"}) {
    for (size_t i = 0; i < s.results.size(); ++i)
      if (better(i, cls)) best = i;
    if (best) return best;
  }
  return std::nullopt;
}

ReportOutput write_report(const ReportInput& in, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error::input("error: cannot create the report folder " + dir + ": " + ec.message());
  ReportOutput out;
  std::ostringstream body;
  body << "<h1>" << html_escape(in.title) << "</h1>\n";
  if (!in.facts.empty()) {
    body << "<table class=\"facts\"><tbody>\n";
    for (const auto& [k, v] : in.facts)
      body << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
    body << "</tbody></table>\n";
  }
  auto add = [&](const Picture& p) {
    for (const auto* f : {&p.csv, &p.source, &p.svg, &p.png}) out.files.push_back(*f);
    body << figure_html(p);
  };
  if (in.sweep) {
    body << "<h2>The study</h2>\n" << sweep_table(*in.sweep);
    add(study_figure(*in.sweep, dir));
  }
  if (in.pareto) {
    body << "<h2>The Pareto front</h2>\n<p>Energy against the worst contamination: each point "
            "is the least energy of a recurrent schedule whose rooms never get more contaminated "
            "than its worst contamination"
         << (in.pareto->complete ? "" : " (incomplete: a budget cut a solve)") << ".</p>\n";
    add(pareto_plot(*in.pareto, dir));
  }
  if (in.check) {
    body << "<h2>Results</h2>\n" << check_results_html(*in.check);
    for (const ParetoCurveView& c : in.check->curves) {
      body << "<h2>Pareto curve of result " << c.index
           << "</h2>\n<p>The curve's vertices and "
              "the piecewise-linear front between them: the trade-off between the two "
              "objectives, where no strategy does better in both.</p>\n";
      add(pareto_curve_plot(c, dir));
    }
  }
  if (in.infeasible && in.scenario) {
    body << infeasible_html(*in.infeasible);
    add(building_figure(*in.scenario, {}, dir, blocking_places(*in.scenario, *in.infeasible)));
  }
  if (in.robustness) {
    body << "<h2>Robustness under disturbances</h2>\n" << robustness_table_html(*in.robustness);
    add(violation_chart(*in.robustness, dir));
    add(fan_chart(*in.robustness, dir));
  }
  if (in.strategy) {
    const scenario::Scenario& s = in.strategy->scenario;
    const scenario::SimulationResult sim = scenario::simulate(s, in.strategy->schedule);
    body << "<h2>The strategy</h2>\n<p>" << html_escape(in.strategy->label) << "</p>\n";
    add(building_figure(s, in.strategy->schedule, dir));
    body << "<h2>One period</h2>\n";
    add(schedule_chart(s, sim, dir));
    body << "<h2>Verdicts</h2>\n";
    std::string csv;
    body << verdict_table(s, sim, csv);
    const std::string vpath = (std::filesystem::path(dir) / "verdicts.csv").string();
    write_file_atomic(vpath, csv);
    out.files.push_back(vpath);
    body << "<p>Data: <a href=\"verdicts.csv\">verdicts.csv</a></p>\n";
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<link rel=\"icon\" href=\"data:,\">\n<title>" << html_escape(in.title)
       << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
       << body.str() << "<p><small>Written by recur report.</small></p>\n</body>\n</html>\n";
  out.html_path = (std::filesystem::path(dir) / "index.html").string();
  write_file_atomic(out.html_path, html.str());
  out.files.push_back(out.html_path);
  return out;
}

}  // namespace recur::report
