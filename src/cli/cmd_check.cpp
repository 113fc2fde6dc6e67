// `recur check MODEL --props FILE [--prop TEXT] [--const ...]`: PRISM-language model checking.
// --const ranges (N=1:4, x=0:0.5:2) give one run per combination, as PRISM's experiments do.
// --out DIR keeps the results for `recur report DIR` (check_folder.h).
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/check_folder.h"
#include "cli/commands.h"
#include "cli/engine_options.h"
#include "cli/progress.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/base/rational.h"
#include "recur/logic/session.h"
#include "recur/model/io/explicit_export.h"
#include "recur/strategy/strategy_io.h"

namespace recur::cli {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct ConstRange {
  std::string name;
  std::vector<std::string> values;
};

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// A range with fractions (p=0:1/3:1, as PRISM's experiments allow): its values exactly, as
// fractions, so that exact mode sees 1/3 and double mode the double nearest to it.
std::vector<std::string> fraction_range(const std::string& name, const std::string& value,
                                        const std::string& a, const std::string& step,
                                        const std::string& b) {
  auto lo = Rational::parse(a), st = Rational::parse(step), hi = Rational::parse(b);
  if (!lo || !st || !hi || st->sign() <= 0)
    throw Error::usage("error: --const " + name + "=" + value +
                       ": expected a range low:high or low:step:high");
  std::vector<std::string> values;
  for (Rational v = *lo; v <= *hi; v += *st) {
    values.push_back(v.to_string());
    if (values.size() > 1000000) throw Error::usage("error: --const " + name + ": range too long");
  }
  if (values.empty())
    throw Error::usage("error: --const " + name + "=" + value +
                       ": the range is empty (low:step:high needs low <= high)");
  return values;
}

// "a=1,b=1:3,c=0:0.5:1" -> one entry per constant with every value it takes.
std::vector<ConstRange> parse_ranges(const std::string& text) {
  std::vector<ConstRange> out;
  for (const auto& [name, value] : logic::parse_constants(text)) {
    ConstRange r{name, {}};
    size_t c1 = value.find(':');
    if (c1 == std::string::npos) {
      r.values.push_back(value);
    } else {
      size_t c2 = value.find(':', c1 + 1);
      std::string a = value.substr(0, c1);
      std::string step = c2 == std::string::npos ? "1" : value.substr(c1 + 1, c2 - c1 - 1);
      std::string b = c2 == std::string::npos ? value.substr(c1 + 1) : value.substr(c2 + 1);
      if ((a + step + b).find('/') != std::string::npos) {
        r.values = fraction_range(name, value, a, step, b);
        out.push_back(std::move(r));
        continue;
      }
      char* e1 = nullptr;
      char* e2 = nullptr;
      char* e3 = nullptr;
      double lo = std::strtod(a.c_str(), &e1), st = std::strtod(step.c_str(), &e2),
             hi = std::strtod(b.c_str(), &e3);
      if (*e1 || *e2 || *e3 || a.empty() || b.empty() || !(st > 0))
        throw Error::usage("error: --const " + name + "=" + value +
                           ": expected a range low:high or low:step:high");
      bool ints = a.find_first_of(".eE") == std::string::npos &&
                  step.find_first_of(".eE") == std::string::npos &&
                  b.find_first_of(".eE") == std::string::npos;
      for (int k = 0;; ++k) {
        double v = lo + k * st;
        if (v > hi + 1e-12 * std::max(1.0, std::fabs(hi))) break;
        r.values.push_back(ints ? std::to_string(static_cast<long long>(std::llround(v)))
                                : number_text(v));
        if (k > 1000000) throw Error::usage("error: --const " + name + ": range too long");
      }
      // An empty range would mean no run at all, which is never what was meant.
      if (r.values.empty())
        throw Error::usage("error: --const " + name + "=" + value + ": the range is empty (" +
                           (c2 == std::string::npos ? "low:high" : "low:step:high") +
                           " needs low <= high)");
    }
    out.push_back(std::move(r));
  }
  return out;
}

// Per belief state of the strategy's unfolding: observation, belief support, action.
std::string belief_strategy_text(const model::Model& m, const solve::pomdp::BeliefStrategy& bs) {
  std::string out =
      "# belief state, observation, action, belief (state:probability ...), successors\n";
  for (uint32_t i = 0; i < bs.num_states(); ++i) {
    out += std::to_string(i) + " obs=" + std::to_string(bs.observation[i]);
    if (!m.observable_names.empty() && bs.observation[i] < m.num_observations) {
      out += " (";
      for (size_t k = 0; k < m.observable_names.size(); ++k) {
        if (k) out += ",";
        out += m.observable_names[k] + "=" +
               std::to_string(
                   m.observation_valuations[size_t{bs.observation[i]} * m.observable_names.size() +
                                            k]);
      }
      out += ")";
    }
    out += " action=" + (bs.action[i] < 0 ? std::string("-") : bs.action_name(i)) + " belief=";
    auto st = bs.belief_states(i);
    auto pr = bs.belief_probs(i);
    for (size_t k = 0; k < st.size(); ++k)
      out += (k ? " " : "") + std::to_string(st[k]) + ":" + number_text(pr[k]);
    out += " ->";
    auto su = bs.successors(i);
    auto sp = bs.successor_probs(i);
    for (size_t k = 0; k < su.size(); ++k)
      out += " " + std::to_string(su[k]) + ":" + number_text(sp[k]);
    out += "\n";
  }
  return out;
}

// The strategy of an optimising query, in three forms: FILE (readable table), FILE.dot (the
// strategy's unfolding as a graph) and FILE.tra (the induced DTMC in PRISM's explicit format).
// An MDP strategy is re-checked on its induced DTMC: the value must be the reported one.
void export_strategy(const std::string& file, const logic::LoadedModel& lm,
                     const logic::PropertyList& list, size_t index, const logic::PropertyResult& r,
                     const logic::EngineOptions& eo, bool quiet) {
  if (r.belief_strategy) {
    const auto& bs = *r.belief_strategy;
    write_file_atomic(file, belief_strategy_text(lm.model, bs));
    std::string dot = "digraph strategy {\n  node [shape=box];\n";
    std::string tra = std::to_string(bs.num_states()) + " " + std::to_string(bs.succ.size()) + "\n";
    for (uint32_t b = 0; b < bs.num_states(); ++b) {
      dot += "  b" + std::to_string(b) + " [label=\"" + std::to_string(b) + ": obs " +
             std::to_string(bs.observation[b]) + "\\n" +
             (bs.action[b] < 0 ? "-" : bs.action_name(b)) + "\"];\n";
      auto su = bs.successors(b);
      auto sp = bs.successor_probs(b);
      for (size_t k = 0; k < su.size(); ++k) {
        dot += "  b" + std::to_string(b) + " -> b" + std::to_string(su[k]) + " [label=\"" +
               number_text(sp[k]) + "\"];\n";
        tra += std::to_string(b) + " " + std::to_string(su[k]) + " " + number_text(sp[k]) + "\n";
      }
    }
    write_file_atomic(file + ".dot", dot + "}\n");
    write_file_atomic(file + ".tra", tra);
    return;
  }
  strategy::MemorylessStrategy st{r.strategy};
  write_file_atomic(file, strategy::strategy_table(lm.model, st));
  strategy::InducedModel induced = strategy::induce_mapped(lm.model, st, true);
  write_file_atomic(file + ".tra", model::io::tra_text(induced.dtmc));
  std::string dot = "digraph strategy {\n";
  const auto& mx = induced.dtmc.matrix;
  for (uint32_t s = 0; s < induced.dtmc.num_states(); ++s)
    for (uint32_t row = mx.first_row(s); row < mx.end_row(s); ++row) {
      auto c = mx.row_cols(row);
      auto v = mx.row_vals(row);
      const std::string& a = induced.dtmc.action_names[induced.dtmc.choice_action[row]];
      for (size_t k = 0; k < c.size(); ++k)
        dot += "  s" + std::to_string(s) + " -> s" + std::to_string(c[k]) + " [label=\"" +
               (a.empty() ? "" : a + " ") + number_text(v[k]) + "\"];\n";
    }
  write_file_atomic(file + ".dot", dot + "}\n");
  // Re-check: the same property on the induced DTMC gives the value the solver claimed.
  logic::PropertyResult again = logic::check_property(induced.dtmc, *lm.program, list.context,
                                                      list.properties[index].expr, eo);
  auto num = [](const logic::PropertyResult& x) {
    if (auto d = std::get_if<double>(&x.value)) return *d;
    if (auto b = std::get_if<bool>(&x.value)) return *b ? 1.0 : 0.0;
    return std::get<logic::Bounds>(x.value).lower;
  };
  double a = num(r), b = num(again);
  bool same = a == b || std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(a));
  if (!same)
    std::cerr << "warning: the exported strategy gives " << b << " on its induced DTMC, not " << a
              << "\n";
  else if (!quiet)
    std::cerr << "strategy re-checked on its induced DTMC (" << induced.dtmc.num_states()
              << " states): " << b << "\n";
}

constexpr const char* kNoBound = "no guaranteed error bound";

nlohmann::json json_number(double x) {
  if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
  if (std::isnan(x)) return "NaN";
  return x;
}

// An error bound in 3 significant digits, rounded up so that it still bounds.
std::string bound_text(double e) {
  if (std::isinf(e)) return "Infinity";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", e);
  double shown = std::strtod(buf, nullptr);
  if (shown < e) std::snprintf(buf, sizeof buf, "%.3g", std::nextafter(e * (1 + 1e-3), kInf));
  return buf;
}

nlohmann::json value_json(const logic::PropertyResult& r) {
  // Exact mode: the fraction as a string ("1/3"; a tool parses it without losing digits),
  // next to it the double nearest to it in "approx" (exact_json).
  if (r.exact) return *r.exact;
  auto num = [](double x) -> nlohmann::json {
    if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
    if (std::isnan(x)) return "NaN";
    return x;
  };
  if (auto b = std::get_if<bool>(&r.value)) return *b;
  if (auto d = std::get_if<double>(&r.value)) {
    if (r.is_int && std::isfinite(*d)) return static_cast<int64_t>(*d);
    return num(*d);
  }
  const auto& b = std::get<logic::Bounds>(r.value);
  return {{"lower", num(b.lower)}, {"upper", num(b.upper)}};
}

// One run of the model per combination of --const values.
struct Run {
  std::string consts;              // "N=3,p=0.5" as given to the loader
  std::vector<std::string> names;  // the constants in order
};

nlohmann::json model_json_of(const logic::LoadedModel& lm) {
  nlohmann::json j = {
      {"type", model::model_type_name(lm.model.type)},    {"states", lm.model.num_states()},
      {"transitions", lm.model.num_transitions()},        {"choices", lm.model.num_choices()},
      {"initial_states", lm.model.initial_states.size()}, {"build_seconds", lm.stats.seconds}};
  if (lm.model.type == model::ModelType::Pomdp) j["observations"] = lm.model.num_observations;
  return j;
}

void print_model_header(const std::string& file, const logic::LoadedModel& lm,
                        const std::string& consts) {
  if (!consts.empty()) std::cout << "Constants: " << consts << "\n";
  std::cout << "Model: " << file << " (" << model::model_type_name(lm.model.type) << ")\n"
            << "States: " << lm.model.num_states() << " (" << lm.model.initial_states.size()
            << " initial)\nTransitions: " << lm.model.num_transitions() << "\n";
  if (lm.model.is_nondeterministic()) std::cout << "Choices: " << lm.model.num_choices() << "\n";
  if (lm.model.type == model::ModelType::Pomdp)
    std::cout << "Observations: " << lm.model.num_observations << "\n";
  std::cout << "Build time: " << lm.stats.seconds << " s\n";
}

// The --const values of a run as a JSON object with typed values ({"N": 3, "b": true}), as
// the model or properties file declares them. In exact mode a double given as a fraction
// stays the fraction's text ("1/3"): the run used that value, not the nearest double.
nlohmann::json constants_json(const Run& run, const std::map<std::string, lang::Value>& typed,
                              bool exact) {
  nlohmann::json j = nlohmann::json::object();
  const auto given = logic::parse_constants(run.consts);
  for (const auto& name : run.names) {
    auto t = typed.find(name);
    // As written: a constant declared nowhere, or an exact fraction.
    const bool as_written =
        t == typed.end() || (exact && t->second.type != lang::ast::Type::Bool &&
                             t->second.type != lang::ast::Type::Int &&
                             given.at(name).find('/') != std::string::npos);
    if (as_written) {
      j[name] = given.at(name);
    } else if (t->second.type == lang::ast::Type::Bool) {
      j[name] = t->second.as_bool();
    } else if (t->second.type == lang::ast::Type::Int) {
      j[name] = t->second.i;
    } else {
      j[name] = json_number(t->second.d);
    }
  }
  return j;
}

// A property that fails on its own (bad input in it, or an unsupported feature) is reported
// and the others are still checked; the worst such failure decides the exit code:
// 2 (bad input) over 3 (unsupported) over 0. Usage errors (options), limits (4) and
// internal errors stop the run.
bool is_property_failure(const Error& e) {
  return e.kind() == ErrorKind::Input || e.kind() == ErrorKind::Unsupported;
}

int worse_exit(int a, int b) {
  auto rank = [](int c) { return c == 2 ? 2 : c == 3 ? 1 : 0; };
  return rank(b) > rank(a) ? b : a;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

int run_check(const CliOptions& o) {
  SourceFile model_src{o.model_file, read_file(o.model_file)};
  std::string props_text;
  std::string props_name = o.props_file.empty() ? "<--prop>" : o.props_file;
  if (!o.props_file.empty()) props_text = read_file(o.props_file);
  for (const auto& p : o.prop_texts) {
    // ';' ends each --prop, so a following one that starts with '-' or '(' is not read as
    // the continuation of the previous expression (properties files may omit semicolons).
    if (!props_text.empty() && props_text.back() != '\n') props_text += "\n";
    props_text += p + ";\n";
  }
  SourceFile props_src{props_name, props_text};

  logic::EngineOptions eo = engine_options(o);
  eo.want_strategy = !o.export_strategy.empty();
  Progress progress(o);
  eo.progress = progress.sink();

  std::vector<ConstRange> ranges = parse_ranges(o.constants);
  size_t num_runs = 1;
  for (const auto& r : ranges) num_runs *= r.values.size();
  std::vector<size_t> pick(ranges.size(), 0);
  nlohmann::json results = nlohmann::json::array();
  nlohmann::json runs_json = nlohmann::json::array();
  nlohmann::json model_json;
  bool first_run = true;
  int exit = 0;
  while (true) {
    Run run;
    for (size_t i = 0; i < ranges.size(); ++i) {
      if (i) run.consts += ",";
      run.consts += ranges[i].name + "=" + ranges[i].values[pick[i]];
      run.names.push_back(ranges[i].name);
    }
    const std::string& consts = run.consts;
    logic::LoadedModel lm = logic::load_model(model_src, consts, eo);
    for (const auto& w : lm.warnings) std::cerr << w << "\n";
    // Every run has its own model (its size depends on the constants): one header each.
    model_json = model_json_of(lm);
    if (lm.exact) model_json["exact"] = true;
    if (!o.json) {
      if (!first_run) std::cout << "\n";
      print_model_header(o.model_file, lm, num_runs > 1 ? consts : "");
    }
    if (first_run && !o.export_model.empty()) model::io::export_model(lm.model, o.export_model);
    first_run = false;
    nlohmann::json cj = constants_json(run, lm.program->constants, lm.exact);
    if (!props_text.empty()) {
      logic::PropertyList list = logic::parse_property_list(lm, props_src, consts);
      cj = constants_json(run, list.context.constants, lm.exact);
      std::vector<size_t> which;
      size_t nfile = list.properties.size();
      if (o.property_indices.empty()) {
        for (size_t i = 0; i < nfile; ++i) which.push_back(i);
      } else {
        for (int k : o.property_indices) {
          if (k < 1 || static_cast<size_t>(k) > nfile)
            throw Error::usage("error: --property " + std::to_string(k) + ": " + props_name +
                               " has " + std::to_string(nfile) + " properties");
          which.push_back(static_cast<size_t>(k - 1));
        }
      }
      for (size_t i : which) {
        const auto& prop = list.properties[i];
        logic::PropertyResult r;
        try {
          r = logic::check_one(lm, list, i, eo);
        } catch (const Error& e) {
          if (!is_property_failure(e)) throw;
          int code = exit_code(e.kind());
          exit = worse_exit(exit, code);
          std::string msg = e.what();
          while (!msg.empty() && msg.back() == '\n') msg.pop_back();
          std::cerr << msg << "\n";
          nlohmann::json jr = {{"property", prop.text}, {"error", msg}, {"exit_code", code}};
          if (!prop.name.empty()) jr["name"] = prop.name;
          if (!consts.empty()) jr["constants"] = cj;
          results.push_back(jr);
          if (!o.json) {
            std::cout << "\n" << (prop.name.empty() ? "" : "\"" + prop.name + "\": ") << prop.text;
            if (!consts.empty()) std::cout << "  [" << consts << "]";
            std::cout << "\nError: " << first_line(msg) << "\n";
          }
          continue;
        }
        for (const auto& w : r.warnings) std::cerr << w << "\n";
        nlohmann::json jr = {
            {"property", r.text}, {"value", value_json(r)}, {"seconds", r.seconds}};
        if (auto eb = logic::error_bound(r)) {
          jr["error_bound"] = json_number(*eb);
          jr["lower"] = json_number(r.enclosure->lower);
          jr["upper"] = json_number(r.enclosure->upper);
        } else if (r.unverified) {
          jr["error_bound"] = nullptr;
          jr["note"] = kNoBound;
        }
        if (!r.pareto.empty()) {
          jr["value"] = nullptr;
          jr["pareto"] = nlohmann::json::array();
          for (const auto& pt : r.pareto) jr["pareto"].push_back({json_number(pt[0]), json_number(pt[1])});
          jr["pareto_objectives"] = {r.pareto_axes[0], r.pareto_axes[1]};
        }
        if (r.exact_retry) jr["exact_retry"] = true;
        if (r.exact) {
          jr["exact"] = true;
          jr["approx"] = json_number(std::get<double>(r.value));
        }
        if (!r.name.empty()) jr["name"] = r.name;
        if (!consts.empty()) jr["constants"] = cj;
        if (r.grid_stats) {
          jr["grid"] = {{"resolution", r.grid_resolution},
                        {"observations", r.grid_stats->observations},
                        {"grid_points", r.grid_stats->grid_points},
                        {"strategy_states", r.grid_stats->strategy_states},
                        {"iterations", r.grid_stats->iterations}};
        }
        results.push_back(jr);
        if (!o.json) {
          std::cout << "\n" << (r.name.empty() ? "" : "\"" + r.name + "\": ") << r.text;
          if (!consts.empty()) std::cout << "  [" << consts << "]";
          if (r.pareto.empty()) {
            std::cout << "\nResult: " << (r.exact ? *r.exact : logic::to_string(r));
            if (r.exact && r.exact->find('/') != std::string::npos)
              std::cout << " (exact; ~" << logic::to_string(r) << ")";
          } else {
            std::cout << "\nResult: Pareto curve, " << r.pareto.size() << " points:";
            for (const auto& pt : r.pareto) std::cout << " (" << pt[0] << ", " << pt[1] << ")";
          }
          if (r.grid_stats) std::cout << " (grid resolution " << r.grid_resolution << ")";
          if (auto eb = logic::error_bound(r))
            std::cout << " (+/- " << bound_text(*eb) << ")";
          else if (r.unverified)
            std::cout << " (" << kNoBound << ")";
          std::cout << "\nTime: " << r.seconds << " s\n";
        }
        if (!o.export_strategy.empty() && (!r.strategy.empty() || r.belief_strategy))
          export_strategy(o.export_strategy, lm, list, i, r, eo, o.json);
      }
    }
    runs_json.push_back({{"constants", cj}, {"model", model_json}});
    size_t k = 0;
    while (k < pick.size() && ++pick[k] == ranges[k].values.size()) pick[k++] = 0;
    if (k == pick.size()) break;
  }
  // With several runs (--const ranges) each has its own model: "runs" lists them, and no
  // single "model" is claimed for all.
  nlohmann::json doc = {{"results", results}};
  if (num_runs > 1)
    doc["runs"] = runs_json;
  else
    doc["model"] = model_json;
  if (o.json) std::cout << doc.dump(2) << "\n";
  if (!o.out_dir.empty()) {
    doc["command"] = "check";
    doc["model_file"] = o.model_file;
    if (!o.props_file.empty()) doc["props_file"] = o.props_file;
    const std::vector<std::string> files = write_check_folder(o.out_dir, doc);
    if (!o.quiet && !o.json)
      std::cerr << "results written to " << files.back() << " (" << files.size() << " files)\n";
  }
  return exit;
}

}  // namespace recur::cli
