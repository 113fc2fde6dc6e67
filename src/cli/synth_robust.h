#pragma once
// `recur synth --objective robust [--max-extra-energy 10%|N]` (docs/robustness.md, "Robust
// synthesis: --objective robust"): the largest margin K whose least-energy schedule costs at
// most the allowed extra energy over the margin-0 optimum, trying K = 0, 1, 2, ... in turn.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "recur/logic/engine_options.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/robustness.h"

namespace recur::cli {

/// The allowed extra energy: a percentage of the base energy (amount / scale per cent,
/// "12.5%" = 125 / 10) or an absolute amount of energy ("12").
struct ExtraEnergy {
  bool relative = true;
  int64_t amount = 10;  ///< absolute: energy units; relative: the percentage's digits
  int64_t scale = 1;    ///< relative: 10^decimals of the percentage
  std::string text = "10%";
  /// The largest energy within the allowance over `base`: base + floor(base * pct / 100)
  /// (relative) or base + amount.
  int64_t budget(int64_t base) const;
};

/// Parses --max-extra-energy ("" = 10%); throws Error{Usage} on anything else than a
/// non-negative integer or decimal percentage.
ExtraEnergy parse_extra_energy(const std::string& text);

/// One margin tried.
struct RobustTry {
  int margin = 0;
  std::string status;  ///< optimal, feasible, infeasible or unknown (the exact report's)
  std::string reason;  ///< the search's reason, or why the margin cannot be kept at all
  std::optional<int64_t> energy;
  int64_t lower_bound = 0;
  bool within = false;  ///< a schedule of at most the budget's energy, verified recurrent
  /// Under the scenario's disturbances (when it has any): safety and any violation within
  /// one period, with the method that gave them.
  std::optional<scenario::Estimate> safety, any;
  std::string risk_method;
};

struct RobustSearch {
  scenario::SynthResult chosen;  ///< the schedule of the largest margin within the budget
  int margin = 0;                ///< that margin
  /// Established: the next margin has no schedule, or its least energy exceeds the budget.
  /// False when a search budget (or an incomplete search) left the next margin undecided.
  bool maximal = false;
  std::string stop;  ///< why the search stopped at the next margin
  int64_t base_energy = 0, budget = 0;
  bool base_optimal = false;  ///< the margin-0 energy is the proven optimum
  ExtraEnergy extra;
  std::vector<RobustTry> tried;
};

/// Runs the search: margin 0 (the base), then 1, 2, ... while each is within the budget.
/// Without a margin-0 schedule, `chosen` is that run (no schedule) and `tried` has one row.
RobustSearch robust_search(const scenario::Scenario& s, const CliOptions& o,
                           const logic::EngineOptions& eo, const std::string& method);

/// The search as sentences for the text output and report.md (the table of margins tried).
std::vector<std::string> robust_notes(const RobustSearch& r);
/// The search as a JSON object (the "robust" member of --json).
std::string robust_json(const RobustSearch& r);

}  // namespace recur::cli
