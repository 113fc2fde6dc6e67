// `recur sweep-merge DIR... --out DIR`: joins the folders of `recur sweep --shard i/n` runs into
// one result identical to a single-machine run (the same files; only the times differ). Every
// folder must hold a sweep of the same scenario with the same grid.
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "cli/scenario_common.h"
#include "cli/sweep_files.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/report/journal.h"
#include "recur/report/sweep.h"

namespace recur::cli {

int run_sweep_merge(const CliOptions& o) {
  if (o.out_dir.empty()) throw Error::usage("error: recur sweep-merge needs --out DIR");
  std::string manifest_text, scenario_text;
  report::Manifest first;
  std::vector<report::PointResult> all;
  std::map<std::string, std::string> seen;  // key -> folder
  size_t invalid = 0, duplicates = 0;
  for (const auto& dir : o.dirs) {
    const std::string mpath = (std::filesystem::path(dir) / kManifestFile).string();
    if (!std::filesystem::exists(mpath))
      throw Error::input("error: " + dir + " is not a sweep folder (it has no " + kManifestFile +
                         ")");
    const std::string text = read_file(mpath);
    report::Manifest m = report::read_manifest(mpath, text);
    if (manifest_text.empty()) {
      manifest_text = text;
      first = m;
      scenario_text = read_file((std::filesystem::path(dir) / kScenarioCopy).string());
    } else if (m.scenario_hash != first.scenario_hash || m.spec.a_bits != first.spec.a_bits ||
               m.spec.prs != first.spec.prs || m.spec.grids != first.spec.grids) {
      throw Error::input("error: " + dir + " holds another sweep than " + o.dirs.front() +
                         " (scenario or grid differ)");
    }
    for (auto& r : read_results(dir, &invalid)) {
      const std::string key = report::point_key(r.grid, r.a_bit, r.pr);
      if (!seen.emplace(key, dir).second) {
        ++duplicates;
        continue;
      }
      all.push_back(std::move(r));
    }
  }
  // The output folder may be new, or hold this same sweep (a previous merge, or one of the
  // slices): its own records are kept. Another sweep's folder, a synth folder, or a folder a
  // running sweep is writing to (its journal is locked) are refused.
  make_dir(o.out_dir);
  const auto out_path = [&](const char* name) {
    return (std::filesystem::path(o.out_dir) / name).string();
  };
  if (std::filesystem::exists(out_path(kManifestFile))) {
    report::Manifest m =
        report::read_manifest(out_path(kManifestFile), read_file(out_path(kManifestFile)));
    if (m.scenario_hash != first.scenario_hash || m.spec.a_bits != first.spec.a_bits ||
        m.spec.prs != first.spec.prs || m.spec.grids != first.spec.grids)
      throw Error::usage("error: --out " + o.out_dir + " holds another sweep than " +
                         o.dirs.front() +
                         " (scenario or grid differ); merge into a new folder");
  } else if (std::filesystem::exists(out_path(kScenarioCopy)) ||
             std::filesystem::exists(out_path(kJournalFile))) {
    throw Error::usage("error: --out " + o.out_dir +
                       " holds results that are not a sweep of this scenario (" +
                       (std::filesystem::exists(out_path(kScenarioCopy)) ? kScenarioCopy
                                                                        : kJournalFile) +
                       " without " + kManifestFile + "); merge into a new folder");
  }
  // Held until the documents are written: a sweep cannot start in the folder meanwhile.
  report::Journal journal(out_path(kJournalFile));
  {
    size_t own_invalid = 0;
    for (auto& r : parse_results(journal.existing(), &own_invalid)) {
      const std::string key = report::point_key(r.grid, r.a_bit, r.pr);
      if (!seen.emplace(key, o.out_dir).second) continue;  // also read as an input folder
      all.push_back(std::move(r));
    }
    invalid += own_invalid;
  }
  write_output(o.out_dir, kManifestFile, manifest_text);
  write_output(o.out_dir, kScenarioCopy, scenario_text);
  report::SweepSummary sum =
      write_sweep_documents(o.out_dir, first.scenario, first.rooms, first.spec, all);
  size_t done = 0;
  for (const auto& g : sum.grids) done += g.done;
  if (!o.quiet && !o.json) {
    if (invalid) std::cerr << "recur: warning: skipped " << invalid << " incomplete record(s)\n";
    if (duplicates)
      std::cerr << "recur: warning: " << duplicates
                << " point(s) appear in more than one folder; the first folder's result is kept\n";
    if (done < sum.total)
      std::cerr << "recur: warning: " << sum.total - done << " of " << sum.total
                << " points are missing (a shard not run or not finished)\n";
  }
  if (o.json)
    std::cout << report::summary_json(sum);
  else if (!o.quiet)
    std::cout << report::summary_text(sum) << "merged " << o.dirs.size() << " folder(s) into "
              << o.out_dir << "\n";
  return 0;
}

}  // namespace recur::cli
