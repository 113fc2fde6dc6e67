#pragma once
// The result of `recur robustness --out DIR` as the report reads it back from its
// robustness.json (docs/robustness.md, "On the report page").
#include <string>

#include "recur/scenario/robustness.h"

namespace recur::report {

/// A robustness result as the report draws it.
struct RobustnessView {
  std::string scenario;  ///< the scenario's name
  scenario::RobustnessResult result;
};

/// The robustness.json that `recur robustness --out` writes. `path` names the file in errors.
/// Throws Error{Input} when the text is not such a document.
RobustnessView read_robustness(const std::string& path, const std::string& text);

}  // namespace recur::report
