#pragma once
// The `disturbances:` section of a scenario file (docs/robustness.md). Called by the
// scenario reader once the rooms, robots and timetable are read; every problem is a located
// diagnostic like the rest of the reader's.
#include <yaml-cpp/yaml.h>

#include <functional>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// Where a node is in the file (the reader's locator, which also places empty values).
using NodeLocator = std::function<SourceRange(const YAML::Node&)>;

/// Reads the section's value `n` (the key at `key`) into s.disturbances, sized to s's rooms
/// and robots; problems go to `diag`.
void read_disturbances(const YAML::Node& key, const YAML::Node& n, Scenario& s,
                       const NodeLocator& at, Diagnostics& diag);

}  // namespace recur::scenario
