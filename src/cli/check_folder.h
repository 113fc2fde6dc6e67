#pragma once
// `recur check --out DIR`: the folder of a check's results, which `recur report DIR` reads.
// DIR/results.json is the document `--json` prints, with "command": "check" and the input
// files' names; each Pareto curve's points also go to DIR/pareto-K.csv (K: the result's
// position in "results", from 1), one row per vertex, its columns named by the objectives.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace recur::cli {

inline const char* kCheckResultsFile = "results.json";

/// Writes the folder (created when missing), each file to a temporary file renamed into place;
/// returns the paths written. Throws Error{Input} when the folder cannot be created.
std::vector<std::string> write_check_folder(const std::string& dir, const nlohmann::json& doc);

/// True when DIR holds a results.json written by `recur check --out`.
bool is_check_folder(const std::string& dir);

}  // namespace recur::cli
