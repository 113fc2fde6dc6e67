#include "recur/logic/session.h"

#include <set>

#include "recur/base/error.h"
#include "recur/lang/parser.h"
#include "recur/lang/rename.h"
#include "recur/logic/exact_checker.h"

namespace recur::logic {

lang::ConstantOverrides parse_constants(const std::string& text) {
  lang::ConstantOverrides out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t comma = text.find(',', pos);
    std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    pos = comma == std::string::npos ? text.size() : comma + 1;
    if (item.empty()) continue;
    size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw Error::usage("error: --const: expected name=value, found \"" + item + "\"");
    out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

LoadedModel load_model(const SourceFile& src, const std::string& constants,
                       const EngineOptions& opts) {
  LoadedModel lm;
  lm.constants = parse_constants(constants);
  auto parsed = lang::parse_program(src);
  if (!parsed.value) throw Error::input(parsed.diags.render_all(src));
  lm.exact = opts.exact;
  if (!lm.exact && !parsed.value->long_literals.empty()) {
    // Rounding such a literal to a double would change the model (1/3 = 0.333333333333333333
    // would hold); exact arithmetic keeps it, so recur switches rather than refuses.
    Diagnostic d{Severity::Warning, parsed.value->long_literals.front(),
                 "this decimal literal has more digits than a double holds: checking in exact "
                 "rational arithmetic (as with --exact)"};
    lm.warnings.push_back(render(src, d));
    lm.exact = true;
  }
  auto checked = lang::check_program(*parsed.value, src, lm.constants, lm.exact);
  if (!checked.value) throw Error::input(checked.diags.render_all(src));
  for (const auto& d : checked.diags.all())
    if (d.severity == Severity::Warning) lm.warnings.push_back(render(src, d));
  // A constant given with --const that the model does not declare may belong to the
  // properties; that is checked there.
  lm.program = checked.value;
  model::build::BuildOptions bo;
  bo.fix_deadlocks = opts.fix_deadlocks;
  bo.max_states = opts.max_states;
  bo.memory_limit = opts.memory_limit;
  bo.timeout_seconds = opts.timeout_seconds;
  bo.progress = opts.progress;
  bo.exact = lm.exact;
  if (lm.exact && lm.program->type != lang::ast::ModelType::Dtmc &&
      lm.program->type != lang::ast::ModelType::Mdp)
    throw Error::unsupported("exact mode for models other than DTMCs and MDPs (POMDPs)");
  auto built = model::build::build_model(*lm.program, bo);
  lm.model = std::move(built.model);
  lm.stats = built.stats;
  lm.discovery_order = std::move(built.discovery_order);
  lm.exact_model = std::move(built.exact);
  for (auto& w : built.warnings) lm.warnings.push_back(std::move(w));
  return lm;
}

PropertyList parse_property_list(const LoadedModel& lm, const SourceFile& props,
                                 const std::string& constants) {
  PropertyList list;
  auto parsed = lang::parse_properties(props);
  if (!parsed.value) throw Error::input(parsed.diags.render_all(props));
  const lang::CheckedProgram& prog = *lm.program;
  PropertyContext& ctx = list.context;
  ctx.source = std::make_shared<SourceFile>(props);
  ctx.constants = prog.constants;
  ctx.exact_constants = prog.exact_constants;
  Diagnostics diags;
  std::map<std::string, lang::ast::ExprPtr> formulas = prog.formulas;
  for (const auto& f : parsed.value->formulas) formulas[f.name] = f.value;
  std::vector<std::string> undefined;
  auto overrides = parse_constants(constants);
  for (const auto& c : parsed.value->constants)
    if (prog.constants.count(c.name) || prog.variable_refs.count(c.name))
      diags.error(c.range, "constant '" + c.name + "' is already defined in the model");
  lang::evaluate_constants(parsed.value->constants, overrides, ctx.constants, &formulas, diags,
                           undefined, lm.exact ? &ctx.exact_constants : nullptr);
  for (const auto& u : prog.undefined_constants)
    ctx.undefined[u] = "constant '" + u + "' is undefined (give its value with --const " + u + "=...)";
  for (const auto& u : undefined)
    ctx.undefined[u] = "constant '" + u + "' is undefined (give its value with --const " + u + "=...)";
  for (const auto& f : parsed.value->formulas) ctx.formulas[f.name] = f.value;
  for (const auto& l : parsed.value->labels) {
    if (ctx.labels.count(l.name) || prog.label_index(l.name) >= 0)
      diags.error(l.range, "duplicate label \"" + l.name + "\"");
    ctx.labels[l.name] = l.value;
  }
  for (const auto& p : parsed.value->properties)
    if (!p.name.empty()) {
      if (ctx.properties.count(p.name)) diags.error(p.range, "duplicate property name \"" + p.name + "\"");
      ctx.properties[p.name] = p.expr;
    }
  if (diags.has_errors()) throw Error::input(diags.render_all(props));
  list.properties = parsed.value->properties;
  return list;
}

PropertyResult check_one(const LoadedModel& lm, const PropertyList& list, size_t index,
                         const EngineOptions& opts) {
  const auto& p = list.properties.at(index);
  if (lm.exact) {
    PropertyResult r =
        check_property_exact(lm.model, *lm.exact_model, *lm.program, list.context, p.expr, opts);
    r.name = p.name;
    r.text = p.text;
    return r;
  }
  PropertyResult r = check_property(lm.model, *lm.program, list.context, p.expr, opts,
                                    lm.discovery_order);
  r.name = p.name;
  r.text = p.text;
  return r;
}

std::vector<PropertyResult> check_properties(const LoadedModel& lm, const SourceFile& props,
                                             const EngineOptions& opts,
                                             const std::vector<int>& only) {
  // The --const values given to load_model also define the properties file's constants.
  std::string consts;
  for (const auto& [name, value] : lm.constants) consts += (consts.empty() ? "" : ",") + name + "=" + value;
  PropertyList list = parse_property_list(lm, props, consts);
  std::vector<PropertyResult> out;
  std::vector<size_t> which;
  if (only.empty()) {
    for (size_t i = 0; i < list.properties.size(); ++i) which.push_back(i);
  } else {
    for (int k : only) {
      if (k < 1 || static_cast<size_t>(k) > list.properties.size())
        throw Error::usage("error: --property " + std::to_string(k) + ": the file has " +
                           std::to_string(list.properties.size()) + " properties");
      which.push_back(static_cast<size_t>(k - 1));
    }
  }
  out.reserve(out.size() + which.size());
  for (size_t i : which) out.push_back(check_one(lm, list, i, opts));
  return out;
}

}  // namespace recur::logic
