#pragma once
// `recur report DIR`: a self-contained HTML page (every image inline as a data URI, no
// network) and the pictures as SVG and PNG files with their CSV data, for a synth folder (one
// schedule, and the Pareto front when synth computed one) or a sweep folder (the study's
// figure and the featured point's schedule).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "recur/report/check_results.h"
#include "recur/report/infeasible.h"
#include "recur/report/robustness_view.h"
#include "recur/report/sweep.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/scenario.h"

namespace recur::report {

/// One schedule to draw: the scenario it was made for and a sentence saying which it is.
struct StrategyView {
  scenario::Scenario scenario;
  scenario::Schedule schedule;
  std::string label;
};

/// The energy / worst-contamination front of a synth folder (`recur synth --objective pareto`
/// or max-contamination), and which of its points is the folder's schedule.
struct ParetoView {
  std::string scenario;                     ///< the scenario's name, for the caption
  std::vector<scenario::ParetoRow> points;  ///< by decreasing worst contamination
  bool complete = true;                     ///< every solve of the front was complete
  std::optional<size_t> chosen;             ///< the point whose schedule the folder holds
};

/// The front in the verdicts.json that `recur synth --out` writes (its "exact"."pareto"), the
/// chosen point being the one with the schedule's energy and worst contamination; nullopt when
/// the document holds no front or an empty one. `path` names the file in errors. Throws
/// Error{Input} when the text is not such a document.
std::optional<ParetoView> read_pareto(const std::string& path, const std::string& text);

struct ReportInput {
  std::string title;
  std::optional<SweepSummary> sweep;
  std::optional<ParetoView> pareto;
  std::optional<StrategyView> strategy;
  std::optional<CheckView> check;  ///< a `recur check --out` folder: its results and curves
  /// A synth folder without a schedule: what blocks (drawn on `scenario`'s building).
  std::optional<InfeasibleView> infeasible;
  std::optional<scenario::Scenario> scenario;
  std::optional<RobustnessView> robustness;  ///< a `recur robustness --out` folder
  std::vector<std::pair<std::string, std::string>> facts;  ///< name/value rows for the page
};

struct ReportOutput {
  std::string html_path;
  std::vector<std::string> files;  ///< every file written, index.html last
};

/// Writes the pictures (the study, the Pareto front, the strategy, the period, a check's
/// results and Pareto curves: those whose input is given), their data, verdicts.csv and index.html
/// into `dir` (created when missing). Throws Error{Unsupported} when gnuplot or Graphviz is
/// missing.
ReportOutput write_report(const ReportInput& in, const std::string& dir);

/// The sweep point to feature in a sweep's report: the least-energy recurrent point (lowest
/// grid resolution first among equals), else the least-energy correct one, else the first
/// with a schedule; nullopt when no result has a schedule.
std::optional<size_t> featured_point(const SweepSummary& s);

}  // namespace recur::report
