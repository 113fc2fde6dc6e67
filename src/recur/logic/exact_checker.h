#pragma once
// The property checker of exact mode (recur check --exact, PRISM's -exact): P over X, U, F,
// G, W, R (step-bounded U, F, G with an upper bound) and R over F, C<=k, I=k on DTMCs and
// MDPs, nested P/R bounds in state formulas, and expressions without property operators,
// all in rational arithmetic. Anything else exits 3 ("unsupported: ... in exact mode"):
// exact mode never falls back to doubles.
#include <vector>

#include "recur/lang/ast.h"
#include "recur/lang/program.h"
#include "recur/logic/checker.h"
#include "recur/logic/engine_options.h"
#include "recur/logic/result.h"
#include "recur/model/exact_model.h"
#include "recur/model/model.h"

namespace recur::logic {

/// Checks one property exactly. The result's `exact` holds the value as a fraction ("1/3",
/// "Infinity") and `value` the double nearest to it.
PropertyResult check_property_exact(const model::Model& model, const model::ExactModel& exact,
                                    const lang::CheckedProgram& prog, const PropertyContext& ctx,
                                    const lang::ast::ExprPtr& expr, const EngineOptions& opts);

}  // namespace recur::logic
