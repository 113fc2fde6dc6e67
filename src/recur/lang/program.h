#pragma once
// The checked, immutable form of a PRISM model: variables with ranges, compiled guards and
// updates indexed by module and action, labels, reward structures and observables.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "recur/lang/ast.h"
#include "recur/lang/compile.h"
#include "recur/lang/compiled_expr.h"

namespace recur::lang {

struct Variable {
  std::string name;
  ast::Type type = ast::Type::Int;  // Int or Bool
  int32_t low = 0, high = 1;
  int32_t init = 0;
  int module = -1;  // -1: global
  SourceRange range;
};

struct CompiledAssignment {
  uint32_t var;
  CompiledExpr value;
  SourceRange range;
};

struct CompiledUpdate {
  CompiledExpr prob;  // empty: probability 1
  std::vector<CompiledAssignment> assignments;
  SourceRange range;
};

/// A necessary condition read off a guard: the guard can only hold when variable `var` has
/// one of `values` (from top-level conjuncts `v=c` or `(v=c1 | v=c2 ...)`). The builder uses
/// it to index commands by that variable's value.
struct GuardConstraint {
  uint32_t var;
  std::vector<int32_t> values;
};

struct CompiledCommand {
  uint32_t action = 0;  // 0: unlabelled
  uint32_t module = 0;
  CompiledExpr guard;
  std::vector<GuardConstraint> constraints;
  std::vector<CompiledUpdate> updates;
  SourceRange range;
};

struct CompiledRewardItem {
  bool transition = false;
  uint32_t action = 0;
  CompiledExpr guard;
  CompiledExpr value;
  SourceRange range;
};

struct CompiledRewardStruct {
  std::string name;
  std::vector<CompiledRewardItem> items;
  bool has_state_items = false;
  bool has_transition_items = false;
};

struct CheckedProgram {
  ast::ModelType type = ast::ModelType::Mdp;
  std::string file_name;
  /// The model text, for located errors found later (e.g. by the model builder).
  std::shared_ptr<const SourceFile> source;
  std::vector<Variable> vars;
  std::vector<std::string> module_names;
  std::vector<std::string> action_names{""};  // 0 is the unlabelled action
  /// alphabet[m][a]: module m synchronises on action a (a > 0).
  std::vector<std::vector<bool>> alphabet;
  std::vector<CompiledCommand> commands;
  /// commands_by_action[a]: indices of commands with action a, grouped by module.
  std::vector<std::vector<uint32_t>> commands_by_action;
  std::vector<std::pair<std::string, CompiledExpr>> labels;
  std::vector<CompiledRewardStruct> rewards;
  bool has_init_block = false;
  CompiledExpr init;  // init ... endinit
  std::vector<std::string> observable_names;
  std::vector<CompiledExpr> observables;  // POMDP: one expression per observable

  /// Names usable in properties.
  std::map<std::string, Value> constants;
  std::map<std::string, ast::ExprPtr> formulas;
  std::map<std::string, VariableRef> variable_refs;
  std::map<std::string, ast::ExprPtr> label_exprs;
  /// Constants left undefined (allowed only when the model does not need them).
  std::vector<std::string> undefined_constants;
  /// Exact mode (check --exact): every expression was evaluated, and is compiled to be
  /// evaluated, in rational arithmetic; the exact values of the double constants.
  bool exact = false;
  std::map<std::string, Rational> exact_constants;

  /// A Scope for compiling property sub-expressions against this program.
  Scope scope() const;
  int label_index(const std::string& name) const;
};

/// Values given on the command line for undefined constants (--const a=1,b=2).
using ConstantOverrides = std::map<std::string, std::string>;

template <typename T>
struct CheckResult {
  std::shared_ptr<const T> value;  // null when there were errors
  Diagnostics diags;
};

/// Runs the checking passes in order (rename modules, evaluate constants, resolve names and
/// type-check while compiling, model-type semantics) and returns the checked program.
CheckResult<CheckedProgram> check_program(const ast::Program& prog, const SourceFile& file,
                                          const ConstantOverrides& overrides, bool exact = false);

/// Evaluates the constants of a properties file (after the model's) with overrides; adds them
/// to `constants`. Diagnostics are located in the properties file.
void evaluate_constants(const std::vector<ast::ConstDecl>& decls,
                        const ConstantOverrides& overrides, std::map<std::string, Value>& constants,
                        const std::map<std::string, ast::ExprPtr>* formulas, Diagnostics& diags,
                        std::vector<std::string>& undefined,
                        std::map<std::string, Rational>* exact_constants = nullptr);

/// A --const value for a constant of type `type`: "true"/"false", a 32-bit integer, or for a
/// double a decimal number or a fraction ("1/3", the nearest double). nullopt if malformed.
std::optional<Value> parse_override(const std::string& text, ast::Type type);

}  // namespace recur::lang
