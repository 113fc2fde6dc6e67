// `recur report DIR [--out OUT]`: the HTML page and the pictures for a synth folder (written
// by `recur synth --out DIR`; with its Pareto front when synth computed one), a robustness
// folder (`recur robustness --out DIR`: the schedule with its robustness pictures), a sweep
// folder (written by `recur sweep` or `sweep-merge`) or a check folder (`recur check --out
// DIR`: the results and the Pareto curves of multi(...) queries).
// The pictures go to OUT (default DIR/report), made with gnuplot and Graphviz.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "cli/check_folder.h"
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
      has("verdicts.json") || has(kCheckResultsFile))
    throw Error::usage("error: --out " + out + " is " +
                       (same ? std::string("the folder being reported on")
                             : std::string("a folder of recur synth, sweep or check results")) +
                       "; the report's files would overwrite its files (give another folder; "
                       "the default is " +
                       (std::filesystem::path(dir) / "report").string() + ")");
}

// Writes the report of `input` into --out (default DIR/report) and says where it is.
int write_and_tell(const CliOptions& o, const std::string& dir, const report::ReportInput& input) {
  const std::string out =
      o.out_dir.empty() ? (std::filesystem::path(dir) / "report").string() : o.out_dir;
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

}  // namespace

int run_report(const CliOptions& o) {
  if (o.dirs.size() != 1) throw Error::usage("error: recur report takes one folder");
  const std::string dir = o.dirs.front();
  const auto in = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  if (!std::filesystem::is_directory(dir)) throw Error::input("error: " + dir + ": no such folder");
  report::ReportInput input;
  if (is_check_folder(dir) && !std::filesystem::exists(in(kScenarioCopy))) {
    const std::string path = in(kCheckResultsFile);
    input.check = report::read_check_results(path, read_file(path));
    input.title = "Model checking results";
    input.facts = input.check->facts;
    input.facts.emplace_back("folder", dir);
    return write_and_tell(o, dir, input);
  }
  if (!std::filesystem::exists(in(kScenarioCopy)))
    throw Error::input("error: " + dir + " has no " + kScenarioCopy +
                       " (recur synth --out and recur sweep write one beside their results) nor " +
                       kCheckResultsFile + " (recur check --out writes it)");
  const scenario::Scenario s = load_scenario(in(kScenarioCopy));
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
  } else if (auto blocked =
                 std::filesystem::exists(in("verdicts.json"))
                     ? report::read_infeasible(in("verdicts.json"), read_file(in("verdicts.json")))
                     : std::nullopt) {
    // synth found that no schedule exists (or none within its budget): draw what blocks.
    input.title = "No schedule for " + s.name;
    input.facts.emplace_back("verdict", blocked->status);
    input.infeasible = std::move(blocked);
    input.scenario = s;
  } else {
    throw Error::input("error: " + dir +
                       " holds neither a sweep (sweep.json), a schedule (schedule.csv) nor an "
                       "infeasible result (verdicts.json)");
  }
  return write_and_tell(o, dir, input);
}

}  // namespace recur::cli
