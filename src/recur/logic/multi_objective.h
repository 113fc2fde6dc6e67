#pragma once
// PRISM's multi(...) queries on MDPs: the objectives are read from the property (P over
// F, U, G, W, R and G F; R over C and C<=k) and answered by the LP method of
// solve/multi_objective.h from the model's initial state.
#include <cstdint>
#include <functional>

#include "recur/base/bitset.h"
#include "recur/lang/ast.h"
#include "recur/logic/result.h"
#include "recur/logic/state_values.h"
#include "recur/model/model.h"

namespace recur::logic {

/// What the checker lends the multi-objective reader: state formulas, constants, located errors.
struct MultiHooks {
  std::function<Bitset(const lang::ast::ExprPtr&)> states;
  std::function<double(const lang::ast::ExprPtr&)> number;
  std::function<int64_t(const lang::ast::ExprPtr&)> integer;
  ErrorFn error;
  /// The source text of an objective (to name the axes of a Pareto curve).
  std::function<std::string(const lang::ast::ExprPtr&)> text;
};

/// True for a multi(...) call.
bool is_multi(const lang::ast::ExprPtr& e);

/// Checks multi(...) `e`, filling the value (true/false, a number, NaN if the bounds cannot be
/// met, or the Pareto points) of `result`. Throws Error{Input} for malformed objectives and
/// Error{Unsupported} for what the LP method here does not handle.
void check_multi(const model::Model& m, const lang::ast::Expr& e, const MultiHooks& hooks,
                 uint64_t max_states, PropertyResult& result);

}  // namespace recur::logic
