// The search of `recur synth --objective robust`. Why trying K = 0, 1, 2, ... in turn and
// stopping at the first margin that is not within the budget finds the largest one: a
// schedule that keeps margin K + 1 keeps margin K, so the least energy never decreases with K
// and a margin without schedule has none above it. The argument needs the least energy, so
// only a complete search (status optimal or infeasible) or a lower bound above the budget
// establishes that the next margin is out of reach; otherwise the result says it is undecided.
#include "cli/synth_robust.h"

#include <chrono>
#include <cstdio>

#include "recur/base/error.h"
#include "recur/scenario/schedule.h"

namespace recur::cli {

namespace {

std::string estimate_json(const scenario::Estimate& e) {
  char b[160];
  std::snprintf(b, sizeof b, "{\"value\": %.17g, \"lower\": %.17g, \"upper\": %.17g}", e.value,
                e.lower, e.upper);
  return b;
}

std::string estimate_text(const scenario::Estimate& e, const std::string& method) {
  char b[128];
  if (method == "exact")
    std::snprintf(b, sizeof b, "%.6f", e.value);
  else
    std::snprintf(b, sizeof b, "%.4f [%.4f, %.4f]", e.value, e.lower, e.upper);
  return b;
}

// The violation probabilities of one margin's schedule under the disturbances, as
// `synth --margin` reports them (docs/robustness.md).
void add_risk(const scenario::Scenario& s, const scenario::Schedule& schedule, RobustTry& t) {
  if (!s.disturbances.present || s.disturbances.none()) return;
  scenario::RobustnessOptions ro;
  ro.samples = 20000;
  ro.time_limit_s = 30;
  const scenario::RobustnessResult d = scenario::analyse_robustness(s, schedule, ro);
  t.safety = d.requirements[d.requirements.size() - 2].first_period;
  t.any = d.requirements.back().first_period;
  t.risk_method = d.method;
}

}  // namespace

int64_t ExtraEnergy::budget(int64_t base) const {
  if (!relative) return base + amount;
  // floor(base * amount / (100 * scale)) in 128 bits: the operands are at most 10^12 each.
  const __int128 extra =
      static_cast<__int128>(base) * amount / (static_cast<__int128>(100) * scale);
  return base + static_cast<int64_t>(extra);
}

ExtraEnergy parse_extra_energy(const std::string& text) {
  ExtraEnergy e;
  if (text.empty()) return e;
  e.text = text;
  const bool relative = text.back() == '%';
  const std::string digits = relative ? text.substr(0, text.size() - 1) : text;
  const auto bad = [&]() {
    return Error::usage("error: --max-extra-energy " + text +
                        ": expected a percentage of the margin-0 energy (10%, 12.5%) or an "
                        "amount of energy (12), not negative");
  };
  int64_t value = 0, scale = 1;
  bool dot = false, any = false;
  for (char c : digits) {
    if (c == '.' && relative && !dot) {
      dot = true;
      continue;
    }
    if (c < '0' || c > '9') throw bad();
    any = true;
    if (value > 1000000000000LL / 10 || (dot && scale >= 1000000)) throw bad();
    value = value * 10 + (c - '0');
    if (dot) scale *= 10;
  }
  if (!any) throw bad();
  e.relative = relative;
  e.amount = value;
  e.scale = relative ? scale : 1;
  return e;
}

RobustSearch robust_search(const scenario::Scenario& s, const CliOptions& o,
                           const logic::EngineOptions& eo, const std::string& method) {
  RobustSearch r;
  r.extra = parse_extra_energy(o.max_extra_energy);
  const auto t0 = std::chrono::steady_clock::now();
  // --timeout's watchdog ends the process at o.timeout; the solves share 0.75 of it, so that
  // the chosen schedule is still verified and written.
  const double limit = o.timeout > 0 ? 0.75 * o.timeout : 0;
  for (int k = 0;; ++k) {
    RobustTry t;
    t.margin = k;
    double left = 0;
    if (limit > 0) {
      left = limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (left <= 0) {
        r.stop = "margin " + std::to_string(k) + " was not tried: --timeout was spent";
        return r;
      }
    }
    scenario::ExactSynthOptions xo;
    xo.method = method;
    xo.objective = "energy";
    xo.time_limit_s = left;
    xo.max_states = o.max_states;
    xo.margin = k;
    scenario::SynthResult res;
    try {
      res = scenario::synthesise_exact(s, xo, eo);
    } catch (const Error& e) {
      // At k = 0 the scenario's own problem: an error as for any synth. Above, an input error
      // can only come from the margin (exact/margin.h: it uses up a threshold or capacity, or
      // a fixed omega breaks it), and then no schedule keeps it.
      if (k == 0 || e.kind() != ErrorKind::Input) throw;
      t.status = "infeasible";
      t.reason = e.what();
      if (t.reason.rfind("error: ", 0) == 0) t.reason = t.reason.substr(7);
      r.tried.push_back(t);
      r.maximal = true;
      r.stop = "no schedule keeps margin " + std::to_string(k) + " (" + t.reason + ")";
      return r;
    }
    if (!res.summary.exact) throw Error::internal("synthesise_exact returned no report");
    const scenario::ExactReport& x = *res.summary.exact;
    t.status = x.status;
    t.reason = x.reason;
    t.energy = x.energy;
    t.lower_bound = x.lower_bound;
    const bool recurrent = res.summary.has_schedule() &&
                           res.summary.simulation.verdict == scenario::Verdict::Recurrent;
    if (k == 0) {
      if (!recurrent || !x.energy) {  // no base: synth's own answer, without a margin
        r.tried.push_back(t);
        r.chosen = std::move(res);
        r.stop = "no recurrent schedule at margin 0";
        return r;
      }
      r.base_energy = *x.energy;
      r.base_optimal = x.status == "optimal";
      r.budget = r.extra.budget(r.base_energy);
    }
    t.within = recurrent && x.energy && *x.energy <= r.budget;
    if (res.summary.has_schedule()) add_risk(s, res.summary.schedule, t);
    r.tried.push_back(t);
    if (t.within) {
      r.chosen = std::move(res);
      r.margin = k;
      continue;
    }
    const std::string m = "margin " + std::to_string(k);
    if (x.status == "infeasible") {
      r.maximal = true;
      r.stop = "no schedule keeps " + m + " (" + x.reason + ")";
    } else if (x.status == "optimal" || x.lower_bound > r.budget) {
      r.maximal = true;
      r.stop = "the least energy of " + m + " is " +
               std::to_string(x.status == "optimal" ? *x.energy : x.lower_bound) +
               (x.status == "optimal" ? "" : " or more") + ", over the budget " +
               std::to_string(r.budget);
    } else {
      r.stop = m + " is undecided: the search did not finish (" + x.reason +
               "); its least energy lies in [" + std::to_string(x.lower_bound) + ", " +
               (x.energy ? std::to_string(*x.energy) : std::string("?")) + "], the budget is " +
               std::to_string(r.budget);
    }
    return r;
  }
}

std::vector<std::string> robust_notes(const RobustSearch& r) {
  std::vector<std::string> notes;
  if (r.tried.empty() || !r.tried.front().energy) return notes;
  notes.push_back(
      std::string("objective robust: margin ") + std::to_string(r.margin) +
      (r.maximal ? " is the largest" : " is the largest found (the next is undecided)") +
      " kept by a recurrent schedule within the energy budget " + std::to_string(r.budget) + " = " +
      (r.base_optimal ? "the margin-0 optimum " : "the best margin-0 energy found ") +
      std::to_string(r.base_energy) + " + " + r.extra.text + "; " + r.stop);
  for (const RobustTry& t : r.tried) {
    std::string line = "margin " + std::to_string(t.margin) + ": " + t.status;
    if (t.energy)
      line += ", energy " + std::to_string(*t.energy) + " (+" +
              std::to_string(*t.energy - r.base_energy) + ")";
    else if (t.status != "infeasible")
      line += ", no schedule found";
    if (t.status == "feasible") line += ", lower bound " + std::to_string(t.lower_bound);
    if (t.status == "infeasible")
      line += " (no schedule keeps it)";
    else
      line += t.within ? ", within the budget" : ", not within the budget";
    if (t.safety)
      line += "; P(safety violation in one period) " + estimate_text(*t.safety, t.risk_method) +
              ", P(any violation) " + estimate_text(*t.any, t.risk_method) + " (" + t.risk_method +
              ")";
    notes.push_back(line);
  }
  return notes;
}

std::string robust_json(const RobustSearch& r) {
  std::string j = "{\"margin\": " + std::to_string(r.margin) +
                  ", \"maximal\": " + (r.maximal ? "true" : "false") +
                  ", \"base_energy\": " + std::to_string(r.base_energy) +
                  ", \"base_optimal\": " + (r.base_optimal ? "true" : "false") +
                  ", \"max_extra_energy\": \"" + r.extra.text + "\"" +
                  ", \"budget\": " + std::to_string(r.budget) +
                  ", \"stop\": " + scenario::json_string(r.stop) + ", \"tried\": [";
  for (size_t i = 0; i < r.tried.size(); ++i) {
    const RobustTry& t = r.tried[i];
    j += std::string(i ? ", " : "") + "{\"margin\": " + std::to_string(t.margin) +
         ", \"status\": \"" + t.status +
         "\", \"energy\": " + (t.energy ? std::to_string(*t.energy) : std::string("null")) +
         ", \"lower_bound\": " + std::to_string(t.lower_bound) +
         ", \"within_budget\": " + (t.within ? "true" : "false");
    if (t.safety)
      j += ", \"method\": \"" + t.risk_method +
           "\", \"safety_violation_first_period\": " + estimate_json(*t.safety) +
           ", \"violation_first_period\": " + estimate_json(*t.any);
    j += "}";
  }
  return j + "]}";
}

}  // namespace recur::cli
