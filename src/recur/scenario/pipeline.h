#pragma once
// The paper's pipeline on top of the engine (Sections 3.5 to 3.8): synthesise on M with the
// POMDP engine, read the schedule off the strategy (its observable part is deterministic, so
// it is one joint action per step), build M^sigma and check Table 2 on it from the worst state
// of ω, and cross-check every verdict with the plain simulator. The CLI's `synth` and `verify`
// are thin wrappers around these calls.
#include <cstdint>
#include <optional>
#include <string>

#include "recur/logic/engine_options.h"
#include "recur/scenario/exact/contamination_cap.h"
#include "recur/scenario/exact/plan_problem.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/outputs.h"
#include "recur/scenario/scenario.h"

namespace recur::solve::pomdp {
struct BeliefStrategy;
}

namespace recur::scenario {

/// Replays a schedule with the simulator and, when its moves are legal and `model_check` is
/// set, checks M^sigma's per-subject properties with the engine. Throws Error{Internal} when
/// the two disagree (a bug in one of them).
RunSummary verify_schedule(const Scenario& s, const Schedule& schedule,
                           const logic::EngineOptions& opts, bool model_check,
                           GeneratedModel* msigma_out = nullptr);

/// The schedule a POMDP strategy on M takes from the initial belief: the joint action at each
/// step 0..T-1 gives the places at step t+1 ("fin", the error state's action, keeps them).
/// Throws Error{Internal} when the strategy takes different actions at one step (it would then
/// depend on the hidden contamination, which M's observations rule out).
Schedule schedule_from_strategy(const Scenario& s, const solve::pomdp::BeliefStrategy& strategy);

/// The strategy as text: one line per step, "t=3 at1_6  (B1 cleans R1, B2 charges on C2)".
std::string strategy_text(const Scenario& s, const Schedule& schedule);

/// Everything `recur synth` produces.
struct SynthResult {
  GeneratedModel m;
  GeneratedModel msigma;
  std::string strategy;
  RunSummary summary;
  /// --objective pareto / max-contamination: each front point's schedule, in the order of
  /// summary.exact->pareto (written as pareto_file_name(point) by `recur synth --out`).
  std::vector<Schedule> pareto_schedules;
  /// The scenario the schedule and the models belong to when it is not the input one:
  /// --min-robots keeps only the robots of the least subset.
  std::optional<Scenario> subset;
};

/// Generates M, synthesises at `opts.grid_resolution`, extracts the schedule, verifies it.
SynthResult synthesise(const Scenario& s, const logic::EngineOptions& opts);

/// Options of the exact method (docs/exact-method.md) in `recur synth`.
struct ExactSynthOptions {
  /// "exact" (the complete search), "large-scale" (column generation on CLP/CBC,
  /// docs/large-scale-method.md) or "auto": the exact search on a share of the budget,
  /// then the large-scale method where the search did not finish; the best verified
  /// schedule of either, with the best lower bound of either. Objectives other than
  /// energy and --min-robots use the exact search under "auto".
  std::string method = "exact";
  /// "energy" (least energy), "max-contamination" (least worst contamination, then least
  /// energy) or "pareto" (the front of both; the schedule shown is its least-energy point).
  std::string objective = "energy";
  /// First find the least number of robots with a recurrent schedule (the paper's k_min)
  /// and keep the cheapest subset of that size; the objective then applies to it.
  bool min_robots = false;
  double time_limit_s = 0;  ///< budget of all exact solves together; 0 = none
  uint64_t max_states = 0;  ///< per exact solve; 0 = none
  int threads = 0;          ///< 0 = every core
  /// Keep every room this many steps below its threshold and every battery this many steps
  /// above empty, as hard constraints (exact/margin.h); 0 = the scenario's own limits.
  int margin = 0;
  /// --max-contamination: every room at most this at every step (a hard constraint of the
  /// planning problem, exact/contamination_cap.h); none by default.
  std::optional<ContaminationCap> cap;
};

/// Whether --method auto tries the exact search on this problem (it finishes on small ones)
/// before the large-scale method; on large ones auto runs the large-scale method alone.
bool auto_tries_exact(const PlanProblem& problem);

/// The exact method: the optimal recurrent schedule, or that none exists (both by a complete
/// search; no certificate is produced), or under a
/// budget the best found with a lower bound; the schedule goes through exactly the
/// verification of the grid method's (verify_schedule: M^sigma model-checked, simulator).
/// `summary.exact` says what was established; without a schedule `summary.has_schedule()` is
/// false and `msigma` is empty. M is generated (for the outputs) but not built or solved.
/// Throws Error{Internal} when verification rejects a schedule the search returned.
SynthResult synthesise_exact(const Scenario& s, const ExactSynthOptions& xo,
                             const logic::EngineOptions& opts);

}  // namespace recur::scenario
