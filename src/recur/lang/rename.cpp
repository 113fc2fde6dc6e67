#include "recur/lang/rename.h"

#include <functional>
#include <set>

#include "recur/base/edit_distance.h"

namespace recur::lang {

namespace {

struct Cycle {};

ast::ExprPtr expand(const ast::ExprPtr& e, const std::map<std::string, ast::ExprPtr>& formulas,
                    std::vector<std::string>& stack, Diagnostics& diags) {
  if (!e) return nullptr;
  if (e->kind == ast::ExprKind::Ident) {
    auto it = formulas.find(e->name);
    if (it == formulas.end()) return e;
    for (const auto& s : stack)
      if (s == e->name) {
        diags.error(e->range, "formula '" + e->name + "' is defined in terms of itself");
        throw Cycle{};
      }
    stack.push_back(e->name);
    ast::ExprPtr body = expand(it->second, formulas, stack, diags);
    stack.pop_back();
    return body;
  }
  bool changed = false;
  std::vector<ast::ExprPtr> args;
  for (const auto& a : e->args) {
    args.push_back(expand(a, formulas, stack, diags));
    changed |= args.back() != a;
  }
  ast::ExprPtr lo = expand(e->time.lower, formulas, stack, diags);
  ast::ExprPtr hi = expand(e->time.upper, formulas, stack, diags);
  ast::ExprPtr bound = expand(e->bound, formulas, stack, diags);
  changed |= lo != e->time.lower || hi != e->time.upper || bound != e->bound;
  if (!changed) return e;
  auto c = std::make_shared<ast::Expr>(*e);
  c->args = std::move(args);
  c->time.lower = lo;
  c->time.upper = hi;
  c->bound = bound;
  return c;
}

ast::ExprPtr rename_expr(const ast::ExprPtr& e, const std::map<std::string, std::string>& m) {
  if (!e) return nullptr;
  auto c = std::make_shared<ast::Expr>(*e);
  if (c->kind == ast::ExprKind::Ident) {
    auto it = m.find(c->name);
    if (it != m.end()) c->name = it->second;
  }
  for (auto& a : c->args) a = rename_expr(a, m);
  c->time.lower = rename_expr(e->time.lower, m);
  c->time.upper = rename_expr(e->time.upper, m);
  c->bound = rename_expr(e->bound, m);
  return c;
}

std::string renamed(const std::string& name, const std::map<std::string, std::string>& m) {
  auto it = m.find(name);
  return it == m.end() ? name : it->second;
}

}  // namespace

ast::ExprPtr expand_formulas(const ast::ExprPtr& e,
                             const std::map<std::string, ast::ExprPtr>& formulas,
                             Diagnostics& diags) {
  std::vector<std::string> stack;
  try {
    return expand(e, formulas, stack, diags);
  } catch (Cycle&) {
    return e;
  }
}

void expand_formula_bodies(std::map<std::string, ast::ExprPtr>& formulas,
                           const std::map<std::string, SourceRange>& where, Diagnostics& diags) {
  std::map<std::string, ast::ExprPtr> out;
  for (const auto& [name, body] : formulas) {
    std::vector<std::string> stack{name};
    try {
      out[name] = expand(body, formulas, stack, diags);
    } catch (Cycle&) {
      out[name] = body;
    }
  }
  (void)where;
  formulas = std::move(out);
}

void rename_modules(std::vector<ast::Module>& modules, Diagnostics& diags) {
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < modules.size(); ++i)
    if (modules[i].rename_of.empty()) index[modules[i].name] = i;
  std::vector<std::string> names;
  names.reserve(index.size());
  for (auto& [k, v] : index) names.push_back(k);
  for (auto& m : modules) {
    if (m.rename_of.empty()) continue;
    auto it = index.find(m.rename_of);
    if (it == index.end()) {
      diags.error(m.range, "module '" + m.name + "' renames unknown module '" + m.rename_of + "'" +
                               did_you_mean(m.rename_of, names));
      continue;
    }
    const ast::Module& base = modules[it->second];
    std::map<std::string, std::string> map;
    for (size_t k = 0; k < m.renames.size(); ++k) {
      if (!map.emplace(m.renames[k].first, m.renames[k].second).second)
        diags.error(m.rename_ranges[k], "'" + m.renames[k].first + "' is renamed twice");
    }
    // Every variable of the base must be renamed, or the two modules would share it.
    for (const auto& v : base.vars)
      if (!map.count(v.name))
        diags.error(m.range, "module '" + m.name + "' must rename variable '" + v.name +
                                 "' of module '" + base.name + "'");
    ast::Module copy;
    copy.name = m.name;
    copy.range = m.range;
    for (const auto& v : base.vars) {
      ast::VarDecl nv = v;
      nv.name = renamed(v.name, map);
      nv.low = rename_expr(v.low, map);
      nv.high = rename_expr(v.high, map);
      nv.init = rename_expr(v.init, map);
      copy.vars.push_back(std::move(nv));
    }
    for (const auto& c : base.commands) {
      ast::Command nc = c;
      nc.action = renamed(c.action, map);
      nc.guard = rename_expr(c.guard, map);
      for (auto& u : nc.updates) {
        u.prob = rename_expr(u.prob, map);
        for (auto& a : u.assignments) {
          a.var = renamed(a.var, map);
          a.value = rename_expr(a.value, map);
        }
      }
      copy.commands.push_back(std::move(nc));
    }
    m = std::move(copy);
  }
}

}  // namespace recur::lang
