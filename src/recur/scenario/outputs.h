#pragma once
// The documents `recur verify` and `recur synth` write: verdicts.json, report.md, the --json
// document of design/scenario-format.md, and the plain-text summary for the terminal. Pure
// functions from results to text.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

/// Everything one run found out about one schedule.
struct RunSummary {
  Schedule schedule;
  SimulationResult simulation;  ///< requirements, energy, verdict, ω
  /// Per-requirement results of the model checker on M^sigma ("FR_B1" -> holds), when run.
  std::optional<std::vector<std::pair<std::string, bool>>> model_checked;
  uint64_t model_states = 0, model_transitions = 0;      ///< M (synth) or M^sigma (verify)
  uint64_t msigma_states = 0, msigma_transitions = 0;
  std::optional<std::pair<double, double>> bounds;       ///< synth: POMDP bounds on M
  uint32_t grid = 0;
  double synthesis_seconds = 0, verification_seconds = 0;
  std::vector<std::string> notes;  ///< sentences for the report (e.g. why M^sigma was skipped)
};

/// The --json document: verdict, energy, requirements, schedule, omega, model, time_s.
std::string summary_json(const Scenario& s, const RunSummary& r);

/// verdicts.json: the verdict and one entry per requirement and subject.
std::string verdicts_json(const Scenario& s, const RunSummary& r);

/// report.md: the scenario, the schedule as the paper's Figure 4c, the verdicts, the numbers.
std::string report_markdown(const Scenario& s, const RunSummary& r);

/// A few lines for the terminal: the schedule table, each failing requirement with subject and
/// first step, the energy and the verdict.
std::string summary_text(const Scenario& s, const RunSummary& r);

/// The explanation of every default, one per line, for `recur synth --explain`.
std::string defaults_text();

}  // namespace recur::scenario
