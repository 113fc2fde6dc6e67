#pragma once
// The PRISM AST: plain structs with source ranges. Expressions cover both the model language
// and the property language (P, R, S, E, A, filter and the temporal operators), because PRISM
// properties are expressions over the same grammar.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"

namespace recur::lang::ast {

enum class Type : uint8_t { Unknown, Bool, Int, Double };
const char* type_name(Type t);

enum class ExprKind : uint8_t {
  Bool, Int, Double,  // literals
  Ident,              // variable, constant or formula name
  Label,              // "name" in properties
  Unary,              // op, args[0]
  Binary,             // op, args[0], args[1]
  Ite,                // args[0] ? args[1] : args[2]
  Call,               // name(args...): min max floor ceil round pow mod log
  // Property operators.
  Prob,     // P: args[0] path; bound optional
  Reward,   // R{"name"}: args[0] path
  Steady,   // S: args[0] state formula
  Exists,   // E[ path ]
  Forall,   // A[ path ]
  Filter,   // filter(name, args[0], args[1] states?)
  // Path formulas (inside P, E, A and R).
  Next,       // X args[0]
  Until,      // args[0] U args[1]
  Finally,    // F args[0]
  Globally,   // G args[0]
  WeakUntil,  // args[0] W args[1]
  Release,    // args[0] R args[1]
  Cumul,      // C<=k (bound.upper); C (total) when no bound
  Inst,       // I=k (bound.upper)
  SteadyRew,  // S inside R[...]
};

enum class Op : uint8_t {
  Not, Neg,
  And, Or, Implies, Iff,
  Eq, Neq, Lt, Le, Gt, Ge,
  Add, Sub, Mul, Div,
};
const char* op_text(Op op);

enum class MinMax : uint8_t { None, Min, Max };

struct Expr;
using ExprPtr = std::shared_ptr<Expr>;

/// A time bound of a path operator: `<=k`, `<k`, `>=k`, `>k`, `=k`, `[a,b]`.
struct TimeBound {
  ExprPtr lower, upper;  // either may be null
  bool lower_strict = false, upper_strict = false;
  bool present() const { return lower || upper; }
};

struct Expr {
  ExprKind kind = ExprKind::Int;
  SourceRange range;
  bool bool_value = false;
  int64_t int_value = 0;
  double double_value = 0;
  std::string name;  // Ident/Label/Call name, Reward structure name, Filter operator; for a
                     // Double literal its source text (its exact value in exact mode)
  Op op = Op::Not;
  std::vector<ExprPtr> args;
  // Property operators.
  MinMax minmax = MinMax::None;
  std::optional<Op> relop;  // P>=0.5 [..]: Ge; empty for =?
  ExprPtr bound;            // the threshold
  ExprPtr reward_index;     // R{2}: a numbered reward structure (1-based)
  bool query = false;       // =?
  TimeBound time;           // path operators
  bool primed = false;      // Ident in an update target (x')
  uint32_t depth = 1;       // height of this subtree, as set by the parser (it limits nesting)

  Type type = Type::Unknown;  // filled by the type checker
};

ExprPtr make_bool(bool v, SourceRange r = {});
ExprPtr make_int(int64_t v, SourceRange r = {});
ExprPtr make_double(double v, SourceRange r = {});
/// True if the decimal literal `text` has more than 17 significant digits, so that the double
/// nearest to it may not determine it (recur's double mode exits 3 on such a literal unless
/// exact arithmetic is on).
bool literal_exceeds_double(const std::string& text);
ExprPtr make_ident(std::string name, SourceRange r = {});
ExprPtr make_unary(Op op, ExprPtr a, SourceRange r = {});
ExprPtr make_binary(Op op, ExprPtr a, ExprPtr b, SourceRange r = {});
/// Deep copy.
ExprPtr clone(const ExprPtr& e);

enum class ModelType : uint8_t { Dtmc, Mdp, Pomdp, Ctmc, Pta, Unspecified };

struct ConstDecl {
  std::string name;
  Type type = Type::Int;
  ExprPtr value;  // null: undefined, set by --const
  SourceRange range;
};

struct FormulaDecl {
  std::string name;
  ExprPtr value;
  SourceRange range;
};

struct LabelDecl {
  std::string name;
  ExprPtr value;
  SourceRange range;
};

struct VarDecl {
  std::string name;
  Type type = Type::Int;  // Int (bounded) or Bool
  ExprPtr low, high;      // Int only
  ExprPtr init;           // may be null: the lower bound / false
  bool unbounded = false; // `x : int` (not supported by the explicit builder)
  bool clock = false;
  SourceRange range;
};

struct Assignment {
  std::string var;
  ExprPtr value;
  SourceRange range;
};

struct Update {
  ExprPtr prob;  // null: probability 1
  std::vector<Assignment> assignments;  // empty: `true`
  SourceRange range;
};

struct Command {
  std::string action;  // "" for []
  SourceRange action_range;
  ExprPtr guard;
  std::vector<Update> updates;
  SourceRange range;
};

struct Module {
  std::string name;
  std::vector<VarDecl> vars;
  std::vector<Command> commands;
  SourceRange range;
  // Renaming: module name = base [a=b, ...]
  std::string rename_of;
  std::vector<std::pair<std::string, std::string>> renames;
  std::vector<SourceRange> rename_ranges;
};

struct RewardItem {
  bool transition = false;
  std::string action;  // for transition items
  ExprPtr guard;
  ExprPtr value;
  SourceRange range;
};

struct RewardStruct {
  std::string name;  // may be ""
  std::vector<RewardItem> items;
  SourceRange range;
};

struct Observable {
  std::string name;  // variable name, or the name of `observable "o" = e;`
  ExprPtr value;     // null for a plain variable in `observables ... endobservables`
  SourceRange range;
};

struct Program {
  ModelType type = ModelType::Unspecified;
  SourceRange type_range;
  std::vector<ConstDecl> constants;
  std::vector<FormulaDecl> formulas;
  std::vector<LabelDecl> labels;
  std::vector<VarDecl> globals;
  std::vector<Module> modules;
  std::vector<RewardStruct> rewards;
  std::vector<Observable> observables;
  bool has_observables = false;
  ExprPtr init;  // init ... endinit
  SourceRange init_range;
  bool has_system = false;
  SourceRange system_range;
  /// Decimal literals with more significant digits than a double holds (see
  /// literal_exceeds_double): only exact mode keeps their value.
  std::vector<SourceRange> long_literals;
};

/// One property of a properties file.
struct Property {
  std::string name;  // "" if unnamed
  ExprPtr expr;
  SourceRange range;
  std::string text;  // the source text of the property
};

struct PropertiesFile {
  std::vector<ConstDecl> constants;
  std::vector<LabelDecl> labels;
  std::vector<FormulaDecl> formulas;
  std::vector<Property> properties;
  std::vector<SourceRange> long_literals;  // as in Program
};

}  // namespace recur::lang::ast
