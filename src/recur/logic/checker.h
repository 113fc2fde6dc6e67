#pragma once
// The property checker: evaluates PRISM property expressions over an explicit model by
// recursion on the formula, calling the solvers for P, R, S, E and A, and applying PRISM's
// default filter (the value in the initial state) at the top.
#include <map>
#include <string>
#include <vector>

#include "recur/base/error.h"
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

/// A numeric threshold (P~p, R~r, S~p) that double arithmetic cannot decide: the certified
/// bounds of the value straddle the bound, also after a more precise solve. An
/// Error{Unsupported} (exit 3) whose message points to --exact; check_one (session.h) catches
/// it and checks the property again in exact arithmetic when exact mode supports it.
class UndecidedThreshold : public Error {
 public:
  /// `reason`: "deciding >= 0.99: the certified bounds [...] of the value in state ... contain
  /// the bound, also after a more precise solve".
  explicit UndecidedThreshold(const std::string& reason)
      : Error(ErrorKind::Unsupported,
              "unsupported: " + reason +
                  " (recur does not guess; recur check --exact decides it in rational "
                  "arithmetic for DTMCs and MDPs)"),
        reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// Checks one property expression. Throws Error{Input} (located) for errors in the property,
/// Error{Unsupported} for what recur does not handle.
PropertyResult check_property(const model::Model& model, const lang::CheckedProgram& prog,
                              const PropertyContext& ctx, const lang::ast::ExprPtr& expr,
                              const EngineOptions& opts,
                              const std::vector<uint32_t>& discovery_order = {});

}  // namespace recur::logic
