#pragma once
// What `sweep`, `sweep-merge` and `report` share about a sweep folder: its files' names, its
// manifest, its results, and the final documents (results.csv, summary.md, summary.json and
// results.jsonl in point order).
#include <string>
#include <vector>

#include "recur/report/sweep.h"

namespace recur::cli {

inline const char* kManifestFile = "sweep.json";
inline const char* kJournalFile = "results.jsonl";
inline const char* kScenarioCopy = "scenario.yaml";

/// The results of the lines of a journal; counts the lines that are not records.
std::vector<report::PointResult> parse_results(const std::vector<std::string>& lines,
                                               size_t* invalid);

/// The records of DIR/results.jsonl read without locking (a torn last line is skipped).
std::vector<report::PointResult> read_results(const std::string& dir, size_t* invalid);

/// Writes results.csv, summary.md, summary.json and results.jsonl (the points of the spec in
/// point order, then any other records in the order given) into `dir`.
report::SweepSummary write_sweep_documents(const std::string& dir, const std::string& name,
                                           size_t rooms, const report::SweepSpec& spec,
                                           const std::vector<report::PointResult>& all);

}  // namespace recur::cli
