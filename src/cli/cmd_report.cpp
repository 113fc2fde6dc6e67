// `recur report DIR [--out OUT]`: the HTML page and the pictures for a synth folder (written
// by `recur synth --out DIR`; with its Pareto front when synth computed one), a robustness
// folder (`recur robustness --out DIR`: the schedule with its robustness pictures) or a sweep
// folder (written by `recur sweep` or `sweep-merge`).
// The pictures go to OUT (default DIR/report), made with gnuplot and Graphviz.
#include <filesystem>
#include <system_error>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/scenario_common.h"
#include "cli/sweep_files.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/report/report.h"
#include "recur/report/sweep.h"

namespace recur::cli {

namespace {

// The report's pictures come with their data files (schedule.csv, study.csv, ...), whose
// names a synth or sweep folder may hold with another meaning (synth's schedule.csv is the
// schedule itself): the report never goes into a folder of results, its own or another's.
void refuse_results_folder(const std::string& dir, const std::string& out) {
  std::error_code ec;
  const bool same = std::filesystem::exists(out, ec) && std::filesystem::equivalent(dir, out, ec);
  const auto has = [&](const char* name) {
    return std::filesystem::exists(std::filesystem::path(out) / name, ec);
  };
  if (same || has(kScenarioCopy) || has(kManifestFile) || has(kJournalFile) ||
      has("verdicts.json"))
    throw Error::usage("error: --out " + out + " is " +
                       (same ? std::string("the folder being reported on")
                             : std::string("a folder of recur synth or sweep results")) +
                       "; the report's files would overwrite its files (give another folder; "
                       "the default is " +
                       (std::filesystem::path(dir) / "report").string() + ")");
}

}  // namespace

int run_report(const CliOptions& o) {
  if (o.dirs.size() != 1) throw Error::usage("error: recur report takes one folder");
  const std::string dir = o.dirs.front();
  const auto in = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  if (!std::filesystem::is_directory(dir)) throw Error::input("error: " + dir + ": no such folder");
  if (!std::filesystem::exists(in(kScenarioCopy)))
    throw Error::input("error: " + dir + " has no " + kScenarioCopy +
                       " (recur synth --out and recur sweep write one beside their results)");
  const scenario::Scenario s = load_scenario(in(kScenarioCopy));
  report::ReportInput input;
  input.facts.emplace_back("scenario", s.name);
  input.facts.emplace_back("folder", dir);
  if (std::filesystem::exists(in(kManifestFile))) {
    report::Manifest m = report::read_manifest(in(kManifestFile), read_file(in(kManifestFile)));
    size_t invalid = 0;
    input.sweep = report::summarise(m.scenario, m.rooms, m.spec, read_results(dir, &invalid));
    input.title = "Parameter study of " + s.name;
    size_t done = 0;
    for (const auto& g : input.sweep->grids) done += g.done;
    input.facts.emplace_back("points", std::to_string(done) + " of " +
                                           std::to_string(input.sweep->total) + " done");
    if (auto f = report::featured_point(*input.sweep)) {
      const report::PointResult& r = input.sweep->results[*f];
      report::SweepPoint p{0, r.grid, r.a_bit, r.pr};
      const scenario::Scenario at = report::scenario_at(s, p);
      input.strategy = report::StrategyView{
          at, report::schedule_of(at, r),
          "The " + r.cls + " strategy with the least energy (" + std::to_string(*r.energy) +
              ") of the sweep: " + report::point_key(r.grid, r.a_bit, r.pr) +
              ", cumulative pr " + report::number_text(r.cumulative_pr) + "."};
    }
  } else if (std::filesystem::exists(in("schedule.csv"))) {
    input.title = "Schedule for " + s.name;
    input.strategy = report::StrategyView{s, load_schedule(s, in("schedule.csv")),
                                          "The schedule of " + in("schedule.csv") + "."};
    if (std::filesystem::exists(in("robustness.json"))) {  // recur robustness --out
      input.robustness =
          report::read_robustness(in("robustness.json"), read_file(in("robustness.json")));
      const auto& rooms = input.robustness->result.rooms;
      bool same = rooms.size() == s.rooms.size();
      for (size_t i = 0; same && i < rooms.size(); ++i) same = rooms[i].name == s.rooms[i].name;
      if (!same)
        throw Error::input("error: " + in("robustness.json") + " is about other rooms than " +
                           in(kScenarioCopy) + " (rerun recur robustness --out " + dir + ")");
      input.title = "Robustness of the schedule for " + s.name;
    }
    if (std::filesystem::exists(in("verdicts.json"))) {
      input.pareto = report::read_pareto(in("verdicts.json"), read_file(in("verdicts.json")));
      if (input.pareto && input.pareto->scenario.empty()) input.pareto->scenario = s.name;
    }
  } else {
    throw Error::input("error: " + dir +
                       " holds neither a sweep (sweep.json) nor a schedule (schedule.csv)");
  }
  const std::string out = o.out_dir.empty() ? in("report") : o.out_dir;
  refuse_results_folder(dir, out);
  report::ReportOutput r = report::write_report(input, out);
  if (o.json) {
    nlohmann::json j;
    j["html"] = r.html_path;
    j["files"] = r.files;
    std::cout << j.dump(2) << "\n";
  } else if (!o.quiet) {
    std::cout << "report: " << r.html_path << " (" << r.files.size() << " files)\n";
  }
  return 0;
}

}  // namespace recur::cli
