#pragma once
// The documents `recur verify` and `recur synth` write: verdicts.json, report.md, the --json
// document of docs/scenario-format.md, and the plain-text summary for the terminal. Pure
// functions from results to text.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

/// One point of the energy / worst-contamination Pareto front (--objective pareto).
struct ParetoRow {
  int64_t worst_contamination = 0;  ///< max over steps and rooms, from the worst state of ω
  int64_t energy = 0;
  std::string status;   ///< "optimal", or "feasible" when a budget cut the solve
  std::string verdict;  ///< the verification's verdict on the point's schedule
  /// The room closest to its threshold on the point's schedule: peak / threshold (-1 when
  /// not known, e.g. read back from an older verdicts.json) and the room's name.
  double worst_share = -1;
  std::string worst_share_room{};
};

/// The file `recur synth --objective pareto --out DIR` writes a front point's schedule to:
/// "pareto-worst-4-energy-120.csv" (schedule.csv's format, for `recur verify --schedule`).
std::string pareto_file_name(const ParetoRow& row);

/// What the exact method (`recur synth --method exact`) established, as plain data.
struct ExactReport {
  /// "optimal" (the search was complete), "infeasible" (the complete search found no
  /// recurrent schedule at these ω values), "feasible" (a budget was hit: the best
  /// schedule found, with a lower bound) or "unknown" (a budget was hit before any schedule).
  std::string status;
  std::string objective = "energy";  ///< "energy", "max-contamination" or "pareto"
  std::string reason;                ///< what the search established or which budget was hit
  std::string omega_settings;        ///< the ω values searched at, "B1 = 6, rooms auto"
  int64_t lower_bound = 0;           ///< on the optimal energy (== energy when optimal)
  std::optional<int64_t> energy;     ///< the schedule's energy, when one was found
  int64_t worst_contamination = -1;  ///< of the schedule, -1 when none
  double worst_share = -1;           ///< its room closest to the threshold: peak / threshold
  std::string worst_share_room{};
  /// --max-contamination as given ("4", "80%"; "" = none): every room at most this.
  std::string max_contamination;
  uint64_t states_expanded = 0, states_kept = 0;
  size_t peak_memory_bytes = 0;
  double time_limit_s = 0;  ///< the search's budget (all solves); 0 = none
  int solves = 1;           ///< exact solves behind the answer
  /// --min-robots: the least number of robots with a recurrent schedule (0 = none found),
  /// the robots of the subset of that size with the least energy found, whether every
  /// smaller subset was decided, and whether that subset is established to be a least-energy
  /// one of its size (false when a budget cut another subset's solve).
  bool min_robots = false;
  int robot_count = 0;
  std::vector<std::string> robots_used;
  bool min_robots_complete = true;
  bool min_robots_cheapest = false;
  /// --objective pareto / max-contamination: the front, by decreasing worst contamination.
  std::vector<ParetoRow> pareto;
  bool pareto_complete = true;
  /// The planning method whose answer this is: "exact", "large-scale" or "milp" (the
  /// time-expanded MILP, under --method auto on small buildings; or, under --method auto, the
  /// one whose schedule was kept).
  std::string method = "exact";
  /// The large-scale method's run, when it ran (rounds of column generation, paths).
  bool large_scale_ran = false;
  int large_scale_rounds = 0, large_scale_columns = 0;
  bool large_scale_converged = false;
  double first_schedule_s = -1;  ///< when the first verified-by-check schedule was found
  double lp_s = 0, pricing_s = 0, mip_s = 0;  ///< where the large-scale method's time went
  int mip_solves = 0;
  /// --method auto on a small building: whether the time-expanded MILP ran, and its time.
  bool milp_ran = false;
  double milp_s = 0;
  /// Infeasible by the bound of the MILP without batteries (plan::battery_budget), which
  /// decides it without its branch and bound being complete.
  bool milp_bound_only = false;
  /// Why no schedule exists, in the building's words (rooms, robots, step windows).
  std::vector<std::string> blocking;
  /// Single changes to the scenario with which a schedule exists (found by re-solving).
  std::vector<std::string> changes;
};

/// Everything one run found out about one schedule.
struct RunSummary {
  Schedule schedule;
  SimulationResult simulation;  ///< requirements, energy, verdict, ω
  /// Per-requirement results of the model checker on M^sigma ("FR_B1" -> holds), when run.
  std::optional<std::vector<std::pair<std::string, bool>>> model_checked;
  uint64_t model_states = 0, model_transitions = 0;  ///< M (synth) or M^sigma (verify)
  uint64_t msigma_states = 0, msigma_transitions = 0;
  std::optional<std::pair<double, double>> bounds;  ///< synth: POMDP bounds on M
  uint32_t grid = 0;
  double synthesis_seconds = 0, verification_seconds = 0;
  std::vector<std::string> notes;    ///< sentences for the report (e.g. why M^sigma was skipped)
  std::string method;                ///< synth: "grid" or "exact"; "" for verify
  std::optional<ExactReport> exact;  ///< synth --method exact
  /// False when the exact method found no schedule (infeasible or unknown): then only
  /// `exact`, `method` and the times are meaningful.
  bool has_schedule() const { return !schedule.place.empty(); }
};

/// The run's verdict word: the simulator's ("incorrect", "correct", "recurrent"), or the
/// exact method's status when it found no schedule ("infeasible", "unknown").
std::string run_verdict(const RunSummary& r);

/// The --json document: verdict, energy, requirements, schedule, omega, model, time_s.
std::string summary_json(const Scenario& s, const RunSummary& r);

/// verdicts.json: the verdict and one entry per requirement and subject.
std::string verdicts_json(const Scenario& s, const RunSummary& r);

/// report.md: the scenario, the schedule as the paper's Figure 4c, the verdicts, the numbers.
std::string report_markdown(const Scenario& s, const RunSummary& r);

/// A few lines for the terminal: the schedule table, each failing requirement with subject and
/// first step, the energy and the verdict.
std::string summary_text(const Scenario& s, const RunSummary& r);

}  // namespace recur::scenario
