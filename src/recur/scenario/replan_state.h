#pragma once
// The state a replanning starts from (`recur replan`, docs/replan.md): the replanning step
// from `--at`, the state a schedule itself reaches at that step, or the state a file gives
// (JSON, read with located errors). Plain data and readers; the planning is in replan.h.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The collective and the building at one step of the period.
struct ReplanState {
  uint32_t step = 0;                   ///< in [0, T)
  std::vector<PlaceId> place;          ///< [robot]: where it is at `step`
  std::vector<int64_t> charge;         ///< [robot]: its charge at `step`
  std::vector<int64_t> contamination;  ///< [room]: its contamination at `step`
};

/// The step of `--at TEXT`: a clock time "HH:MM" that is a step of the period (time.start +
/// t * time.step, also past midnight), or "step:N"; it must lie in [0, T). Throws
/// Error{Usage} saying why otherwise (for a clock time between two steps, naming both).
uint32_t replan_step(const Scenario& s, const std::string& text);

/// The state `schedule` reaches at `step` when it runs from the worst state of its ω (the
/// simulator's run, as `recur verify` replays it).
ReplanState state_reached(const Scenario& s, const Schedule& schedule, uint32_t step);

/// A state when the file was valid, and the diagnostics either way.
struct ReplanStateReadResult {
  std::optional<ReplanState> state;  ///< nullopt exactly when diagnostics has errors
  Diagnostics diagnostics;
};

/// Reads a state file (docs/replan.md, "The state file"):
///   {"robots": {"B1": {"place": "R1", "charge": 3}, ...}, "rooms": {"R1": 0, ...}}
/// with every robot and every room of `s` given once. Errors (line and column): syntax,
/// unknown keys and names (did-you-mean), missing robots or rooms, places that do not exist,
/// two robots in one place, charges outside 0..capacity and contaminations below 0 or not
/// whole numbers. A charge of 0 or a contamination at the threshold is a valid observation
/// (the requirement is already broken); replan() then says so.
ReplanStateReadResult read_replan_state(const Scenario& s, const SourceFile& file, uint32_t step);

}  // namespace recur::scenario
