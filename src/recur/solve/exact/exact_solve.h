#pragma once
// Exact (rational) model checking of DTMCs and MDPs, PRISM's -exact mode: the graph
// precomputations of solve/graph.h fix the states with value 0, 1 or Infinity, and the rest
// are solved exactly: a DTMC by one linear solve, an MDP by policy iteration whose every
// policy is evaluated by an exact linear solve (the policies stay proper, so each system is
// nonsingular), until no choice improves strictly; the fixed point is then optimal.
// Step-bounded operators iterate exactly.
#include <cstdint>
#include <optional>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/exact_model.h"
#include "recur/model/model.h"
#include "recur/solve/exact/linear_solve.h"
#include "recur/solve/solution.h"

namespace recur::solve::exact {

/// A model with its exact probabilities (probs[k] belongs to matrix entry k).
struct ExactView {
  const model::Model& model;
  const model::ExactModel& exact;
};

/// Optimisation: none for a DTMC (every state has one choice; the direction is ignored).
struct Values {
  QVec value;       // per state
  Bitset infinite;  // rewards: states with value +Infinity (value entry unused)
};

/// P(phi1 U phi2) per state; on an MDP its minimum or maximum over all strategies.
QVec until(const ExactView& m, const Bitset& phi1, const Bitset& phi2, Direction dir);
/// P(phi1 U<=k phi2): k exact steps of the Bellman operator. With `from` (lower time
/// bounds), phi2 is ignored: k steps carry the values `from` back through phi1 (0 outside).
QVec bounded_until(const ExactView& m, const Bitset& phi1, const Bitset& phi2, uint32_t k,
                   Direction dir, const QVec* from = nullptr);
/// P(X phi).
QVec next(const ExactView& m, const Bitset& phi, Direction dir);

/// R[F target]: the expected reward accumulated before reaching target (PRISM: target
/// states collect nothing; Infinity where target is not reached with probability 1, for Min
/// under every strategy).
Values reach_reward(const ExactView& m, const QVec& state_rew, const QVec& choice_rew,
                    const Bitset& target, Direction dir);
/// R[C<=k]: the reward of the first k steps.
QVec cumulative_reward(const ExactView& m, const QVec& state_rew, const QVec& choice_rew,
                       uint32_t k, Direction dir);
/// R[I=k]: the expected state reward at step k.
QVec instantaneous_reward(const ExactView& m, const QVec& state_rew, uint32_t k, Direction dir);

}  // namespace recur::solve::exact
