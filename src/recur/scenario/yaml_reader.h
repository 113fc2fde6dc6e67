#pragma once
// Reads a scenario file (docs/scenario-format.md, format 1) into plain domain types. Every
// problem is a located diagnostic (`file:line:col: error: ...`); the reader never throws on
// bad input and never prints.
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// A scenario when the file was valid, and the diagnostics either way.
struct ReadResult {
  std::optional<Scenario> scenario;  ///< nullopt exactly when diagnostics has errors
  Diagnostics diagnostics;
};

/// Parses and checks a scenario: YAML syntax, keys (unknown keys with did-you-mean), types,
/// names (unknown, duplicate), the building (doors, reachability from chargers), robots
/// (one charger each), numbers (positive capacities and rates, thresholds >= 1, pr in [0,1]
/// summing to at most 1), the timetable (inside the period, no overlaps) and T >= 2.
ReadResult read_scenario(const SourceFile& file);

/// The rule for defined names (the scenario's, chargers', rooms', robots'): "" when `name` is
/// one, else what it must not be ("must not contain a double quote"). Names end up in PRISM
/// comments and property names, in CSV files and in reports, so line breaks and other
/// control characters, commas, double quotes and surrounding spaces are refused.
std::string name_problem(const std::string& name);

/// The scenario's name when its file has none: the file's stem (`path` without folder and
/// extension) with every character name_problem() refuses replaced by '_' and surrounding
/// spaces removed, "scenario" when nothing is left. The result always passes name_problem().
std::string default_name(const std::string& path);

/// One default of the scenario format, for `recur synth --explain`.
struct DefaultValue {
  std::string key;      ///< "time.step", "rooms.<room>.pr", ...
  std::string value;    ///< "1h", "rate/threshold", ...
  std::string meaning;  ///< one sentence
};

/// Every field the file may leave out, with the value it then takes.
std::vector<DefaultValue> scenario_defaults();

}  // namespace recur::scenario
