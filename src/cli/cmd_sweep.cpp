// `recur sweep SCENARIO [--a-bit L] [--pr L | --cumulative-pr L] [--grid L] [--jobs N]
// [--shard i/n] [--out DIR]`: the paper's parameter study (RQ2). Every point of the grid is
// synthesised and verified as `recur synth` does (the grid method) by a pool of worker
// threads; each finished point is appended to DIR/results.jsonl with one write and an fsync,
// so a rerun skips what is done and a kill loses at most the points being computed. At the
// end, results.csv, summary.md and summary.json are written (docs/sweep.md).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <thread>

#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/scenario_common.h"
#include "cli/sweep_files.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/report/journal.h"
#include "recur/report/sweep.h"
#include "recur/scenario/format_number.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/pipeline.h"

namespace recur::cli {

namespace {

report::SweepSpec spec_from(const CliOptions& o, size_t rooms) {
  report::SweepSpec spec = report::paper_spec();
  if (!o.a_bit_values.empty()) spec.a_bits = report::parse_values("--a-bit", o.a_bit_values);
  if (!o.pr_values.empty() && !o.cumulative_pr_values.empty())
    throw Error::usage("error: give either --pr (per room) or --cumulative-pr, not both");
  if (!o.pr_values.empty()) spec.prs = report::parse_values("--pr", o.pr_values);
  if (!o.cumulative_pr_values.empty()) {
    spec.prs.clear();
    for (double c : report::parse_values("--cumulative-pr", o.cumulative_pr_values)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.12g", c / static_cast<double>(rooms));
      spec.prs.push_back(std::strtod(buf, nullptr));
    }
  }
  if (!o.grid_values.empty()) spec.grids = report::parse_grids("--grid", o.grid_values);
  for (double a : spec.a_bits)
    if (a < 0) throw Error::usage("error: --a-bit: a penalty is not negative");
  for (double pr : spec.prs)
    if (pr < 0 || scenario::pr_sum_exceeds_one(std::vector<double>(rooms, pr)))
      throw Error::usage("error: --pr " + scenario::format_number(pr) + " on " +
                         std::to_string(rooms) + " rooms gives a cumulative probability of " +
                         scenario::format_number(static_cast<double>(rooms) * pr) +
                         "; it must lie in [0, 1] (M, the grid method's model, sets at most "
                         "one flag per step)");
  return spec;
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long long t = std::llround(s);
  if (t < 60) return std::to_string(t) + "s";
  if (t < 3600) return std::to_string(t / 60) + "m" + std::to_string(t % 60) + "s";
  return std::to_string(t / 3600) + "h" + std::to_string(t % 3600 / 60) + "m";
}

std::string rate_text(double points_per_second) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", points_per_second);
  return buf;
}

// The start of the message of a point stopped by a bug; such a point makes the sweep exit 70.
const std::string kInternal = "internal error: ";

report::PointResult run_point(const CliOptions& o, const scenario::Scenario& base,
                              const report::SweepPoint& p) {
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const scenario::Scenario s = report::scenario_at(base, p);
  try {
    logic::EngineOptions eo = engine_options(o, s);
    eo.grid_resolution = p.grid;  // the grid method at the point's resolution
    scenario::SynthResult r = scenario::synthesise(s, eo);
    return report::result_of(s, p, r.summary, wall());
  } catch (const Error& e) {
    const bool limit = e.kind() == ErrorKind::Limit;
    const std::string what = e.what();
    return report::stopped_result(
        s, p, limit ? "limit" : "error",
        e.kind() == ErrorKind::Internal && what.rfind(kInternal, 0) != 0 ? kInternal + what
                                                                         : what,
        wall());
  } catch (const std::bad_alloc&) {
    return report::stopped_result(s, p, "limit", "out of memory", wall());
  } catch (const std::exception& e) {
    // A bug in one point must not take the others down; its record says what happened.
    return report::stopped_result(s, p, "error", kInternal + e.what(), wall());
  }
}

}  // namespace

int run_sweep(const CliOptions& o) {
  const scenario::Scenario base = load_scenario(o.scenario_file);
  const std::string scenario_text = read_file(o.scenario_file);
  const report::SweepSpec spec = spec_from(o, report::swept_rooms(base));
  const report::Shard shard = o.shard.empty() ? report::Shard{} : report::parse_shard(o.shard);
  const std::string dir = o.out_dir.empty()
                              ? std::filesystem::path(o.scenario_file).stem().string() + "-sweep"
                              : o.out_dir;
  make_dir(dir);
  const std::string manifest_path = (std::filesystem::path(dir) / kManifestFile).string();
  if (std::filesystem::exists(manifest_path)) {
    report::Manifest m = report::read_manifest(manifest_path, read_file(manifest_path));
    if (m.scenario_hash != report::text_hash(scenario_text))
      throw Error::usage("error: " + dir + " holds a sweep of another scenario (or of an edited " +
                         o.scenario_file + "); give another --out folder");
  }
  report::Journal journal((std::filesystem::path(dir) / kJournalFile).string());
  write_output(dir, kManifestFile,
               report::manifest_json(base.name, scenario_text, report::swept_rooms(base), spec));
  write_output(dir, kScenarioCopy, scenario_text);

  size_t invalid = 0;
  std::vector<report::PointResult> all = parse_results(journal.existing(), &invalid);
  if ((invalid || journal.dropped_bytes()) && !o.quiet && !o.json)
    std::cerr << "recur: warning: " << dir << "/" << kJournalFile << ": skipped "
              << invalid + (journal.dropped_bytes() ? 1 : 0)
              << " incomplete record(s); those points run again\n";
  std::map<std::string, bool> done;
  for (const auto& r : all) done[report::point_key(r.grid, r.a_bit, r.pr)] = true;
  std::vector<report::SweepPoint> pending;
  size_t in_slice = 0;
  for (const auto& p : report::points(spec)) {
    if (!report::in_shard(p, shard)) continue;
    ++in_slice;
    if (!done.count(report::point_key(p.grid, p.a_bit, p.pr))) pending.push_back(p);
  }
  // The costly resolutions first, so that the pool's last points are short ones.
  std::stable_sort(pending.begin(), pending.end(),
                   [](const auto& a, const auto& b) { return a.grid > b.grid; });
  const size_t resumed = in_slice - pending.size();

  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<size_t>(jobs, std::max<size_t>(1, pending.size())));
  std::optional<Progress> progress(std::in_place, o);
  std::mutex mu;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  size_t finished = 0;
  std::optional<Error> failure;
  const auto t0 = std::chrono::steady_clock::now();
  auto report_progress = [&] {  // under mu
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = el > 0 ? static_cast<double>(finished) / el : 0;
    const size_t left = pending.size() - finished;
    progress->show("sweep: " + std::to_string(resumed + finished) + "/" + std::to_string(in_slice) +
                  " points" + (resumed ? " (" + std::to_string(resumed) + " resumed)" : "") + ", " +
                  (rate > 0 ? rate_text(rate) : std::string("?")) +
                  " points/s, ETA " + (finished ? duration_text(static_cast<double>(left) / rate)
                                                : std::string("?")) +
                  ", " + std::to_string(jobs) + " jobs");
  };
  {
    std::lock_guard<std::mutex> lock(mu);
    report_progress();
  }
  auto worker = [&] {
    for (;;) {
      if (stop) return;
      const size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      report::PointResult r = run_point(o, base, pending[i]);
      std::lock_guard<std::mutex> lock(mu);
      if (stop) return;
      try {
        journal.append(report::to_json_line(r));
      } catch (const Error& e) {
        failure = e;
        stop = true;
        return;
      }
      all.push_back(std::move(r));
      ++finished;
      report_progress();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.reset();  // clears the progress line
  if (failure) throw *failure;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report::SweepSummary sum =
      write_sweep_documents(dir, base.name, report::swept_rooms(base), spec, all);
  if (o.json) {
    std::cout << report::summary_json(sum);
  } else if (!o.quiet) {
    std::cout << report::summary_text(sum);
    std::cout << "ran " << finished << " point(s) in " << duration_text(seconds) << " on " << jobs
              << " job(s)" << (resumed ? ", " + std::to_string(resumed) + " resumed" : "")
              << "; results in " << dir << "/results.csv\n";
  }
  // Every point is in the files; a bug in any of them is still a bug (exit 70), also when
  // the point was found in the journal of an earlier run.
  size_t internal = 0;
  for (const auto& r : sum.results)
    if (r.cls == "error" && r.message.rfind(kInternal, 0) == 0) ++internal;
  if (internal) {
    std::cerr << "recur: internal error: " << internal << " point(s) of the sweep stopped on "
              << "an internal error (their message in " << dir
              << "/results.csv; this is a bug: please report)\n";
    return exit_code(ErrorKind::Internal);
  }
  return 0;
}

}  // namespace recur::cli
