#pragma once
// The `disturbances:` section of a scenario file (docs/robustness.md). Called by the
// scenario reader once the rooms, robots and timetable are read; every problem is a located
// diagnostic like the rest of the reader's.
#include <yaml-cpp/yaml.h>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"
#include "recur/scenario/yaml_location.h"

namespace recur::scenario {

/// Reads the section's value `n` (the key at `key`) into s.disturbances, sized to s's rooms
/// and robots; problems go to `diag`.
void read_disturbances(const YAML::Node& key, const YAML::Node& n, Scenario& s,
                       const NodeLocator& at, Diagnostics& diag);

}  // namespace recur::scenario
