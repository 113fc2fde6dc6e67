#include "recur/logic/session.h"

#include <algorithm>
#include <set>

#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/lang/parser.h"
#include "recur/lang/rename.h"
#include "recur/logic/exact_checker.h"

namespace recur::logic {

lang::ConstantOverrides parse_constants(const std::string& text) {
  lang::ConstantOverrides out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t comma = text.find(',', pos);
    std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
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
  lm.source = std::make_shared<SourceFile>(src);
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
    ctx.undefined[u] =
        "constant '" + u + "' is undefined (give its value with --const " + u + "=...)";
  for (const auto& u : undefined)
    ctx.undefined[u] =
        "constant '" + u + "' is undefined (give its value with --const " + u + "=...)";
  for (const auto& f : parsed.value->formulas) ctx.formulas[f.name] = f.value;
  for (const auto& l : parsed.value->labels) {
    if (ctx.labels.count(l.name) || prog.label_index(l.name) >= 0)
      diags.error(l.range, "duplicate label \"" + l.name + "\"");
    ctx.labels[l.name] = l.value;
  }
  for (const auto& p : parsed.value->properties)
    if (!p.name.empty()) {
      if (ctx.properties.count(p.name))
        diags.error(p.range, "duplicate property name \"" + p.name + "\"");
      ctx.properties[p.name] = p.expr;
    }
  if (diags.has_errors()) throw Error::input(diags.render_all(props));
  list.properties = parsed.value->properties;
  return list;
}

namespace {

// The --const values of a loaded model as text again ("a=1,b=2").
std::string constants_text(const LoadedModel& lm) {
  std::string consts;
  for (const auto& [name, value] : lm.constants)
    consts += (consts.empty() ? "" : ",") + name + "=" + value;
  return consts;
}

// The exact twin of `lm` (loaded in double mode), built once.
std::shared_ptr<const LoadedModel> exact_twin(const LoadedModel& lm, const EngineOptions& opts) {
  std::lock_guard<std::mutex> lock(lm.exact_twin->mutex);
  if (!lm.exact_twin->model) {
    if (!lm.source) throw Error::internal("check_one: the model has no source to rebuild it from");
    EngineOptions eo = opts;
    eo.exact = true;
    lm.exact_twin->model =
        std::make_shared<const LoadedModel>(load_model(*lm.source, constants_text(lm), eo));
  }
  return lm.exact_twin->model;
}

PropertyResult check_exactly(const LoadedModel& lm, const PropertyList& list, size_t index,
                             const EngineOptions& opts) {
  const auto& p = list.properties.at(index);
  return check_property_exact(lm.model, *lm.exact_model, *lm.program, list.context, p.expr, opts);
}

// A threshold doubles cannot decide: the same property on the exact twin, against the
// properties text parsed again in exact mode (its double constants become rationals).
PropertyResult retry_exactly(const LoadedModel& lm, const PropertyList& list, size_t index,
                             const EngineOptions& opts, const UndecidedThreshold& undecided) {
  const bool exact_kind =
      lm.model.type == model::ModelType::Dtmc || lm.model.type == model::ModelType::Mdp;
  if (!exact_kind || !list.context.source)
    throw Error::unsupported(undecided.reason() + " (recur does not guess; exact mode, which " +
                             "would decide it, checks DTMCs and MDPs only)");
  try {
    EngineOptions eo = opts;
    eo.exact = true;
    eo.want_strategy = false;  // a decided threshold exports no strategy (exact mode has none)
    std::shared_ptr<const LoadedModel> twin = exact_twin(lm, eo);
    PropertyList exact_list = parse_property_list(*twin, *list.context.source, constants_text(lm));
    PropertyResult r = check_exactly(*twin, exact_list, index, eo);
    r.exact_retry = true;
    r.warnings.insert(r.warnings.begin(),
                      "note: " + list.properties.at(index).text + ": " + undecided.reason() +
                          " in double arithmetic; checked again in exact rational arithmetic "
                          "(as with --exact)");
    return r;
  } catch (const Error& e) {
    // What exact mode does not take (unsupported, or a model it reads more strictly, such as
    // probabilities that sum to 1 only approximately) leaves the threshold undecided: exit 3.
    // Limits and internal errors stay what they are.
    if (e.kind() != ErrorKind::Unsupported && e.kind() != ErrorKind::Input) throw;
    std::string why = e.what();
    why.resize(std::min(why.size(), why.find('\n')));
    const std::string prefix = "unsupported: ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    throw Error::unsupported(undecided.reason() +
                             " in double arithmetic, and exact arithmetic cannot check this "
                             "property either (" +
                             why + ")");
  }
}

}  // namespace

PropertyResult check_one(const LoadedModel& lm, const PropertyList& list, size_t index,
                         const EngineOptions& opts) {
  const auto& p = list.properties.at(index);
  Timer timer;
  PropertyResult r;
  if (lm.exact) {
    r = check_exactly(lm, list, index, opts);
  } else {
    try {
      r = check_property(lm.model, *lm.program, list.context, p.expr, opts, lm.discovery_order);
    } catch (const UndecidedThreshold& undecided) {
      r = retry_exactly(lm, list, index, opts, undecided);
      r.seconds = timer.seconds();  // both attempts
    }
  }
  r.name = p.name;
  r.text = p.text;
  return r;
}

std::vector<PropertyResult> check_properties(const LoadedModel& lm, const SourceFile& props,
                                             const EngineOptions& opts,
                                             const std::vector<int>& only) {
  // The --const values given to load_model also define the properties file's constants.
  PropertyList list = parse_property_list(lm, props, constants_text(lm));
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
