#pragma once
// `recur replan` (docs/replan.md): from the state at a step of the period, the least-energy
// schedule to the end of the period that keeps BC, CT and UT from now on and rejoins a
// recurrent cycle at step T, or which rooms cannot be kept and from when. Robots out of
// service (`--down`) stay where they are, block their place and do not clean. The planning is
// the exact search or the large-scale method with a start state (PlanProblem::initial), chosen
// as `recur synth --method auto` chooses; every schedule is verified by the simulator and
// M^sigma before it is returned.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/logic/engine_options.h"
#include "recur/scenario/pipeline.h"
#include "recur/scenario/replan_state.h"
#include "recur/scenario/scenario.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

struct ReplanOptions {
  std::vector<uint32_t> down;  ///< robot indices out of service from the replanning step on
  double time_limit_s = 0;     ///< budget of each search; 0 = none
  uint64_t max_states = 0;     ///< per search; 0 = none
  int threads = 0;             ///< 0 = every core
  bool model_check = true;     ///< check M^sigma (else the simulator alone verifies)
  /// "exact" (the complete search), "large-scale" (column generation, a schedule with a lower
  /// bound) or "auto" (as `recur synth --method auto`: the exact search where it finishes,
  /// the large-scale method otherwise); for the replanned rest and the next periods' cycle.
  std::string method = "auto";
};

/// A room the replanning cannot keep.
struct LostRoom {
  std::string room;
  std::string requirement;  ///< "CT" (reaches its threshold), "omegaC" (ends above its ω), "UT"
  uint32_t step = 0;        ///< when (period steps)
  std::string detail;       ///< a sentence
  bool alone = false;       ///< it cannot be kept even when no other room is
};

enum class ReplanStatus {
  Replanned,   ///< `rest` keeps every requirement and rejoins the cycle
  CannotKeep,  ///< no such schedule: `reason`, `rooms` and `robots` say why
};

struct ReplanResult {
  ReplanStatus status = ReplanStatus::CannotKeep;
  ReplanState state;           ///< where the replanning starts
  std::vector<uint32_t> down;  ///< robots out of service
  /// The cycle the end state rejoins: the --schedule (nobody down), or with robots down the
  /// least-energy recurrent schedule of the robots in service (`next`).
  std::string rejoin;
  /// The rejoin condition at step T: robots in service on their start charger with at least
  /// this charge (down robots: 0), rooms at most this contamination.
  Omega target;

  // Replanned:
  Schedule rest;       ///< rows state.step..T, every robot (down robots stay put)
  int64_t energy = 0;  ///< robots in service, steps state.step..T-1
  /// No such schedule uses less energy: the search was complete, or the large-scale
  /// method's lower bound meets the energy.
  bool optimal = false;
  int64_t lower_bound = 0;  ///< on the least energy (== energy when optimal)
  std::string method;       ///< whose schedule or proof: "exact" or "large-scale"
  /// The verification of `rest`: MOVE, BC, CT, UT per robot and room from the simulator
  /// (confirmed by M^sigma when model-checked), then FR, omegaR, omegaC of the rejoin.
  std::vector<RequirementResult> checks;
  bool model_checked = false;
  uint64_t msigma_states = 0;

  /// With robots down: the scenario without them and its recurrent schedule (verified like
  /// `recur synth`'s), which the collective follows from the next period on.
  std::optional<Scenario> next_scenario;
  std::optional<SynthResult> next;

  // CannotKeep:
  std::string reason;               ///< one sentence
  std::vector<LostRoom> rooms;      ///< the rooms that cannot be kept (with the others)
  std::vector<std::string> robots;  ///< robots that cannot keep BC, FR and ωR at all
  double seconds = 0;
};

/// Replans from `state` (its step in [0, T)); `plan` is the schedule in force, which the end
/// state rejoins when no robot is down. Throws Error{Usage} when every robot is down,
/// Error{Limit} when a budget stops a method before it decides, Error{Unsupported} beyond the
/// chosen method's limits, Error{Internal} when verification rejects a method's schedule.
ReplanResult replan(const Scenario& s, const Schedule& plan, const ReplanState& state,
                    const ReplanOptions& o, const logic::EngineOptions& opts);

/// The scenario without the listed robots (their disturbances too).
Scenario without_robots(const Scenario& s, const std::vector<uint32_t>& robots);

/// The terminal text, the --json document and the schedule CSV (step,robot,place for steps
/// state.step..T, as docs/scenario-format.md's but from the replanning step).
std::string replan_text(const Scenario& s, const ReplanResult& r);
std::string replan_json(const Scenario& s, const ReplanResult& r);
std::string replan_csv(const Scenario& s, const ReplanResult& r);

}  // namespace recur::scenario
