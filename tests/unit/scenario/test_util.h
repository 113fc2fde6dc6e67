#pragma once
// Helpers for the scenario tests: read a bundled example or inline YAML.
#include <string>

#include "recur/scenario/scenario.h"

namespace recur::scenario::test {

/// Reads examples/<name>.yaml; fails the test (throws) when it does not read cleanly.
Scenario example(const std::string& name);

/// Reads inline YAML; throws with the rendered diagnostics when it does not read cleanly.
Scenario from_text(const std::string& yaml);

/// The rendered diagnostics of inline YAML that must fail ("" when it read cleanly).
std::string errors_of(const std::string& yaml);

/// Contents of a file, "" when missing.
std::string slurp(const std::string& path);

}  // namespace recur::scenario::test
