#pragma once
// Schedules as files and tables: the CSV of docs/scenario-format.md (step,robot,place) read
// with located errors and written back, schedule.json, and the paper's Figure 4c table (a row
// per robot, a column per step, place names).
#include <optional>
#include <string>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// A schedule when the CSV was valid, and the diagnostics either way.
struct ScheduleReadResult {
  std::optional<Schedule> schedule;  ///< nullopt exactly when diagnostics has errors
  Diagnostics diagnostics;
};

/// Reads a schedule CSV for `s`: the header "step,robot,place", then one row per robot per
/// step 0..T in any order. Errors (with line and column): malformed rows and steps, unknown
/// robot or place names (with did-you-mean), a duplicate (step, robot), a missing one. A name
/// cell's leading ' before = + - @ or ' is dropped (csv_text_value), as write_schedule_csv
/// adds it.
ScheduleReadResult read_schedule_csv(const Scenario& s, const SourceFile& file);

/// The CSV, sorted by step then robot (file order), with the header. Names are text cells
/// (recur/base/csv.h): one starting with = + - @ or ' gets a leading ', which the reader
/// removes again.
std::string write_schedule_csv(const Scenario& s, const Schedule& schedule);

/// [{"step": 0, "robot": "B1", "place": "C1"}, ...] in the same order as the CSV.
std::string schedule_json(const Scenario& s, const Schedule& schedule);

/// The paper's Figure 4c as a text table: a header row "t | 0 1 ... T", then one row per robot
/// with its place at every step; columns aligned. `stopped`, the first step with an empty
/// battery (Trace::stopped), freezes the robots: after it every cell shows in brackets the
/// place the robot stays in, "(Hall)", instead of the planned one.
std::string schedule_table(const Scenario& s, const Schedule& schedule,
                           std::optional<uint32_t> stopped = std::nullopt);

/// The same as a markdown table, for report.md.
std::string schedule_markdown(const Scenario& s, const Schedule& schedule,
                              std::optional<uint32_t> stopped = std::nullopt);

/// A JSON string literal (quotes and escapes).
std::string json_string(const std::string& text);

}  // namespace recur::scenario
