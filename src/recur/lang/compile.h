#pragma once
// Name resolution, type checking and code generation for expressions (PRISM's typing rules:
// `/` is always double, floor/ceil/round give int, min/max/pow are int when all arguments are,
// int is promoted to double where a double is needed).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/lang/ast.h"
#include "recur/lang/compiled_expr.h"

namespace recur::lang {

struct VariableRef {
  uint32_t index;
  ast::Type type;
};

/// What names mean while compiling. Formulas are expanded in place (with cycle detection).
struct Scope {
  const std::map<std::string, Value>* constants = nullptr;
  const std::map<std::string, ast::ExprPtr>* formulas = nullptr;
  const std::map<std::string, VariableRef>* variables = nullptr;
  /// Names that exist but may not be used here (e.g. undefined constants), with the reason.
  const std::map<std::string, std::string>* forbidden = nullptr;
  /// Extra candidate names for "did you mean".
  std::vector<std::string> extra_names;
  /// Exact mode (check --exact): double literals and constants keep their exact rational
  /// values in the compiled code (CompiledExpr::eval_exact). Off, a decimal literal with more
  /// digits than a double holds exits 3.
  bool exact = false;
  const std::map<std::string, Rational>* exact_constants = nullptr;  // double constants
};

/// Compiles `e`; on error adds located diagnostics and returns nothing. When `expected` is
/// Double an int result is promoted; Bool/Int expectations are checked.
std::optional<CompiledExpr> compile(const ast::ExprPtr& e, const Scope& scope, Diagnostics& diags,
                                    ast::Type expected = ast::Type::Unknown,
                                    const char* what = "expression");

/// Compiles and evaluates an expression that must not mention variables.
std::optional<Value> evaluate_constant(const ast::ExprPtr& e, const Scope& scope,
                                       Diagnostics& diags, ast::Type expected = ast::Type::Unknown,
                                       const char* what = "expression");

/// As evaluate_constant, in exact arithmetic (eval_exact).
std::optional<ExactValue> evaluate_constant_exact(const ast::ExprPtr& e, const Scope& scope,
                                                  Diagnostics& diags,
                                                  ast::Type expected = ast::Type::Unknown,
                                                  const char* what = "expression");

/// True if `e` contains a property operator (P, R, S, E, A, filter) or a temporal operator.
bool has_property_operators(const ast::ExprPtr& e);

}  // namespace recur::lang
