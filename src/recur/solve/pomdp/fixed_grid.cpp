// Entry points of PRISM's fixed-grid method (see grid_engine.cpp for the algorithm): the
// observability checks and the precomputation PRISM performs before building the grid.
#include "recur/solve/pomdp/fixed_grid.h"

#include <string>
#include <vector>

#include "recur/base/error.h"
#include "recur/solve/pomdp/grid_engine.h"
#include "recur/solve/pomdp/qualitative.h"

namespace recur::solve::pomdp {
namespace {

void require_pomdp(const model::Model& m, const GridOptions& opt) {
  auto problems = validate_pomdp(m);
  if (!problems.empty()) {
    std::string msg = "POMDP unusable for the grid method: " + problems.front();
    if (problems.size() > 1) msg += " (and " + std::to_string(problems.size() - 1) + " more)";
    throw Error::input(msg);
  }
  if (opt.resolution == 0) throw Error::usage("grid resolution must be at least 1");
  if (!opt.unobservation.empty() && opt.unobservation.size() != m.num_states())
    throw Error::usage("GridOptions::unobservation must have one entry per state");
}

/// The observations of the states in `set`, if `set` is exactly a union of observations
/// (PRISM's getObservationsMatchingStates); otherwise false.
bool observations_matching(const model::Model& m, const Bitset& set, std::vector<bool>& obs) {
  obs.assign(m.num_observations, false);
  for (uint32_t s = set.first(); s < set.size(); s = set.next(s + 1)) obs[m.observation[s]] = true;
  for (uint32_t s = 0; s < m.num_states(); ++s)
    if (obs[m.observation[s]] != set.test(s)) return false;
  return true;
}

// The start of the belief exploration: the requested state, else the first initial state.
uint32_t start_state(const model::Model& m, const GridOptions& o) {
  if (o.start_state == std::numeric_limits<uint32_t>::max()) return m.initial_states.front();
  RECUR_REQUIRE(o.start_state < m.num_states(), "start state out of range");
  return o.start_state;
}

}  // namespace

GridResult fixed_grid_reach(const model::Model& pomdp, const Bitset& remain, const Bitset& target,
                            const GridOptions& options) {
  require_pomdp(pomdp, options);
  RECUR_REQUIRE(target.size() == pomdp.num_states(), "target has the wrong size");
  RECUR_REQUIRE(remain.size() == 0 || remain.size() == pomdp.num_states(),
                "remain has the wrong size");
  std::vector<bool> target_obs, remain_obs;
  if (!observations_matching(pomdp, target, target_obs))
    throw Error::unsupported("Target for reachability is not observable");
  const bool has_remain = remain.size() != 0;
  if (has_remain && !observations_matching(pomdp, remain, remain_obs))
    throw Error::unsupported("Left-hand side of until is not observable");
  std::vector<ObsKind> kinds(pomdp.num_observations, ObsKind::Known);
  for (uint32_t o = 0; o < pomdp.num_observations; ++o) {
    if (target_obs[o])
      kinds[o] = ObsKind::Target;
    else if (!has_remain || remain_obs[o])
      kinds[o] = ObsKind::Unknown;
  }
  GridEngine engine(pomdp, options, Objective::ReachProb, nullptr, std::move(kinds));
  return engine.run(start_state(pomdp, options));
}

GridResult fixed_grid_reward(const model::Model& pomdp, const model::RewardStructure& rewards,
                             const Bitset& target, const GridOptions& options) {
  require_pomdp(pomdp, options);
  RECUR_REQUIRE(target.size() == pomdp.num_states(), "target has the wrong size");
  RECUR_REQUIRE(!rewards.has_state() || rewards.state.size() == pomdp.num_states(),
                "state rewards have the wrong size");
  RECUR_REQUIRE(!rewards.has_choice() || rewards.choice.size() == pomdp.num_choices(),
                "choice rewards have the wrong size");
  std::vector<bool> target_obs;
  if (!observations_matching(pomdp, target, target_obs))
    throw Error::unsupported("Target for expected reachability is not observable");
  // Some states of infinite reward: those from which no strategy of the underlying MDP
  // reaches the target almost surely. Observations all of whose states are such are fixed
  // at Infinity (PRISM's getObservationsCoveredByStates).
  Bitset finite = prob1e(pomdp, target);
  std::vector<bool> inf_obs(pomdp.num_observations, false), seen(pomdp.num_observations, false);
  for (uint32_t s = 0; s < pomdp.num_states(); ++s) {
    uint32_t o = pomdp.observation[s];
    if (!seen[o]) {
      seen[o] = true;
      inf_obs[o] = true;
    }
    if (finite.test(s)) inf_obs[o] = false;
  }
  std::vector<ObsKind> kinds(pomdp.num_observations, ObsKind::Unknown);
  for (uint32_t o = 0; o < pomdp.num_observations; ++o) {
    if (target_obs[o])
      kinds[o] = ObsKind::Target;
    else if (inf_obs[o])
      kinds[o] = ObsKind::Known;
  }
  GridEngine engine(pomdp, options, Objective::ReachReward, &rewards, std::move(kinds));
  return engine.run(start_state(pomdp, options));
}

}  // namespace recur::solve::pomdp
