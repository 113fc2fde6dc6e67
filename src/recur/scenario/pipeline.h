#pragma once
// The paper's pipeline on top of the engine (Sections 3.5 to 3.8): synthesise on M with the
// POMDP engine, read the schedule off the strategy (its observable part is deterministic, so
// it is one joint action per step), build M^sigma and check Table 2 on it from the worst state
// of ω, and cross-check every verdict with the plain simulator. The CLI's `synth` and `verify`
// are thin wrappers around these calls.
#include <string>

#include "recur/logic/engine_options.h"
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
};

/// Generates M, synthesises at `opts.grid_resolution`, extracts the schedule, verifies it.
SynthResult synthesise(const Scenario& s, const logic::EngineOptions& opts);

}  // namespace recur::scenario
