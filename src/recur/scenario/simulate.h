#pragma once
// A plain simulator of the integer dynamics (docs/scenario-format.md, "Meaning"), independent
// of the PRISM models: it replays a schedule from the worst state of ω and judges every
// requirement of the paper's Table 2 per robot and room, plus the legality of the moves. Its
// verdicts must equal the model checker's on M^sigma, so it follows M^sigma's conventions
// where the format leaves room: once a battery is empty the collective stops (the model's
// error state: nothing changes any more), and contamination is counted up to the threshold.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The requirement ids, in report order. MOVE covers doors, collisions, swaps and the start.
inline const std::vector<std::string>& requirement_ids() {
  static const std::vector<std::string> ids = {"MOVE", "FR", "omegaR", "omegaC", "BC", "CT", "UT"};
  return ids;
}

/// One requirement for one subject (a robot or a room).
struct RequirementResult {
  std::string id;       ///< "FR", "omegaR", "omegaC", "BC", "CT", "UT" or "MOVE"
  std::string subject;  ///< robot or room name
  bool holds = true;
  std::optional<uint32_t> first_step;  ///< the first failing step, when it fails
  std::string detail;   ///< a sentence saying what happens there
};

enum class Verdict { Incorrect, Correct, Recurrent };

/// "incorrect", "correct" or "recurrent".
std::string verdict_name(Verdict v);

/// The verdict in a word or two for people: "recurrent", "not recurrent" (the JSON's
/// "correct") or "unsafe" (the JSON's "incorrect").
std::string verdict_label(Verdict v);

/// The verdict for people: what it means for the facility, with the JSON word in brackets
/// where it could read as a pass ("correct" is safe for one period only and exits 1).
std::string verdict_text(Verdict v);

/// The failing results in the order things go wrong: by first failing step, and at one step
/// the cause before its consequences (MOVE, BC, UT, CT, then FR, omegaR, omegaC).
std::vector<RequirementResult> failures_in_time_order(
    const std::vector<RequirementResult>& results);

/// States along one period: values at steps 0..T.
struct Trace {
  std::vector<std::vector<PlaceId>> position;      ///< [step][robot]
  std::vector<std::vector<int64_t>> charge;        ///< [step][robot]
  std::vector<std::vector<int64_t>> contamination; ///< [step][room]
  std::optional<uint32_t> stopped;  ///< the first step with an empty battery, if any
};

/// The room that comes closest to its threshold along a trace, as a share of the threshold
/// (rooms have different thresholds, so an absolute worst contamination says little).
struct WorstShare {
  double share = 0;  ///< peak / threshold, in [0, 1]
  size_t room = 0;   ///< its index (the first of equal shares)
  int64_t peak = 0;  ///< its most contamination over steps 0..T
};
WorstShare worst_share(const Scenario& s, const Trace& trace);

/// Runs the dynamics from robots at their schedule's step-0 places with `start` charges and
/// contaminations. Does not check legality.
Trace run(const Scenario& s, const Schedule& schedule, const Omega& start);

/// The tightest ω the schedule repeats from, for the robots and rooms whose ω is auto (the
/// others keep theirs). A robot's ω is the greatest fixed point of its charge map over one
/// period (iterated down from the capacity); a room's, the least fixed point of its
/// contamination map (iterated up from 0). When the schedule is not safe from the fixed point
/// (or none lies in the allowed range), no ω makes it recurrent for that subject; the robot
/// then starts full or the room clean, the most favourable start, so that the verdict is
/// "correct" (ωR or ωC fails) when the schedule is safe for one period and "incorrect" only
/// when it is not safe from any start. docs/worst-state.md explains both choices.
Omega resolve_omega(const Scenario& s, const Schedule& schedule);

struct SimulationResult {
  Omega omega;  ///< the ω used (auto resolved)
  std::vector<RequirementResult> requirements;  ///< by requirement_ids(), then subject order
  int64_t energy = 0;  ///< sum over steps 0..T-1 and robots of capacity - charge
  Verdict verdict = Verdict::Incorrect;
  bool legal = true;   ///< MOVE holds for every robot (M^sigma can then be built)
  Trace trace;
};

/// Replays `schedule` (T+1 rows) from the worst state of `omega` and judges it.
SimulationResult simulate(const Scenario& s, const Schedule& schedule, const Omega& omega);

/// The same with ω resolved by resolve_omega().
SimulationResult simulate(const Scenario& s, const Schedule& schedule);

/// The verdict of a list of requirement results: incorrect when MOVE, BC, CT or UT fails,
/// correct when those hold but FR, omegaR or omegaC fails, recurrent otherwise.
Verdict classify(const std::vector<RequirementResult>& results);

}  // namespace recur::scenario
