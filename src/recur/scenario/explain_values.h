#pragma once
// `recur synth FILE --explain`: every value the scenario resolves to, and where it came
// from (the file's line, or the format's default and what that default means), so that a
// user sees what recur will plan with before it plans.
#include <string>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The text `--explain` prints for a scenario read from `file` (which must have been read
/// successfully into `s`).
std::string explain_values(const SourceFile& file, const Scenario& s);

}  // namespace recur::scenario
