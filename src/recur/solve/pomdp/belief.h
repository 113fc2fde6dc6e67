#pragma once
// Sparse beliefs over the states of one observation, and PRISM's belief update.
#include <cstdint>
#include <span>
#include <vector>

#include "recur/model/model.h"

namespace recur::solve::pomdp {

/// One entry of a sparse belief: a state, named by its local index within its observation
/// (its coordinate in the observation's simplex), and its probability.
struct BeliefEntry {
  uint32_t local;
  double prob;
};

/// The states of each observation in coordinate order, and each state's local index.
class ObservationLayout {
 public:
  /// `unobservation` (optional, per state) orders each observation's states; ties by id.
  ObservationLayout(const model::Model& m, std::span<const uint32_t> unobservation);
  uint32_t num_observations() const { return static_cast<uint32_t>(start_.size() - 1); }
  std::span<const uint32_t> states(uint32_t obs) const {
    return {states_.data() + start_[obs], states_.data() + start_[obs + 1]};
  }
  uint32_t state(uint32_t obs, uint32_t local) const { return states_[start_[obs] + local]; }
  uint32_t local(uint32_t state) const { return local_[state]; }

 private:
  std::vector<uint32_t> start_, states_, local_;
};

/// A successor belief produced by BeliefUpdater::update: the observation, PRISM's
/// probability of seeing it, and its entries [begin, end) in the entries buffer.
struct Successor {
  uint32_t obs;
  double prob;
  uint32_t begin, end;
};

/// PRISM's belief update (POMDPSimple.getBeliefAfterChoiceAndObservation), on sparse
/// beliefs. Holds per-thread scratch; not thread-safe.
class BeliefUpdater {
 public:
  BeliefUpdater(const model::Model& m, const ObservationLayout& layout);

  /// The successors of belief `b` (normalised, of observation `obs`) under local choice
  /// `choice`: states of mass below 1e-6 do not move; an observation is seen if a state of
  /// mass above 1e-6 carries it, with the summed mass of those states (not renormalised);
  /// each successor belief is the normalised mass of all states of that observation.
  /// Entries are appended to `entries` in coordinate order; `out` is overwritten.
  void update(uint32_t obs, std::span<const BeliefEntry> b, uint32_t choice,
              std::vector<Successor>& out, std::vector<BeliefEntry>& entries);

 private:
  const model::Model& m_;
  const ObservationLayout& layout_;
  std::vector<double> mass_;         // per state
  std::vector<uint8_t> mark_;        // per state: touched
  std::vector<uint32_t> touched_;    // states with mass
  std::vector<uint32_t> obs_slot_;   // per observation: index into obs_ids_ + 1 (0 = unseen)
  std::vector<uint32_t> obs_ids_;
  std::vector<std::vector<uint32_t>> obs_states_;
};

/// Divides each probability by their sum (PRISM's PrismUtils.normalise).
void normalise(std::vector<BeliefEntry>& b);

}  // namespace recur::solve::pomdp
