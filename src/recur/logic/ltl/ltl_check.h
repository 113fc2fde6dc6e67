#pragma once
// LTL model checking for DTMCs and MDPs (PRISM's LTLModelChecker): P[ LTL ], co-safe LTL
// inside R[ ], and the CTL* path quantifiers E[ LTL ] and A[ LTL ].
#include <functional>

#include "recur/base/bitset.h"
#include "recur/lang/ast.h"
#include "recur/logic/ltl/formula.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::logic::ltl {

/// Min/max probability of the LTL path formula `path`, per model state. `atom` gives the
/// states of each maximal state subformula; `bound` evaluates time bounds (may be empty:
/// only literal bounds then). For an MDP, Pmin(psi) = 1 - Pmax(!psi). Choices are not
/// returned (they would be product choices). Error{Unsupported} for what it cannot decide.
solve::Solution ltl_probability(const model::Model& m, const lang::ast::ExprPtr& path,
                                const AtomFn& atom, solve::Direction dir,
                                const solve::SolveOptions& opts, const BoundFn& bound = {});

/// Min/max expected reward of `rew` accumulated until the syntactically co-safe formula
/// `path` is satisfied (PRISM's checkRewardCoSafeLTL): reach_reward on the product with the
/// formula's DFA, X being strong (X true takes one step). Infinity where acceptance is not
/// certain. Error{Unsupported} ("not a co-safe LTL formula") for other formulas.
solve::Solution cosafe_reward(const model::Model& m, const model::RewardStructure& rew,
                              const lang::ast::ExprPtr& path, const AtomFn& atom,
                              solve::Direction dir, const solve::SolveOptions& opts,
                              const BoundFn& bound = {});

/// E[path]: the states with some infinite path (through any choices) satisfying `path`
/// (PRISM's NonProbModelChecker.checkExistsLTL: an accepting cycle in the product with the
/// Büchi automaton).
Bitset ctl_star_exists(const model::Model& m, const lang::ast::ExprPtr& path, const AtomFn& atom,
                       const BoundFn& bound = {});

/// A[path] = !E[!path].
Bitset ctl_star_forall(const model::Model& m, const lang::ast::ExprPtr& path, const AtomFn& atom,
                       const BoundFn& bound = {});

}  // namespace recur::logic::ltl
