#pragma once
// Random tiny models with rational probabilities for the exact cross-checks, and their
// conversion to recur's floating-point Model. Test-only.
#include <cstdint>
#include <random>

#include "recur/model/model.h"
#include "unit/solve/exact_rational.h"

namespace recur::test::exact {

/// The shape of a random model.
struct Shape {
  uint32_t max_choices = 1;  ///< choices per state: 1..max_choices (1: a DTMC)
  uint32_t absorbing = 0;    ///< the last `absorbing` states only loop (sinks, or targets)
  bool progress = false;     ///< every choice of s < n-1 may move to a state above s, so
                             ///< all strategies reach n-1 with probability 1
};

/// A random MDP with `n` states. Each choice has 1-3 successors, biased towards the state
/// itself and its neighbours so that end components, absorbing states and unreachable
/// targets are common; its probabilities are a random composition of a random
/// denominator d in 1..10, so they are rationals with denominators at most 10 and sum to
/// exactly 1. Rewards are halves in [0, 2], zero about half of the time (zero-reward
/// cycles matter for Rmin), so they are exactly representable as doubles.
Mdp random_rational_mdp(std::mt19937& rng, uint32_t n, const Shape& shape);

/// The nearest double to q (numerator and denominator must be exact doubles, which holds
/// for the small rationals here; IEEE division then rounds correctly).
double nearest(const Q& q);

/// recur's Model of `m` (type Dtmc requires one choice per state) with one reward
/// structure "r" holding the state and choice rewards; probabilities are nearest doubles.
model::Model to_model(const Mdp& m, model::ModelType type);

}  // namespace recur::test::exact
