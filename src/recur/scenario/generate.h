#pragma once
// PRISM text for the paper's three models of a scenario (Sections 3.2 to 3.6):
//   M        the POMDP for synthesis: positions and charges observable, boolean contamination
//            flags set with probability pr (sequentially: at most one per step), rewards that
//            softly encode the requirements, and the query R{"combined"}min=? [ F t=T ];
//   M'       the MDP with integer contamination counters instead of flags, no probabilities;
//   M^sigma  M' restricted to one schedule: the time module lets each joint action fire only
//            at the steps where the schedule takes it, counters start at the worst state of ω.
// M' and M^sigma come with the requirements of the paper's Table 2 (FR, ωR, ωC, BC, CT, UT) as
// a props file. The text is deterministic and readable (comments name rooms and robots), and
// loads unchanged in PRISM. For one robot, M is the case study's reduced_frtrans.prism up to
// comments: the recurrence penalties sit on the transitions into t=T (docs/recurrence-penalty.md).
#include <cstddef>
#include <optional>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// A model and its properties, as PRISM text.
struct GeneratedModel {
  std::string prism;
  std::string props;
};

// Every generator takes `max_bytes` (0: no limit, else --memory-limit): a model whose text
// (or whose list of joint actions) would exceed it throws Error{Limit} before it is made.

/// The POMDP M with the synthesis query. Throws Error{Input} when the rooms' pr add up to
/// more than 1 (pr_distribution_error), as M's flag update needs a distribution.
GeneratedModel generate_m(const Scenario& s, size_t max_bytes = 0);

/// True when probabilities `prs` add up to more than 1 by more than rounding: n decimal values
/// that add up to exactly 1 (0.01, 0.2, 0.68, 0.11) may exceed it by a few units in the last
/// place as doubles, and are accepted; 4 x 0.25000000000001 is not.
bool pr_sum_exceeds_one(const std::vector<double>& prs);

/// Only M (the grid method, `recur model`, `recur sweep`) needs the rooms' pr to form a
/// distribution; the exact method and verification never use pr. When they add up to more
/// than 1, the error (at the scenario's "rooms" key) saying so, with `who` naming what needs
/// it ("the grid method"); nullopt when they do not.
std::optional<Diagnostic> pr_distribution_error(const Scenario& s, const std::string& who);

/// The number of M's joint actions (one target place per robot, pairwise distinct),
/// saturated at UINT64_MAX; M's text grows with it.
uint64_t joint_action_count(const Scenario& s);

/// Above this many joint actions `recur synth` does not write M (its size would be
/// gigabytes); the schedule is still verified on M^sigma, which holds only the actions taken.
inline constexpr uint64_t kMaxJointActionsForM = 200000;

/// The MDP M' with Table 2 as properties. Robots start with charge ω (capacity when auto) and
/// rooms with contamination ω (0 when auto, as the paper's M'); the ω bounds of ωR and ωC are
/// the given ones, or capacity and threshold-1 when auto.
GeneratedModel generate_mprime(const Scenario& s, size_t max_bytes = 0);

/// M^sigma for a legal schedule (moves along doors, no collisions, no swaps; see simulate.h),
/// started in the worst state of `omega`, with Table 2 for those ω values. The properties are
/// the six aggregate ones ("FR", ..., "UT"), then one per subject ("FR_B1", "CT_R3", ...), then
/// "energy". Throws Error{Usage} when the schedule does not fit the scenario.
GeneratedModel generate_msigma(const Scenario& s, const Schedule& schedule, const Omega& omega,
                               size_t max_bytes = 0);

/// The joint action name for robots moving to `targets` (one place per robot): "at1" for one
/// robot, "at0_1" for two, as in the paper.
std::string action_name(const std::vector<PlaceId>& targets);

/// The targets of a joint action name, or nullopt when `name` is not one of M's actions.
std::optional<std::vector<PlaceId>> parse_action(const Scenario& s, std::string_view name);

/// PRISM variable names: robot r's position and charge ("x"/"c" for one robot, else "x1"/"c1"),
/// room i's contamination ("d1").
std::string position_var(const Scenario& s, uint32_t robot);
std::string charge_var(const Scenario& s, uint32_t robot);
std::string contamination_var(uint32_t room);

/// The ω values M and M' start from when the file leaves ω on auto: robots full, rooms clean.
Omega initial_omega(const Scenario& s);

}  // namespace recur::scenario
