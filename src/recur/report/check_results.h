#pragma once
// The folder of `recur check --out DIR` as the report sees it: the model, each property's
// result, and the Pareto curves of multi(Pmax=? [..], Pmax=? [..]) queries, read from the
// folder's results.json (the document `recur check --json` prints).
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace recur::report {

/// One Pareto curve: its vertices (x the first objective, y the second) by increasing x.
struct ParetoCurveView {
  std::string property;             ///< the multi(...) query as written
  std::string constants;            ///< "N=3" in a run of --const ranges, else ""
  std::array<std::string, 2> axes;  ///< the two objectives as written, x then y
  std::vector<std::array<double, 2>> points;
  size_t index = 0;  ///< the result's position in results.json, from 1
};

/// One row of the results table.
struct CheckResultRow {
  std::string property, constants, result;  ///< result: the value, or "error: ..."
};

struct CheckView {
  std::vector<std::pair<std::string, std::string>> facts;  ///< model file, type, size
  std::vector<CheckResultRow> results;
  std::vector<ParetoCurveView> curves;
};

/// The view of results.json text; `path` names the file in errors. Throws Error{Input} when
/// the text is not a document of `recur check --out`.
CheckView read_check_results(const std::string& path, const std::string& text);

/// The results as an HTML table (property, constants, result), for the report's page.
std::string check_results_html(const CheckView& v);

}  // namespace recur::report
