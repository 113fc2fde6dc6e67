#pragma once
// The property checker: evaluates PRISM property expressions over an explicit model by
// recursion on the formula, calling the solvers for P, R, S, E and A, and applying PRISM's
// default filter (the value in the initial state) at the top.
#include <map>
#include <string>
#include <vector>

#include "recur/lang/ast.h"
#include "recur/lang/program.h"
#include "recur/logic/engine_options.h"
#include "recur/logic/result.h"
#include "recur/model/model.h"

namespace recur::logic {

/// The properties-file context: its constants, formulas, labels and named properties.
struct PropertyContext {
  std::map<std::string, lang::Value> constants;  // model's and file's
  std::map<std::string, lang::ast::ExprPtr> formulas;
  std::map<std::string, lang::ast::ExprPtr> labels;      // file labels
  std::map<std::string, lang::ast::ExprPtr> properties;  // named properties
  std::map<std::string, std::string> undefined;          // undefined constants -> message
  std::shared_ptr<const SourceFile> source;              // for located errors
  std::map<std::string, Rational> exact_constants;       // exact mode: double constants
};

/// Checks one property expression. Throws Error{Input} (located) for errors in the property,
/// Error{Unsupported} for what recur does not handle.
PropertyResult check_property(const model::Model& model, const lang::CheckedProgram& prog,
                              const PropertyContext& ctx, const lang::ast::ExprPtr& expr,
                              const EngineOptions& opts,
                              const std::vector<uint32_t>& discovery_order = {});

}  // namespace recur::logic
