// The checking passes, in PRISM's order: expand formulas, rename modules, evaluate constants,
// then resolve names and type-check while compiling every expression, and finally the
// model-type rules. Each step adds located diagnostics and carries on, so one run reports as
// many errors as it can.
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <functional>
#include <optional>
#include <set>

#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/lang/program.h"
#include "recur/lang/rename.h"

namespace recur::lang {

namespace {

using ast::Type;

void collect_idents(const ast::ExprPtr& e, std::vector<const ast::Expr*>& out) {
  if (!e) return;
  if (e->kind == ast::ExprKind::Ident) out.push_back(e.get());
  for (const auto& a : e->args) collect_idents(a, out);
  collect_idents(e->time.lower, out);
  collect_idents(e->time.upper, out);
  collect_idents(e->bound, out);
}

void expand_module(ast::Module& m, const std::map<std::string, ast::ExprPtr>& f, Diagnostics& d) {
  for (auto& v : m.vars) {
    v.low = expand_formulas(v.low, f, d);
    v.high = expand_formulas(v.high, f, d);
    v.init = expand_formulas(v.init, f, d);
  }
  for (auto& c : m.commands) {
    c.guard = expand_formulas(c.guard, f, d);
    for (auto& u : c.updates) {
      u.prob = expand_formulas(u.prob, f, d);
      for (auto& a : u.assignments) a.value = expand_formulas(a.value, f, d);
    }
  }
}

// The variable and values of `v = c`, `c = v`, a bool `v`, `!v`, or a disjunction of such over
// one variable; nothing otherwise.
std::optional<GuardConstraint> equality_constraint(const ast::ExprPtr& e, const CheckedProgram& prog) {
  auto constant = [&](const ast::ExprPtr& x) -> std::optional<int64_t> {
    if (x->kind == ast::ExprKind::Int) return x->int_value;
    if (x->kind == ast::ExprKind::Bool) return x->bool_value ? 1 : 0;
    if (x->kind == ast::ExprKind::Ident) {
      auto it = prog.constants.find(x->name);
      if (it != prog.constants.end() && it->second.type != Type::Double) return it->second.i;
    }
    return std::nullopt;
  };
  auto variable = [&](const ast::ExprPtr& x) -> std::optional<uint32_t> {
    if (x->kind != ast::ExprKind::Ident) return std::nullopt;
    auto it = prog.variable_refs.find(x->name);
    if (it == prog.variable_refs.end()) return std::nullopt;
    return it->second.index;
  };
  if (e->kind == ast::ExprKind::Ident) {
    auto v = variable(e);
    if (v && prog.vars[*v].type == Type::Bool) return GuardConstraint{*v, {1}};
    return std::nullopt;
  }
  if (e->kind == ast::ExprKind::Unary && e->op == ast::Op::Not) {
    auto v = variable(e->args[0]);
    if (v && prog.vars[*v].type == Type::Bool) return GuardConstraint{*v, {0}};
    return std::nullopt;
  }
  if (e->kind != ast::ExprKind::Binary) return std::nullopt;
  if (e->op == ast::Op::Eq) {
    auto v = variable(e->args[0]);
    auto c = constant(e->args[1]);
    if (!v || !c) {
      v = variable(e->args[1]);
      c = constant(e->args[0]);
    }
    if (v && c) return GuardConstraint{*v, {static_cast<int32_t>(*c)}};
    return std::nullopt;
  }
  if (e->op == ast::Op::Or) {
    auto a = equality_constraint(e->args[0], prog);
    auto b = equality_constraint(e->args[1], prog);
    if (!a || !b || a->var != b->var) return std::nullopt;
    a->values.insert(a->values.end(), b->values.begin(), b->values.end());
    return a;
  }
  return std::nullopt;
}

void collect_constraints(const ast::ExprPtr& e, const CheckedProgram& prog,
                         std::vector<GuardConstraint>& out) {
  if (e->kind == ast::ExprKind::Binary && e->op == ast::Op::And) {
    collect_constraints(e->args[0], prog, out);
    collect_constraints(e->args[1], prog, out);
    return;
  }
  if (auto c = equality_constraint(e, prog)) out.push_back(std::move(*c));
}

}  // namespace

std::optional<Value> parse_override(const std::string& text, Type type) {
  if (type == Type::Bool) {
    if (text == "true") return Value::of_bool(true);
    if (text == "false") return Value::of_bool(false);
    return std::nullopt;
  }
  char* end = nullptr;
  if (type == Type::Int) {
    errno = 0;
    long long v = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0') return std::nullopt;
    if (errno == ERANGE || v < INT32_MIN || v > INT32_MAX)
      return std::nullopt;  // PRISM ints are 32-bit
    return Value::of_int(v);
  }
  double d = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') return Value::of_double(d);
  // A fraction (PRISM accepts -const p=1/3): the double nearest to it.
  if (auto q = Rational::parse(text)) return Value::of_double(q->to_double());
  return std::nullopt;
}

void evaluate_constants(const std::vector<ast::ConstDecl>& decls,
                        const ConstantOverrides& overrides, std::map<std::string, Value>& constants,
                        const std::map<std::string, ast::ExprPtr>* formulas, Diagnostics& diags,
                        std::vector<std::string>& undefined,
                        std::map<std::string, Rational>* exact_constants) {
  std::map<std::string, const ast::ConstDecl*> by_name;
  for (const auto& c : decls) by_name[c.name] = &c;
  std::set<std::string> visiting, failed;
  std::map<std::string, std::string> forbidden;
  std::function<void(const ast::ConstDecl&)> eval = [&](const ast::ConstDecl& c) {
    if (constants.count(c.name) || failed.count(c.name) || forbidden.count(c.name)) return;
    auto ov = overrides.find(c.name);
    if (ov != overrides.end()) {
      auto v = parse_override(ov->second, c.type);
      if (!v) {
        diags.error(c.range, "--const " + c.name + "=" + ov->second + ": not a valid " +
                                 ast::type_name(c.type) + " value");
        failed.insert(c.name);
        return;
      }
      if (c.type == Type::Double && v->type == Type::Int) v = Value::of_double(static_cast<double>(v->i));
      constants[c.name] = *v;
      if (exact_constants && c.type == Type::Double) {
        auto q = Rational::parse(ov->second);
        if (!q) {
          diags.error(c.range, "--const " + c.name + "=" + ov->second +
                                   ": not a finite number or fraction (exact mode)");
          failed.insert(c.name);
          return;
        }
        (*exact_constants)[c.name] = *q;
      }
      return;
    }
    if (!c.value) {
      undefined.push_back(c.name);
      forbidden[c.name] = "constant '" + c.name + "' is undefined (give its value with --const " +
                          c.name + "=...)";
      return;
    }
    visiting.insert(c.name);
    std::vector<const ast::Expr*> ids;
    collect_idents(c.value, ids);
    for (const ast::Expr* id : ids) {
      auto it = by_name.find(id->name);
      if (it == by_name.end()) continue;
      if (visiting.count(id->name)) {
        diags.error(id->range, "constant '" + c.name + "' depends on itself");
        failed.insert(c.name);
        visiting.erase(c.name);
        return;
      }
      eval(*it->second);
    }
    visiting.erase(c.name);
    Scope s;
    s.constants = &constants;
    s.formulas = formulas;
    s.forbidden = &forbidden;
    const Type want = c.type == Type::Double ? Type::Double : c.type;
    const std::string what = "the value of constant '" + c.name + "'";
    if (exact_constants) {
      s.exact = true;
      s.exact_constants = exact_constants;
      auto x = evaluate_constant_exact(c.value, s, diags, want, what.c_str());
      if (!x) {
        failed.insert(c.name);
        return;
      }
      constants[c.name] = x->to_value();
      if (c.type == Type::Double) (*exact_constants)[c.name] = x->q;
      return;
    }
    auto v = evaluate_constant(c.value, s, diags, want, what.c_str());
    if (!v) {
      failed.insert(c.name);
      return;
    }
    constants[c.name] = *v;
  };
  for (const auto& c : decls) {
    if (constants.count(c.name) && !std::count(undefined.begin(), undefined.end(), c.name)) {
      // Already defined (e.g. by the model when evaluating a properties file).
    }
    eval(c);
  }
}

Scope CheckedProgram::scope() const {
  Scope s;
  s.constants = &constants;
  s.formulas = &formulas;
  s.variables = &variable_refs;
  s.exact = exact;
  s.exact_constants = exact ? &exact_constants : nullptr;
  return s;
}

int CheckedProgram::label_index(const std::string& name) const {
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i].first == name) return static_cast<int>(i);
  return -1;
}

CheckResult<CheckedProgram> check_program(const ast::Program& input, const SourceFile& file,
                                          const ConstantOverrides& overrides, bool exact) {
  CheckResult<CheckedProgram> result;
  Diagnostics& diags = result.diags;
  auto prog = std::make_shared<CheckedProgram>();
  prog->file_name = file.name;
  prog->source = std::make_shared<SourceFile>(file);
  ast::Program p = input;

  switch (p.type) {
    case ast::ModelType::Ctmc: throw Error::unsupported("model type ctmc (recur handles dtmc, mdp and pomdp)");
    case ast::ModelType::Pta: throw Error::unsupported("model type pta (recur handles dtmc, mdp and pomdp)");
    case ast::ModelType::Unspecified: p.type = ast::ModelType::Mdp; break;  // PRISM's default
    default: break;
  }
  if (p.has_system) throw Error::unsupported("system ... endsystem (process-algebra composition)");
  prog->type = p.type;

  // Duplicate names across constants, formulas, variables and modules.
  std::map<std::string, SourceRange> names;
  auto declare = [&](const std::string& n, SourceRange r, const char* what) {
    if (!names.emplace(n, r).second)
      diags.error(r, std::string("duplicate ") + what + " '" + n + "' (already declared)");
  };
  for (const auto& c : p.constants) declare(c.name, c.range, "constant");
  for (const auto& f : p.formulas) declare(f.name, f.range, "formula");
  for (const auto& v : p.globals) declare(v.name, v.range, "variable");
  for (const auto& m : p.modules)
    for (const auto& v : m.vars) declare(v.name, v.range, "variable");
  {
    std::set<std::string> mods, labels;
    for (const auto& m : p.modules)
      if (!mods.insert(m.name).second) diags.error(m.range, "duplicate module '" + m.name + "'");
    for (const auto& l : p.labels)
      if (!labels.insert(l.name).second) diags.error(l.range, "duplicate label \"" + l.name + "\"");
  }

  // Pass 1: formulas, expanded into each other and into the modules.
  std::map<std::string, SourceRange> formula_where;
  for (const auto& f : p.formulas) {
    prog->formulas[f.name] = f.value;
    formula_where[f.name] = f.range;
  }
  expand_formula_bodies(prog->formulas, formula_where, diags);
  for (auto& m : p.modules)
    if (m.rename_of.empty()) expand_module(m, prog->formulas, diags);
  for (auto& v : p.globals) {
    v.low = expand_formulas(v.low, prog->formulas, diags);
    v.high = expand_formulas(v.high, prog->formulas, diags);
    v.init = expand_formulas(v.init, prog->formulas, diags);
  }
  // Pass 2: module renaming.
  rename_modules(p.modules, diags);
  for (const auto& m : p.modules)
    for (const auto& v : m.vars)
      if (!names.count(v.name)) declare(v.name, v.range, "variable");

  // Pass 3: constants.
  prog->exact = exact;
  evaluate_constants(p.constants, overrides, prog->constants, &prog->formulas, diags,
                     prog->undefined_constants, exact ? &prog->exact_constants : nullptr);
  std::map<std::string, std::string> forbidden;
  for (const auto& u : prog->undefined_constants)
    forbidden[u] = "constant '" + u + "' is undefined (give its value with --const " + u + "=...)";

  Scope const_scope;
  const_scope.constants = &prog->constants;
  const_scope.forbidden = &forbidden;
  const_scope.exact = exact;
  const_scope.exact_constants = exact ? &prog->exact_constants : nullptr;

  // Pass 4: variables.
  auto add_var = [&](const ast::VarDecl& v, int module) {
    if (v.unbounded) throw Error::unsupported("unbounded integer variable '" + v.name + "'");
    if (v.clock) throw Error::unsupported("clock variable '" + v.name + "'");
    Variable var;
    var.name = v.name;
    var.type = v.type;
    var.module = module;
    var.range = v.range;
    if (v.type == Type::Int) {
      auto lo = evaluate_constant(v.low, const_scope, diags, Type::Int, "a variable bound");
      auto hi = evaluate_constant(v.high, const_scope, diags, Type::Int, "a variable bound");
      if (!lo || !hi) return;
      if (lo->i > hi->i) {
        diags.error(v.range, "variable '" + v.name + "' has an empty range [" +
                                 std::to_string(lo->i) + ".." + std::to_string(hi->i) + "]");
        return;
      }
      var.low = static_cast<int32_t>(lo->i);
      var.high = static_cast<int32_t>(hi->i);
      var.init = var.low;
    } else {
      var.low = 0;
      var.high = 1;
      var.init = 0;
    }
    if (v.init) {
      if (p.init) diags.error(v.init->range, "variable '" + v.name +
                                                 "' has an initial value, but the model has an "
                                                 "init ... endinit block");
      auto iv = evaluate_constant(v.init, const_scope, diags, v.type, "an initial value");
      if (iv) {
        if (iv->i < var.low || iv->i > var.high)
          diags.error(v.init->range, "initial value " + std::to_string(iv->i) + " of variable '" +
                                         v.name + "' is outside its range [" +
                                         std::to_string(var.low) + ".." + std::to_string(var.high) + "]");
        var.init = static_cast<int32_t>(iv->i);
      }
    }
    prog->variable_refs[var.name] = {static_cast<uint32_t>(prog->vars.size()), var.type};
    prog->vars.push_back(var);
  };
  for (const auto& v : p.globals) add_var(v, -1);
  for (size_t m = 0; m < p.modules.size(); ++m) {
    prog->module_names.push_back(p.modules[m].name);
    for (const auto& v : p.modules[m].vars) add_var(v, static_cast<int>(m));
  }

  // Pass 5: actions and commands.
  std::map<std::string, uint32_t> action_ids;
  for (const auto& m : p.modules)
    for (const auto& c : m.commands)
      if (!c.action.empty() && !action_ids.count(c.action)) {
        action_ids[c.action] = static_cast<uint32_t>(prog->action_names.size());
        prog->action_names.push_back(c.action);
      }
  // Reward items may name actions no module has; they simply never fire.
  prog->alphabet.assign(p.modules.size(), std::vector<bool>(prog->action_names.size(), false));
  Scope scope;
  scope.constants = &prog->constants;
  scope.variables = &prog->variable_refs;
  scope.forbidden = &forbidden;
  scope.exact = exact;
  scope.exact_constants = exact ? &prog->exact_constants : nullptr;
  std::vector<std::string> var_names;
  for (const auto& v : prog->vars) var_names.push_back(v.name);
  for (size_t m = 0; m < p.modules.size(); ++m) {
    for (const auto& c : p.modules[m].commands) {
      CompiledCommand cc;
      cc.module = static_cast<uint32_t>(m);
      cc.range = c.range;
      cc.action = c.action.empty() ? 0 : action_ids[c.action];
      if (cc.action) prog->alphabet[m][cc.action] = true;
      auto g = compile(c.guard, scope, diags, Type::Bool, "a guard");
      if (g) cc.guard = *g;
      collect_constraints(c.guard, *prog, cc.constraints);
      for (const auto& u : c.updates) {
        CompiledUpdate cu;
        cu.range = u.range;
        if (u.prob) {
          auto pr = compile(u.prob, scope, diags, Type::Double, "an update probability");
          if (pr) cu.prob = *pr;
        }
        std::set<std::string> assigned;
        for (const auto& a : u.assignments) {
          auto it = prog->variable_refs.find(a.var);
          if (it == prog->variable_refs.end()) {
            diags.error(a.range, "update of unknown variable '" + a.var + "'" + did_you_mean(a.var, var_names));
            continue;
          }
          if (!assigned.insert(a.var).second)
            diags.error(a.range, "variable '" + a.var + "' is assigned twice in one update");
          const Variable& var = prog->vars[it->second.index];
          if (var.module >= 0 && var.module != static_cast<int>(m))
            diags.error(a.range, "module '" + p.modules[m].name + "' updates variable '" + a.var +
                                     "' of module '" + p.modules[static_cast<size_t>(var.module)].name + "'");
          if (var.module < 0 && cc.action != 0)
            diags.error(a.range, "global variable '" + a.var +
                                     "' is updated by a synchronised command [" + c.action + "]");
          auto val = compile(a.value, scope, diags, var.type,
                             ("the value assigned to '" + a.var + "'").c_str());
          if (val) cu.assignments.push_back({it->second.index, *val, a.range});
        }
        cc.updates.push_back(std::move(cu));
      }
      prog->commands.push_back(std::move(cc));
    }
  }
  prog->commands_by_action.assign(prog->action_names.size(), {});
  for (uint32_t i = 0; i < prog->commands.size(); ++i)
    prog->commands_by_action[prog->commands[i].action].push_back(i);

  // Pass 6: labels, rewards, init, observables.
  for (const auto& l : p.labels) {
    auto e = expand_formulas(l.value, prog->formulas, diags);
    prog->label_exprs[l.name] = e;
    auto c = compile(e, scope, diags, Type::Bool, ("label \"" + l.name + "\"").c_str());
    if (c) prog->labels.emplace_back(l.name, *c);
  }
  {
    std::set<std::string> reward_names;
    for (const auto& r : p.rewards) {
      if (!r.name.empty() && !reward_names.insert(r.name).second)
        diags.error(r.range, "duplicate reward structure \"" + r.name + "\"");
      CompiledRewardStruct cr;
      cr.name = r.name;
      for (const auto& item : r.items) {
        CompiledRewardItem ci;
        ci.transition = item.transition;
        ci.range = item.range;
        if (item.transition) {
          if (item.action.empty()) {
            ci.action = 0;
          } else {
            auto it = action_ids.find(item.action);
            ci.action = it == action_ids.end() ? UINT32_MAX : it->second;
          }
          cr.has_transition_items = true;
        } else {
          cr.has_state_items = true;
        }
        auto g = compile(expand_formulas(item.guard, prog->formulas, diags), scope, diags, Type::Bool, "a reward guard");
        auto v = compile(expand_formulas(item.value, prog->formulas, diags), scope, diags, Type::Double, "a reward value");
        if (g && v) {
          ci.guard = *g;
          ci.value = *v;
          cr.items.push_back(std::move(ci));
        }
      }
      prog->rewards.push_back(std::move(cr));
    }
  }
  if (p.init) {
    prog->has_init_block = true;
    auto c = compile(expand_formulas(p.init, prog->formulas, diags), scope, diags, Type::Bool,
                     "the init block");
    if (c) prog->init = *c;
  }
  if (p.has_observables && p.type != ast::ModelType::Pomdp)
    diags.error(p.observables.empty() ? p.type_range : p.observables.front().range,
                "observables are only allowed in a pomdp");
  if (p.type == ast::ModelType::Pomdp) {
    if (!p.has_observables) diags.error(p.type_range, "a pomdp needs an 'observables ... endobservables' list");
    for (const auto& o : p.observables) {
      ast::ExprPtr e = o.value ? expand_formulas(o.value, prog->formulas, diags) : ast::make_ident(o.name, o.range);
      if (!o.value && !prog->variable_refs.count(o.name)) {
        diags.error(o.range, "observable '" + o.name + "' is not a variable" + did_you_mean(o.name, var_names));
        continue;
      }
      auto c = compile(e, scope, diags, Type::Unknown, "an observable");
      if (c) {
        prog->observable_names.push_back(o.name);
        prog->observables.push_back(*c);
        // PRISM makes a named boolean observable available as a label too.
        if (o.value && c->type() == Type::Bool && prog->label_index(o.name) < 0) {
          prog->labels.emplace_back(o.name, *c);
          prog->label_exprs[o.name] = e;
        }
      }
    }
  }
  if (p.modules.empty()) diags.error({0, 0}, "the model has no modules");
  if (!diags.has_errors()) result.value = std::move(prog);
  return result;
}

}  // namespace recur::lang
