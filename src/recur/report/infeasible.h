#pragma once
// A synth folder without a schedule (`recur synth` found that none exists, or a budget ran
// out first): what its verdicts.json says blocks every schedule, for `recur report`. The page
// shows the method's reason, its blocking list and the single changes that admit a
// schedule, and the building with the places of the blocking list drawn red.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::report {

struct InfeasibleView {
  std::string status;                 ///< "infeasible" or "unknown"
  std::string method;                 ///< "exact", "large-scale"
  std::string reason;                 ///< the method's reason, in its words
  std::string omega_settings;         ///< "B1 = 6, rooms auto"
  std::vector<std::string> blocking;  ///< "R2: CT before the first visit needs a robot in ..."
  std::vector<std::string> changes;   ///< "raise R2's threshold to 13", each re-solved
};

/// The view of a verdicts.json whose verdict is "infeasible" or "unknown"; nullopt when it
/// has a schedule. `path` names the file in errors. Throws Error{Input} when the text is not
/// such a document.
std::optional<InfeasibleView> read_infeasible(const std::string& path, const std::string& text);

/// The scenario's places that the blocking list names (the text before an entry's ": ").
std::set<std::string> blocking_places(const scenario::Scenario& s, const InfeasibleView& v);

/// The page's section: a sentence, the blocking list and the changes, as HTML.
std::string infeasible_html(const InfeasibleView& v);

}  // namespace recur::report
