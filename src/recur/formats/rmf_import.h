#pragma once
// From an Open-RMF building map to a recur scenario (docs/open-rmf.md): one level's named
// vertices become places (chargers where `is_charger`, rooms otherwise), its lanes doors
// whose travel time comes from their length at the robots' speed (unnamed vertices are
// folded into the travel time: a door joins two places when a path of lanes through unnamed
// vertices joins them, and takes the shortest such path), its spawn points robots. The
// result is the scenario's YAML text and a report of what was mapped and what was dropped.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/formats/rmf_map.h"

namespace recur::formats {

struct ImportOptions {
  std::string level;               ///< "" = the map's first level
  std::optional<int64_t> graph;    ///< only the lanes of this nav graph; nullopt = every lane
  std::optional<uint32_t> robots;  ///< how many robots; nullopt = the map's spawn points
  double speed_mps = 0.5;          ///< the robots' speed on lanes without a lower speed limit
  int64_t step_minutes = 15;       ///< time.step
  std::optional<uint32_t> period;  ///< time.period in steps; nullopt = a day's steps
  std::string name;                ///< the scenario's name
  // The rooms' and robots' values, in steps (docs/scenario-format.md); nullopt = the
  // documented default for the step (import_defaults()).
  std::optional<int64_t> rate, threshold, capacity, charge, discharge;
};

/// The values an import gives rooms and robots when the options leave them out: rate 1,
/// threshold the steps of 12 hours, capacity the steps of 4 hours, charge a quarter of the
/// capacity (a full charge in an hour), discharge 1; period the steps of 24 hours.
ImportOptions import_defaults(ImportOptions o);

struct ImportResult {
  std::string scenario;             ///< YAML text, format 1
  std::vector<std::string> report;  ///< lines for the user: what was mapped and dropped
};

/// Maps one level of `map` (read from `file`) to a scenario. Throws Error{Usage} for options
/// that do not fit the map (an unknown level, more robots than chargers), Error{Input} with
/// a located diagnostic for a map that gives no scenario (no scale, no charger, no robot),
/// Error{Unsupported} for geographic coordinates.
ImportResult import_rmf(const RmfMap& map, const SourceFile& file, const ImportOptions& options);

/// Steps to travel `seconds` with steps of `step_minutes`: ceil(seconds / step), at least 1;
/// a quotient within 1e-9 of a whole number counts as that number.
uint64_t steps_for(double seconds, int64_t step_minutes);

}  // namespace recur::formats
