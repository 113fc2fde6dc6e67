#include "recur/lang/rename.h"

#include <algorithm>
#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "recur/base/edit_distance.h"

namespace recur::lang {

namespace {

struct Cycle {};

// Formulas are substituted where they are used, so `formula f0 = f1+f1; ... f23 = x;` means an
// expression of 2^24 nodes: PRISM's semantics, but not a model anyone can build. Expansion
// shares every subexpression (each formula body and each node is expanded once: linear time
// and memory, also for a chain of thousands of formulas), and an expression whose tree would
// exceed kMaxNodes is refused with a located error before anything walks it as a tree.
constexpr uint64_t kMaxNodes = uint64_t{1} << 20;
constexpr size_t kMaxDepth = 10000;  // formulas defined in terms of formulas, nested

class Expander {
 public:
  Expander(const std::map<std::string, ast::ExprPtr>& formulas, Diagnostics& diags)
      : formulas_(formulas), diags_(diags) {}

  ast::ExprPtr expand(const ast::ExprPtr& e) {
    if (!e) return nullptr;
    if (auto it = done_.find(e.get()); it != done_.end()) return it->second;
    ast::ExprPtr out = expand_node(e);
    done_.emplace(e.get(), out);
    return out;
  }

  /// The expanded body of formula `name` (expanded once).
  ast::ExprPtr formula(const std::string& name, SourceRange use) {
    if (auto it = bodies_.find(name); it != bodies_.end()) return it->second;
    if (active_.count(name)) {
      diags_.error(use, "formula '" + name + "' is defined in terms of itself");
      throw Cycle{};
    }
    if (active_.size() >= kMaxDepth) {
      diags_.error(use, "formula '" + name + "' is nested more than " +
                            std::to_string(kMaxDepth) +
                            " formulas deep (formulas defined in terms of formulas)");
      throw Cycle{};
    }
    active_.insert(name);
    ast::ExprPtr body;
    try {
      body = expand(formulas_.at(name));
    } catch (Cycle&) {
      active_.erase(name);
      throw;
    }
    active_.erase(name);
    bodies_.emplace(name, body);
    return body;
  }

  /// Nodes of `e` counted as a tree (shared subexpressions as often as they occur), saturated
  /// just above kMaxNodes.
  uint64_t tree_size(const ast::ExprPtr& e) {
    if (!e) return 0;
    if (auto it = sizes_.find(e.get()); it != sizes_.end()) return it->second;
    uint64_t n = 1;
    auto add = [&](const ast::ExprPtr& x) { n = std::min(kMaxNodes + 1, n + tree_size(x)); };
    for (const auto& a : e->args) add(a);
    add(e->time.lower);
    add(e->time.upper);
    add(e->bound);
    sizes_.emplace(e.get(), n);
    return n;
  }

 private:
  ast::ExprPtr expand_node(const ast::ExprPtr& e) {
    if (e->kind == ast::ExprKind::Ident && formulas_.count(e->name)) return formula(e->name, e->range);
    bool changed = false;
    std::vector<ast::ExprPtr> args;
    args.reserve(e->args.size());
    for (const auto& a : e->args) {
      args.push_back(expand(a));
      changed |= args.back() != a;
    }
    ast::ExprPtr lo = expand(e->time.lower);
    ast::ExprPtr hi = expand(e->time.upper);
    ast::ExprPtr bound = expand(e->bound);
    changed |= lo != e->time.lower || hi != e->time.upper || bound != e->bound;
    if (!changed) return e;
    auto c = std::make_shared<ast::Expr>(*e);
    c->args = std::move(args);
    c->time.lower = lo;
    c->time.upper = hi;
    c->bound = bound;
    return c;
  }

  const std::map<std::string, ast::ExprPtr>& formulas_;
  Diagnostics& diags_;
  std::unordered_map<const ast::Expr*, ast::ExprPtr> done_;
  std::unordered_map<std::string, ast::ExprPtr> bodies_;
  std::unordered_set<std::string> active_;
  std::unordered_map<const ast::Expr*, uint64_t> sizes_;
};

bool too_big(Expander& x, const ast::ExprPtr& e, SourceRange where, const std::string& what,
             Diagnostics& diags) {
  if (x.tree_size(e) <= kMaxNodes) return false;
  diags.error(where, what + " expands to more than " + std::to_string(kMaxNodes) +
                         " operations once its formulas are substituted (formulas are copied "
                         "where they are used; use each formula fewer times)");
  return true;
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
  if (!e) return nullptr;
  Expander x(formulas, diags);
  try {
    ast::ExprPtr out = x.expand(e);
    if (too_big(x, out, e->range, "this expression", diags)) return e;
    return out;
  } catch (Cycle&) {
    return e;
  }
}

void expand_formula_bodies(std::map<std::string, ast::ExprPtr>& formulas,
                           const std::map<std::string, SourceRange>& where, Diagnostics& diags) {
  Expander x(formulas, diags);
  std::map<std::string, ast::ExprPtr> out;
  for (const auto& [name, body] : formulas) {
    try {
      out[name] = x.formula(name, body ? body->range : SourceRange{});
    } catch (Cycle&) {
      out[name] = body;
      continue;
    }
    const auto w = where.find(name);
    if (too_big(x, out[name], w != where.end() ? w->second : body->range,
                "formula '" + name + "'", diags))
      out[name] = body;
  }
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
