#include "cli/sweep_files.h"

#include <filesystem>
#include <optional>
#include <utility>
#include <set>
#include <sstream>

#include "cli/scenario_common.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"

namespace recur::cli {

std::vector<report::PointResult> parse_results(const std::vector<std::string>& lines,
                                               size_t* invalid) {
  std::vector<report::PointResult> out;
  for (const auto& line : lines) {
    if (line.empty()) continue;
    if (auto r = report::from_json_line(line))
      out.push_back(*r);
    else if (invalid)
      ++*invalid;
  }
  return out;
}

std::vector<report::PointResult> read_results(const std::string& dir, size_t* invalid) {
  const std::string path = (std::filesystem::path(dir) / kJournalFile).string();
  if (!std::filesystem::exists(path)) return {};
  const std::string text = read_file(path);
  std::vector<std::string> lines;
  std::istringstream in(text.substr(0, text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1));
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return parse_results(lines, invalid);
}

report::SweepSummary write_sweep_documents(const std::string& dir, const std::string& name,
                                           size_t rooms, const report::SweepSpec& spec,
                                           const std::vector<report::PointResult>& all) {
  report::SweepSummary sum = report::summarise(name, rooms, spec, all);
  std::string jsonl = report::results_jsonl(sum);
  std::set<std::string> in_spec;
  for (const auto& r : sum.results) in_spec.insert(report::point_key(r.grid, r.a_bit, r.pr));
  for (const auto& r : all)
    if (in_spec.insert(report::point_key(r.grid, r.a_bit, r.pr)).second)
      jsonl += report::to_json_line(r) + "\n";
  // Smallest first, and every file tried even when one fails: on a nearly full disk the
  // summaries still land, and each file is either its previous or its new version. The
  // journal already holds every point, so its rewrite in point order comes last.
  std::optional<Error> failure;
  const std::pair<const char*, std::string> files[] = {
      {"summary.md", report::summary_markdown(sum)},
      {"summary.json", report::summary_json(sum)},
      {"results.csv", report::results_csv(sum)},
      {kJournalFile, std::move(jsonl)}};
  for (const auto& [file, text] : files) {
    try {
      write_output(dir, file, text);
    } catch (const Error& e) {
      if (!failure) failure = e;
    }
  }
  if (failure) throw *failure;
  return sum;
}

}  // namespace recur::cli
