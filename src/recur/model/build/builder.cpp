// Breadth-first exploration of a checked PRISM program. Each state is unpacked into an array
// of variable values, guards and updates run as compiled code, and successors are packed and
// interned. Commands are indexed by action, so a state only tests the commands of its own
// modules' actions. For DTMCs the choices of a state are merged with equal weight, as PRISM
// does; within a choice, transitions to the same successor are summed.
#include "recur/model/build/builder.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <thread>
#include <tuple>

#include "recur/base/error.h"
#include "recur/base/huge_vector.h"
#include "recur/base/prefault.h"
#include "recur/base/timer.h"
#include "recur/model/build/probabilities.h"
#include "recur/model/build/state_store.h"

namespace recur::model::build {

namespace {

using lang::CheckedProgram;
using lang::CompiledCommand;

size_t current_rss_bytes() {
  std::ifstream f("/proc/self/statm");
  size_t pages = 0, rss = 0;
  if (f >> pages >> rss) return rss * 4096;
  return 0;
}

std::string valuation_text(const CheckedProgram& prog, std::span<const int32_t> v) {
  std::string s = "(";
  for (size_t i = 0; i < prog.vars.size(); ++i) {
    if (i) s += ",";
    s += prog.vars[i].name + "=";
    s += prog.vars[i].type == lang::ast::Type::Bool ? (v[i] ? "true" : "false")
                                                    : std::to_string(v[i]);
  }
  return s + ")";
}

[[noreturn]] void located(const CheckedProgram& prog, SourceRange r, const std::string& msg) {
  Diagnostic d{Severity::Error, r, msg};
  throw Error::input(prog.source ? render(*prog.source, d) : prog.file_name + ": error: " + msg);
}

// Sorts a row's entries by column, moving the values with them: rows are short, so by
// insertion, and longer ones through a sorted copy.
void sort_row(uint32_t* cols, double* vals, uint64_t len) {
  if (len > 32) {
    std::vector<std::pair<uint32_t, double>> row(len);
    for (uint64_t k = 0; k < len; ++k) row[k] = {cols[k], vals[k]};
    std::sort(row.begin(), row.end());
    for (uint64_t k = 0; k < len; ++k) std::tie(cols[k], vals[k]) = row[k];
    return;
  }
  for (uint64_t k = 1; k < len; ++k) {
    const uint32_t c = cols[k];
    const double v = vals[k];
    uint64_t j = k;
    for (; j > 0 && cols[j - 1] > c; --j) {
      cols[j] = cols[j - 1];
      vals[j] = vals[j - 1];
    }
    cols[j] = c;
    vals[j] = v;
  }
}

// The branches of the choices of one state under construction: packed successor states side
// by side in one flat array (`words` each) and their probabilities; in exact mode also their
// rational probabilities (q, parallel to prob; empty otherwise).
struct Branches {
  std::vector<uint64_t> keys;
  std::vector<double> prob;
  std::vector<Rational> q;
  size_t size() const { return prob.size(); }
  void clear() {
    keys.clear();
    prob.clear();
    q.clear();
  }
};

class Explorer {
 public:
  Explorer(const CheckedProgram& p, const BuildOptions& o)
      : prog_(p), opts_(o), exact_(o.exact), nvars_(p.vars.size()) {
    RECUR_REQUIRE(!o.exact || p.exact, "an exact build needs a program checked in exact mode");
    threads_ = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<int32_t> lo, hi;
    for (const auto& v : p.vars) {
      lo.push_back(v.low);
      hi.push_back(v.high);
    }
    enc_ = StateEncoding(lo, hi);
    store_ = std::make_unique<StateStore>(enc_.words());
    // Per action > 0, the modules that synchronise on it.
    const uint32_t nmod = static_cast<uint32_t>(p.module_names.size());
    sync_modules_.resize(p.action_names.size());
    for (uint32_t a = 1; a < p.action_names.size(); ++a)
      for (uint32_t m = 0; m < nmod; ++m)
        if (p.alphabet[m][a]) sync_modules_[a].push_back(m);
    enabled_.resize(p.action_names.size() * size_t{nmod});
    stamp_.assign(p.action_names.size(), 0);
    build_index();
    build_packed_tests();
    build_update_plans();
    module_action_cmds_.resize(p.action_names.size() * size_t{nmod});
    for (uint32_t c = 0; c < p.commands.size(); ++c)
      module_action_cmds_[size_t{p.commands[c].action} * nmod + p.commands[c].module].push_back(c);
    covered_.assign(nmod, false);
    for (uint32_t m = 1; m < nmod; ++m) {
      bool cov = true;
      for (uint32_t c = 0; c < p.commands.size() && cov; ++c) {
        const auto& cmd = p.commands[c];
        if (cmd.module != m) continue;
        if (cmd.action == 0) cov = false;
        bool earlier = false;
        for (uint32_t e = 0; e < m && !earlier; ++e) earlier = p.alphabet[e][cmd.action];
        cov = cov && earlier;
      }
      covered_[m] = cov;
    }
    trans_rewards_.resize(p.rewards.size());
    qtrans_rewards_.resize(p.rewards.size());
    if (exact_) vals_ = ProbabilityColumn(false);  // written in place when renumbering
    const bool ahead = threads_ > 1;
    store_->set_fault_ahead(ahead);
    group_start_.set_fault_ahead(ahead);
    row_start_.set_fault_ahead(ahead);
    cols_.set_fault_ahead(ahead);
    actions_.set_fault_ahead(ahead);
    vals_.set_fault_ahead(ahead);
  }

  BuildResult run();

 private:
  uint32_t intern(std::span<const int32_t> vars, std::vector<uint32_t>* queue);
  void explore_state(uint32_t s, std::span<const int32_t> vars);
  void finish_state(size_t c0, size_t c1);
  void explore_batch(uint32_t s0, uint32_t s1, std::vector<int32_t>& vars);
  void add_command_branches(const CompiledCommand& c, std::span<const int32_t> src);
  void begin_choice(uint32_t action);
  void end_choice();
  double eval_prob(const lang::CompiledExpr& e, std::span<const int32_t> vars, SourceRange r);
  Rational eval_prob_exact(const lang::CompiledExpr& e, std::span<const int32_t> vars,
                           SourceRange r);
  // Guards, labels, init: exact evaluation in exact mode (a double comparison may be decided
  // differently), compiled double code otherwise.
  bool bool_of(const lang::CompiledExpr& e, std::span<const int32_t> vars) const {
    return exact_ ? e.eval_exact(vars).i != 0 : e.eval_bool(vars);
  }
  int64_t int_of(const lang::CompiledExpr& e, std::span<const int32_t> vars) const {
    return exact_ ? e.eval_exact(vars).to_value().i : e.eval_int(vars);
  }
  lang::Value value_of(const lang::CompiledExpr& e, std::span<const int32_t> vars) const {
    return exact_ ? e.eval_exact(vars).to_value() : e.eval(vars);
  }
  static Rational exact_reward(const lang::CompiledRewardItem& item,
                               std::span<const int32_t> vars) {
    return item.value.eval_exact(vars).as_rational();
  }
  struct Choice;
  void add_row(const Choice& ch);
  void add_exact_row(const Choice& ch);
  void check_limits();
  std::vector<uint32_t> initial_states();
  // A reward must be a finite number; PRISM rejects infinite and NaN rewards at build time.
  double reward_value(const lang::CompiledRewardItem& item, std::span<const int32_t> vars) {
    double x = item.value.eval_double(vars);
    if (!std::isfinite(x))
      located(prog_, item.value.range(),
              std::string("reward is ") + (std::isnan(x) ? "NaN" : "infinite") + " in state " +
                  valuation_text(prog_, vars));
    return x;
  }

  const CheckedProgram& prog_;
  const BuildOptions& opts_;
  bool exact_ = false;
  unsigned threads_ = 1;
  size_t nvars_;
  StateEncoding enc_;
  std::unique_ptr<StateStore> store_;
  // Commands of one module, indexed by the value of the variable most of its guards test
  // with `v = c` conjuncts, so a state only evaluates the guards that can hold.
  struct ModuleIndex {
    int var = -1;
    int32_t low = 0;
    std::vector<std::vector<uint32_t>> by_value;
    std::vector<uint32_t> all;
  };
  void build_index();
  void build_packed_tests();
  void build_update_plans();
  // Per update: the writes of its assignments of constants in range, merged per word
  // (fixed_writes_[first, end)); fixed_assign_[assign_first + j] says whether assignment j is
  // one of them. The others are evaluated per state.
  struct UpdatePlan {
    uint32_t first = 0, end = 0, assign_first = 0;
  };
  std::vector<uint32_t> update_base_;  // per command: its first update's index in plans_
  std::vector<UpdatePlan> plans_;
  std::vector<StateEncoding::Write> fixed_writes_;
  std::vector<uint8_t> fixed_assign_;
  // A guard's top-level `v = c` conjuncts (its GuardConstraints of one value) tested on the
  // source's packed words at once: (word & mask) == bits for each word they touch, before the
  // guard itself is evaluated. Most commands of a state fail there. Only for guards that
  // cannot raise an evaluation error (skipping one must not hide an error) and not in exact
  // mode; `never`: the conjuncts contradict each other or a variable's range.
  struct PackedTest {
    uint32_t first = 0, end = 0;  // into packed_words_
    bool never = false;
  };
  std::vector<PackedTest> packed_tests_;  // per command
  std::vector<StateEncoding::Write> packed_words_;
  std::vector<ModuleIndex> index_;
  std::vector<std::vector<uint32_t>> sync_modules_;
  std::vector<std::vector<uint32_t>> enabled_;  // per (action, module): enabled commands
  std::vector<uint32_t> stamp_;                 // per action: state id + 1 when touched
  std::vector<uint32_t> touched_, unlabelled_, follow_;
  std::vector<const std::vector<uint32_t>*> enabled_lists_;
  std::vector<size_t> pick_;
  std::vector<bool> covered_;                              // per module: see explore_state
  std::vector<std::vector<uint32_t>> module_action_cmds_;  // per (action, module)
  Timer timer_;

  // The choices of the batch's states (explore_batch): action, branches [first, end) in arena_, and
  // (per reward structure) the transition reward.
  struct Choice {
    uint32_t action;
    size_t first, end;
  };
  std::vector<Choice> choices_;
  std::vector<double> choice_rewards_;     // choices_.size() x number of reward structures
  std::vector<Rational> choice_qrewards_;  // exact mode: parallel to choice_rewards_
  Branches arena_, next_;
  bool fresh_choice_ = false;  // the current choice has no command yet
  static constexpr double kOne = 1.0;
  const Rational qone_{1};
  Rational qp_, qsum_;  // exact mode: scratch of add_command_branches
  std::vector<StateEncoding::Write> writes_;
  std::vector<uint64_t> src_key_;  // the packed state being explored
  std::vector<uint32_t> succ_;
  std::vector<uint64_t> hashes_;  // per branch: its key's hash
  std::vector<size_t> choice_order_;
  std::vector<size_t> batch_choices_;  // per state of the batch: its first choice, then the end
  std::vector<std::pair<uint32_t, double>> row_;
  std::vector<std::pair<uint32_t, Rational>> qrow_;  // exact mode

  // Rows as built, in state-id order (BFS explores states in id order).
  Blocks<uint32_t> group_start_{0};
  Blocks<uint64_t> row_start_{0};
  Blocks<uint32_t> cols_;
  ProbabilityColumn vals_;
  Blocks<uint32_t> actions_;
  std::vector<std::vector<double>> trans_rewards_;     // per reward structure, per row
  std::vector<Rational> qvals_;                        // exact mode: parallel to vals_
  std::vector<std::vector<Rational>> qtrans_rewards_;  // exact mode: parallel to trans_rewards_
  std::vector<uint32_t> deadlocks_;
  std::vector<uint64_t> key_;
};

void Explorer::build_index() {
  const uint32_t nmod = static_cast<uint32_t>(prog_.module_names.size());
  index_.assign(nmod, {});
  for (uint32_t c = 0; c < prog_.commands.size(); ++c)
    index_[prog_.commands[c].module].all.push_back(c);
  for (uint32_t m = 0; m < nmod; ++m) {
    ModuleIndex& ix = index_[m];
    if (ix.all.size() < 8 || prog_.vars.empty()) continue;
    std::vector<uint32_t> count(prog_.vars.size(), 0);
    for (uint32_t c : ix.all)
      for (const auto& k : prog_.commands[c].constraints) ++count[k.var];
    uint32_t best = 0;
    for (uint32_t v = 1; v < count.size(); ++v)
      if (count[v] > count[best]) best = v;
    if (count[best] < ix.all.size() / 2) continue;
    const auto& var = prog_.vars[best];
    if (static_cast<int64_t>(var.high) - var.low > 4096) continue;
    ix.var = static_cast<int>(best);
    ix.low = var.low;
    ix.by_value.assign(static_cast<size_t>(static_cast<int64_t>(var.high) - var.low + 1), {});
    for (uint32_t c : ix.all) {
      // A command may have several constraints on the variable: it needs all of them.
      std::vector<bool> allowed(ix.by_value.size(), true);
      for (const auto& k : prog_.commands[c].constraints) {
        if (k.var != best) continue;
        std::vector<bool> these(ix.by_value.size(), false);
        for (int32_t val : k.values)
          if (val >= var.low && val <= var.high) these[static_cast<size_t>(val - var.low)] = true;
        for (size_t i = 0; i < allowed.size(); ++i) allowed[i] = allowed[i] && these[i];
      }
      for (size_t i = 0; i < allowed.size(); ++i)
        if (allowed[i]) ix.by_value[i].push_back(c);
    }
  }
}

void Explorer::build_packed_tests() {
  packed_tests_.assign(prog_.commands.size(), {});
  for (uint32_t c = 0; c < prog_.commands.size(); ++c) {
    const auto& cmd = prog_.commands[c];
    PackedTest& pt = packed_tests_[c];
    pt.first = pt.end = static_cast<uint32_t>(packed_words_.size());
    if (exact_ || cmd.guard.may_raise()) continue;
    std::vector<StateEncoding::Write> words(enc_.words(), StateEncoding::Write{0, 0, 0});
    for (const auto& k : cmd.constraints) {
      if (k.values.size() != 1) continue;
      const auto& var = prog_.vars[k.var];
      const int32_t v = k.values[0];
      if (v < var.low || v > var.high) {
        pt.never = true;
        break;
      }
      const StateEncoding::Write w = enc_.write(k.var, v);
      StateEncoding::Write& acc = words[w.word];
      if ((acc.bits & w.mask) != (w.bits & acc.mask)) {  // another value for the same bits
        pt.never = true;
        break;
      }
      acc.mask |= w.mask;
      acc.bits |= w.bits;
    }
    for (uint32_t wd = 0; wd < enc_.words(); ++wd)
      if (words[wd].mask != 0) packed_words_.push_back({wd, words[wd].mask, words[wd].bits});
    pt.end = static_cast<uint32_t>(packed_words_.size());
  }
}

void Explorer::build_update_plans() {
  const std::vector<int32_t> none;
  for (const auto& cmd : prog_.commands) {
    update_base_.push_back(static_cast<uint32_t>(plans_.size()));
    for (const auto& u : cmd.updates) {
      UpdatePlan plan;
      plan.first = static_cast<uint32_t>(fixed_writes_.size());
      plan.assign_first = static_cast<uint32_t>(fixed_assign_.size());
      std::vector<StateEncoding::Write> words(enc_.words(), StateEncoding::Write{0, 0, 0});
      for (const auto& a : u.assignments) {
        bool fixed = false;
        if (a.value.is_constant()) {
          try {
            const int64_t v = int_of(a.value, none);
            const auto& var = prog_.vars[a.var];
            if (v >= var.low && v <= var.high) {  // else the error is raised per state
              const StateEncoding::Write w = enc_.write(a.var, static_cast<int32_t>(v));
              words[w.word].mask |= w.mask;
              words[w.word].bits |= w.bits;
              fixed = true;
            }
          } catch (const lang::EvalError&) {
            // raised per state, with the state in the message
          }
        }
        fixed_assign_.push_back(fixed ? 1 : 0);
      }
      for (uint32_t wd = 0; wd < enc_.words(); ++wd)
        if (words[wd].mask != 0) fixed_writes_.push_back({wd, words[wd].mask, words[wd].bits});
      plan.end = static_cast<uint32_t>(fixed_writes_.size());
      plans_.push_back(plan);
    }
  }
}

double Explorer::eval_prob(const lang::CompiledExpr& e, std::span<const int32_t> vars,
                           SourceRange r) {
  if (e.empty()) return 1.0;
  double p;
  try {
    p = e.eval_double(vars);
  } catch (const lang::EvalError& err) {
    located(prog_, r, err.message + " in state " + valuation_text(prog_, vars));
  }
  if (!(p >= 0) || std::isinf(p))
    located(prog_, r,
            "update probability " + std::to_string(p) + " is not a valid probability in state " +
                valuation_text(prog_, vars));
  return p;
}

Rational Explorer::eval_prob_exact(const lang::CompiledExpr& e, std::span<const int32_t> vars,
                                   SourceRange r) {
  if (e.empty()) return Rational(1);
  Rational p;
  try {
    p = e.eval_exact(vars).as_rational();
  } catch (const lang::EvalError& err) {
    located(prog_, r, err.message + " in state " + valuation_text(prog_, vars));
  }
  if (p.sign() < 0)
    located(prog_, r,
            "update probability " + p.to_string() + " is not a valid probability in state " +
                valuation_text(prog_, vars));
  return p;
}

// A choice's branches are built at the end of the arena, starting from the source state with
// probability 1; each command of the choice multiplies them by its updates.
void Explorer::begin_choice(uint32_t action) {
  choices_.push_back({action, arena_.size(), 0});
  fresh_choice_ = true;
}

void Explorer::end_choice() {
  if (fresh_choice_) {  // no command: the source state itself (a deadlock's self-loop)
    arena_.keys.insert(arena_.keys.end(), src_key_.begin(), src_key_.end());
    arena_.prob.push_back(1.0);
    if (exact_) arena_.q.emplace_back(1);
  }
  choices_.back().end = arena_.size();
}

// Multiplies the branches of the current choice by the updates of c.
void Explorer::add_command_branches(const CompiledCommand& c, std::span<const int32_t> src) {
  const size_t words = enc_.words();
  const size_t first = choices_.back().first;
  // The branches so far: the source state alone for the choice's first command, else the
  // choice's branches, moved aside.
  const uint64_t* base_keys = src_key_.data();
  const double* base_p = &kOne;
  const Rational* base_q = &qone_;
  size_t nbase = 1;
  if (!fresh_choice_) {
    next_.clear();
    next_.keys.assign(arena_.keys.begin() + static_cast<ptrdiff_t>(first * words),
                      arena_.keys.end());
    next_.prob.assign(arena_.prob.begin() + static_cast<ptrdiff_t>(first), arena_.prob.end());
    arena_.keys.resize(first * words);
    arena_.prob.resize(first);
    if (exact_) {
      next_.q.assign(std::make_move_iterator(arena_.q.begin() + static_cast<ptrdiff_t>(first)),
                     std::make_move_iterator(arena_.q.end()));
      arena_.q.resize(first);
    }
    base_keys = next_.keys.data();
    base_p = next_.prob.data();
    base_q = next_.q.data();
    nbase = next_.prob.size();
  }
  fresh_choice_ = false;
  const auto ci = static_cast<size_t>(&c - prog_.commands.data());
  double sum = 0;
  if (exact_) qsum_ = Rational(0);
  for (const auto& u : c.updates) {
    double p;
    if (exact_) {
      qp_ = eval_prob_exact(u.prob, src, u.prob.empty() ? u.range : u.prob.range());
      qsum_ += qp_;
      p = qp_.to_double();
      if (qp_.is_zero()) continue;
    } else {
      p = eval_prob(u.prob, src, u.prob.empty() ? u.range : u.prob.range());
      sum += p;
      if (p == 0) continue;
    }
    // Assignments read the source state; modules write disjoint variables. Those of a
    // constant in range were turned into writes once (build_update_plans).
    const uint32_t ui = update_base_[ci] + static_cast<uint32_t>(&u - c.updates.data());
    const uint8_t* fixed = fixed_assign_.data() + plans_[ui].assign_first;
    writes_.assign(fixed_writes_.begin() + plans_[ui].first,
                   fixed_writes_.begin() + plans_[ui].end);
    for (size_t j = 0; j < u.assignments.size(); ++j) {
      if (fixed[j]) continue;
      const auto& a = u.assignments[j];
      int64_t v;
      try {
        v = int_of(a.value, src);
      } catch (const lang::EvalError& err) {
        located(prog_, a.range, err.message + " in state " + valuation_text(prog_, src));
      }
      const auto& var = prog_.vars[a.var];
      if (v < var.low || v > var.high)
        located(prog_, a.range,
                "variable '" + var.name + "' would take value " + std::to_string(v) +
                    ", outside its range [" + std::to_string(var.low) + ".." +
                    std::to_string(var.high) + "], in state " + valuation_text(prog_, src));
      writes_.push_back(enc_.write(a.var, static_cast<int32_t>(v)));
    }
    for (size_t b = 0; b < nbase; ++b) {
      const size_t at = arena_.keys.size();
      arena_.keys.insert(arena_.keys.end(), base_keys + b * words, base_keys + (b + 1) * words);
      for (const auto& w : writes_) w.apply(arena_.keys.data() + at);
      arena_.prob.push_back(base_p[b] * p);
      if (exact_) arena_.q.push_back(base_q[b] * qp_);
    }
  }
  if (exact_) {
    // Exact mode: the sum must be exactly 1 (PRISM's exact engine checks the same).
    if (qsum_ != Rational(1))
      located(prog_, c.range,
              "update probabilities sum to " + qsum_.to_string() + ", not 1, in state " +
                  valuation_text(prog_, src) + " (exact arithmetic)");
  } else if (std::fabs(sum - 1.0) > 1e-6) {
    located(prog_, c.range,
            "update probabilities sum to " + std::to_string(sum) + ", not 1, in state " +
                valuation_text(prog_, src));
  }
}

uint32_t Explorer::intern(std::span<const int32_t> vars, std::vector<uint32_t>* queue) {
  key_.resize(enc_.words());
  enc_.pack(vars, key_.data());
  bool inserted = false;
  uint32_t id = store_->intern(key_.data(), inserted);
  (void)queue;
  if (inserted) check_limits();
  return id;
}

void Explorer::check_limits() {
  uint32_t n = store_->size();
  if (opts_.max_states && n > opts_.max_states)
    throw Error::limit("limit reached: more than " + std::to_string(opts_.max_states) +
                       " states while building the model (raise --max-states)");
  if ((n & 0xFFFF) == 0) {
    if (opts_.memory_limit && current_rss_bytes() > opts_.memory_limit)
      throw Error::limit("limit reached: memory above --memory-limit after " + std::to_string(n) +
                         " states while building the model (raise --memory-limit)");
    if (opts_.timeout_seconds > 0 && timer_.seconds() > opts_.timeout_seconds)
      throw Error::limit("limit reached: --timeout of " + std::to_string(opts_.timeout_seconds) +
                         " s after " + std::to_string(n) + " states while building the model");
    if (opts_.progress && (n & 0x3FFFF) == 0)
      opts_.progress("building: " + std::to_string(n) + " states");
  }
}

void Explorer::explore_state(uint32_t s, std::span<const int32_t> vars) {
  auto guard = [&](const CompiledCommand& c) {
    try {
      return bool_of(c.guard, vars);
    } catch (const lang::EvalError& err) {
      located(prog_, c.guard.range(), err.message + " in state " + valuation_text(prog_, vars));
    }
  };
  // This state's choices and branches follow those of the earlier states of the batch.
  const size_t c0 = choices_.size(), b0 = arena_.size();
  // Enabled commands, found through each module's index on one variable's value.
  unlabelled_.clear();
  touched_.clear();
  const uint32_t nmod = static_cast<uint32_t>(prog_.module_names.size());
  for (uint32_t m = 0; m < nmod; ++m) {
    const ModuleIndex& ix = index_[m];
    const std::vector<uint32_t>* cands =
        ix.var < 0 ? &ix.all
                   : &ix.by_value[static_cast<size_t>(vars[static_cast<size_t>(ix.var)] - ix.low)];
    if (covered_[m]) {
      // Every action of this module synchronises with an earlier one: only actions some
      // earlier module enabled can fire, so only their commands need their guards tested.
      follow_.clear();
      for (uint32_t a : touched_) {
        const auto& mine = module_action_cmds_[size_t{a} * nmod + m];
        follow_.insert(follow_.end(), mine.begin(), mine.end());
      }
      if (follow_.size() < cands->size()) cands = &follow_;
    }
    for (uint32_t ci : *cands) {
      const auto& c = prog_.commands[ci];
      const PackedTest& pt = packed_tests_[ci];
      if (pt.never) continue;
      bool ok = true;
      for (uint32_t k = pt.first; k < pt.end && ok; ++k)
        ok = (src_key_[packed_words_[k].word] & packed_words_[k].mask) == packed_words_[k].bits;
      if (!ok || !guard(c)) continue;
      if (c.action == 0) {
        unlabelled_.push_back(ci);
        continue;
      }
      auto& list = enabled_[size_t{c.action} * nmod + m];
      if (stamp_[c.action] != s + 1) {
        stamp_[c.action] = s + 1;
        touched_.push_back(c.action);
      }
      list.push_back(ci);
    }
  }
  for (uint32_t ci : unlabelled_) {
    begin_choice(0);
    add_command_branches(prog_.commands[ci], vars);
    end_choice();
  }
  std::sort(touched_.begin(), touched_.end());
  std::vector<const std::vector<uint32_t>*>& enabled = enabled_lists_;
  for (uint32_t a : touched_) {
    enabled.clear();
    bool ok = !sync_modules_[a].empty();
    for (uint32_t m : sync_modules_[a]) {
      const auto& list = enabled_[size_t{a} * nmod + m];
      if (list.empty()) {
        ok = false;
        break;
      }
      enabled.push_back(&list);
    }
    if (ok) {
      pick_.assign(enabled.size(), 0);
      while (true) {
        begin_choice(a);
        for (size_t k = 0; k < enabled.size(); ++k)
          add_command_branches(prog_.commands[(*enabled[k])[pick_[k]]], vars);
        end_choice();
        size_t k = 0;
        while (k < pick_.size() && ++pick_[k] == enabled[k]->size()) pick_[k++] = 0;
        if (k == pick_.size()) break;
      }
    }
    for (uint32_t m : sync_modules_[a]) enabled_[size_t{a} * nmod + m].clear();
  }
  const bool dead = choices_.size() == c0;
  if (dead) {
    deadlocks_.push_back(s);
    if (!opts_.fix_deadlocks)
      throw Error::input(prog_.file_name + ": error: deadlock in state " +
                         valuation_text(prog_, vars) +
                         " (no command is enabled; drop --no-fix-deadlocks to add self-loops)");
    begin_choice(0);
    end_choice();
  }
  // Transition rewards of each choice, from the source state and the choice's action.
  const size_t nrew = prog_.rewards.size();
  choice_rewards_.resize(choices_.size() * nrew, 0.0);
  if (exact_) choice_qrewards_.resize(choices_.size() * nrew, Rational());
  for (size_t r = 0; r < nrew && !dead; ++r) {
    if (!prog_.rewards[r].has_transition_items) continue;
    for (size_t k = c0; k < choices_.size(); ++k) {
      for (const auto& item : prog_.rewards[r].items) {
        if (!item.transition || item.action != choices_[k].action) continue;
        try {
          if (exact_) {
            if (bool_of(item.guard, vars)) {
              choice_qrewards_[k * nrew + r] += exact_reward(item, vars);
              choice_rewards_[k * nrew + r] = choice_qrewards_[k * nrew + r].to_double();
            }
          } else if (item.guard.eval_bool(vars)) {
            choice_rewards_[k * nrew + r] += reward_value(item, vars);
          }
        } catch (const lang::EvalError& err) {
          located(prog_, item.range, err.message + " in state " + valuation_text(prog_, vars));
        }
      }
    }
  }
  const size_t nch = choices_.size() - c0;
  if (prog_.type == lang::ast::ModelType::Dtmc && nch > 1) {
    // PRISM resolves a DTMC's overlapping commands uniformly at random. The branches of all
    // choices lie side by side in the arena: one choice over all of them.
    double w = 1.0 / static_cast<double>(nch);
    for (size_t b = b0; b < arena_.size(); ++b) arena_.prob[b] *= w;
    for (size_t r = 0; r < nrew; ++r) {
      double sum = 0;
      for (size_t k = c0; k < choices_.size(); ++k) sum += choice_rewards_[k * nrew + r] * w;
      choice_rewards_[c0 * nrew + r] = sum;
    }
    choice_rewards_.resize((c0 + 1) * nrew);
    if (exact_) {
      // The doubles are the rounded rationals, as everywhere in exact mode.
      const Rational qw(1, static_cast<int64_t>(nch));
      for (size_t b = b0; b < arena_.size(); ++b) {
        arena_.q[b] *= qw;
        arena_.prob[b] = arena_.q[b].to_double();
      }
      for (size_t r = 0; r < nrew; ++r) {
        Rational sum;
        for (size_t k = c0; k < choices_.size(); ++k) sum += choice_qrewards_[k * nrew + r] * qw;
        choice_qrewards_[c0 * nrew + r] = sum;
        choice_rewards_[c0 * nrew + r] = sum.to_double();
      }
      choice_qrewards_.resize((c0 + 1) * nrew);
    }
    choices_.resize(c0 + 1);
    choices_[c0] = {0, b0, arena_.size()};
  }
  // The successors' hashes now, their table slots prefetched: the batch's lookups (in
  // finish_state) then find them in the cache instead of waiting for each in turn.
  const size_t words = enc_.words();
  hashes_.resize(arena_.size());
  for (size_t b = b0; b < arena_.size(); ++b) {
    hashes_[b] = store_->hash(arena_.keys.data() + b * words);
    store_->prefetch_hash(hashes_[b]);
  }
}

// Interns the successors of one explored state (its choices [c0, c1) of the batch) and
// appends its rows. Successors are numbered in generation order (PRISM's discovery order),
// before any reordering of the choices.
void Explorer::finish_state(size_t c0, size_t c1) {
  const size_t words = enc_.words();
  const size_t nrew = prog_.rewards.size();
  const size_t b0 = choices_[c0].first, b1 = choices_[c1 - 1].end;
  succ_.resize(arena_.size());
  for (size_t b = b0; b < b1; ++b) {
    bool inserted = false;
    succ_[b] = store_->intern(arena_.keys.data() + b * words, hashes_[b], inserted);
    if (inserted) check_limits();
  }
  choice_order_.resize(c1 - c0);
  std::iota(choice_order_.begin(), choice_order_.end(), c0);
  if (prog_.type == lang::ast::ModelType::Pomdp)
    std::stable_sort(choice_order_.begin(), choice_order_.end(),
                     [&](size_t x, size_t y) { return choices_[x].action < choices_[y].action; });
  for (size_t ci : choice_order_) {
    const Choice& ch = choices_[ci];
    if (exact_)
      add_exact_row(ch);
    else
      add_row(ch);
    row_start_.push_back(cols_.size());
    actions_.push_back(ch.action);
    for (size_t r = 0; r < nrew; ++r) {
      if (!prog_.rewards[r].has_transition_items) continue;
      trans_rewards_[r].push_back(choice_rewards_[ci * nrew + r]);
      if (exact_) qtrans_rewards_[r].push_back(choice_qrewards_[ci * nrew + r]);
    }
  }
  group_start_.push_back(static_cast<uint32_t>(actions_.size()));
}

// Explores states [s0, s1) (all interned already), then interns their successors and appends
// their rows in state order: the ids, rows and errors are those of one state at a time, but
// the table slots of a whole batch are prefetched before the first lookup.
void Explorer::explore_batch(uint32_t s0, uint32_t s1, std::vector<int32_t>& vars) {
  choices_.clear();
  arena_.clear();
  choice_rewards_.clear();
  choice_qrewards_.clear();
  batch_choices_.assign(1, 0);
  std::exception_ptr failed;
  for (uint32_t s = s0; s < s1; ++s) {
    std::copy_n(store_->key(s), enc_.words(), src_key_.begin());
    enc_.unpack(src_key_.data(), vars);
    try {
      explore_state(s, vars);
    } catch (...) {
      // Reported after the earlier states' successors, as without batching (one of them may
      // reach a limit first).
      failed = std::current_exception();
      break;
    }
    batch_choices_.push_back(choices_.size());
  }
  for (size_t k = 0; k + 1 < batch_choices_.size(); ++k)
    finish_state(batch_choices_[k], batch_choices_[k + 1]);
  if (failed) std::rethrow_exception(failed);
}

// One row's entries from the choice's branches: sorted by successor, duplicates summed.
void Explorer::add_row(const Choice& ch) {
  row_.clear();
  for (size_t b = ch.first; b < ch.end; ++b) row_.emplace_back(succ_[b], arena_.prob[b]);
  // By (successor, probability): equal successors are summed in ascending order of their
  // probabilities. Rows are short, so by insertion.
  if (row_.size() > 32) {
    std::sort(row_.begin(), row_.end());
  } else {
    for (size_t k = 1; k < row_.size(); ++k) {
      const auto x = row_[k];
      size_t j = k;
      for (; j > 0 && x < row_[j - 1]; --j) row_[j] = row_[j - 1];
      row_[j] = x;
    }
  }
  size_t w = 0;
  for (size_t k = 0; k < row_.size(); ++k) {
    if (w > 0 && row_[w - 1].first == row_[k].first)
      row_[w - 1].second += row_[k].second;
    else
      row_[w++] = row_[k];
  }
  row_.resize(w);
  for (auto [c, p] : row_) {
    cols_.push_back(c);
    vals_.push_back(p);
  }
}

// Exact mode: the same from the rational probabilities, summed exactly; the doubles are the
// rounded sums.
void Explorer::add_exact_row(const Choice& ch) {
  qrow_.clear();
  for (size_t b = ch.first; b < ch.end; ++b) qrow_.emplace_back(succ_[b], arena_.q[b]);
  std::sort(qrow_.begin(), qrow_.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  size_t w = 0;
  for (size_t k = 0; k < qrow_.size(); ++k) {
    if (w > 0 && qrow_[w - 1].first == qrow_[k].first)
      qrow_[w - 1].second += qrow_[k].second;
    else
      qrow_[w++] = qrow_[k];
  }
  qrow_.resize(w);
  for (auto& [c, p] : qrow_) {
    cols_.push_back(c);
    vals_.push_back(p.to_double());
    qvals_.push_back(std::move(p));
  }
}

std::vector<uint32_t> Explorer::initial_states() {
  std::vector<uint32_t> init;
  std::vector<int32_t> vars(nvars_);
  if (!prog_.has_init_block) {
    for (size_t i = 0; i < nvars_; ++i) vars[i] = prog_.vars[i].init;
    init.push_back(intern(vars, nullptr));
    return init;
  }
  // Enumerate every valuation in the variables' ranges that satisfies the init block.
  double combos = 1;
  for (const auto& v : prog_.vars) combos *= static_cast<double>(v.high - v.low + 1);
  if (combos > 1e8)
    throw Error::unsupported("init ... endinit over more than 10^8 variable valuations");
  for (size_t i = 0; i < nvars_; ++i) vars[i] = prog_.vars[i].low;
  while (true) {
    bool ok;
    try {
      ok = bool_of(prog_.init, vars);
    } catch (const lang::EvalError& err) {
      located(prog_, prog_.init.range(), err.message);
    }
    if (ok) init.push_back(intern(vars, nullptr));
    size_t i = nvars_;
    while (i > 0) {
      --i;
      if (vars[i] < prog_.vars[i].high) {
        ++vars[i];
        break;
      }
      vars[i] = prog_.vars[i].low;
      if (i == 0) i = SIZE_MAX;
      if (i == SIZE_MAX) break;
    }
    if (i == SIZE_MAX || nvars_ == 0) break;
  }
  if (init.empty()) located(prog_, prog_.init.range(), "the init block is satisfied by no state");
  return init;
}

BuildResult Explorer::run() {
  BuildResult res;
  std::vector<uint32_t> init = initial_states();
  std::vector<int32_t> vars(nvars_);
  src_key_.resize(enc_.words());
  constexpr uint32_t kBatch = 16;
  for (uint32_t s = 0; s < store_->size();) {
    // States known now: the batch never waits for a successor found within it.
    const uint32_t s1 = std::min(store_->size(), s + kBatch);
    explore_batch(s, s1, vars);
    s = s1;
  }
  const uint32_t n = store_->size();
  require_entries(cols_.size());  // before the final arrays take their memory
  store_->drop_table();
  arena_ = {};
  next_ = {};
  // The blocks mapped ahead are not needed any more and would sit beside the final arrays.
  group_start_.drop_spare();
  row_start_.drop_spare();
  cols_.drop_spare();
  actions_.drop_spare();
  vals_.drop_spare();
  if (prog_.type == lang::ast::ModelType::Dtmc) actions_.clear();  // kept for no DTMC (below)

  // PRISM's state order: lexicographic in the variables' values, which is the order of the
  // packed keys.
  std::vector<uint32_t> order;
  if (opts_.sort_states && nvars_ > 0) {
    order = store_->sorted_ids(enc_);
  } else {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
  }
  std::vector<uint32_t> new_id(n);
  for (uint32_t i = 0; i < n; ++i) new_id[order[i]] = i;

  Model& m = res.model;
  m.type = prog_.type == lang::ast::ModelType::Dtmc    ? ModelType::Dtmc
           : prog_.type == lang::ast::ModelType::Pomdp ? ModelType::Pomdp
                                                       : ModelType::Mdp;
  m.action_names = prog_.action_names;
  // The valuations first: the packed keys are then freed before the transitions are copied.
  for (const auto& v : prog_.vars) {
    m.variable_names.push_back(v.name);
    m.variable_is_bool.push_back(v.type == lang::ast::Type::Bool ? 1 : 0);
  }
  // They stay packed: the model keeps the store's words, in the new order.
  m.valuations = Valuations(enc_);
  m.valuations.reserve(n);
  for (uint32_t ns = 0; ns < n; ++ns) {
    if (ns + 16 < n) __builtin_prefetch(store_->key(order[ns + 16]));
    m.valuations.push_packed(store_->key(order[ns]));
  }
  store_.reset();

  auto& mx = m.matrix;
  const uint32_t nrows = static_cast<uint32_t>(row_start_.size() - 1);
  const uint64_t nnz = cols_.size();
  if (!exact_) {
    // The columns are renumbered in place, in exploration order: there the successors of
    // consecutive states lie close together, so new_id is read almost sequentially (in the
    // new order each read would be a cache miss). The rows are sorted after the copy.
    for (uint64_t k = 0; k < nnz; ++k) cols_[k] = new_id[cols_[k]];
  } else {
    // Exact mode renumbers and sorts the rows in place first (the rationals move with them).
    for (uint32_t r = 0; r < nrows; ++r) {
      qrow_.clear();
      for (uint64_t k = row_start_[r]; k < row_start_[r + 1]; ++k)
        qrow_.emplace_back(new_id[cols_[k]], std::move(qvals_[k]));
      std::sort(qrow_.begin(), qrow_.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      uint64_t k = row_start_[r];
      for (auto& [c, q] : qrow_) {
        cols_[k] = c;
        vals_.set(k, q.to_double());
        qvals_[k++] = std::move(q);
      }
    }
  }
  // The rows in the new state order, each array appended to (never zero-filled) and each
  // source freed once copied: the structure, then the values, then the columns, so that at
  // most the old columns, the old values (4-byte indices while compact) and the new values
  // exist at once.
  mx.group_start.clear();
  reserve_huge(mx.group_start, size_t{n} + 1);
  mx.row_start.clear();
  reserve_huge(mx.row_start, size_t{nrows} + 1);
  const Prefault pf_rows(mx.row_start.data(), mx.row_start.capacity() * sizeof(mx.row_start[0]),
                         threads_ > 1);
  mx.group_start.push_back(0);
  mx.row_start.push_back(0);
  // A DTMC's row actions are used by nothing (its .tra has none, its rewards are built): none
  // are kept, 4 bytes per state.
  const bool actions = m.type != ModelType::Dtmc;
  bool row_values = actions;  // per-row arrays to copy after the structure
  for (const auto& rw : prog_.rewards) row_values = row_values || rw.has_transition_items;
  // Where each new state's entries begin among the old ones. The states are visited in the
  // new order, i.e. at random in the old arrays: finding a state's old rows costs dependent
  // cache misses (group_start_, then row_start_), paid once here, not once per array copied.
  // Likewise its first old row, for the per-row arrays, which are copied after the old
  // structure is freed (the actions beside the old and new offsets were the peak of
  // consensus' build).
  std::vector<uint32_t> entry_from;  // < kMaxEntries (require_entries above)
  reserve_huge(entry_from, n);
  std::vector<uint32_t> row_from;
  if (row_values) reserve_huge(row_from, n);
  constexpr uint32_t kAhead = 16;  // prefetch distance: group_start_, then its rows
  for (uint32_t ns = 0; ns < n; ++ns) {
    if (ns + kAhead < n) group_start_.prefetch(order[ns + kAhead]);
    if (ns + kAhead / 2 < n) row_start_.prefetch(group_start_[order[ns + kAhead / 2]]);
    const uint32_t os = order[ns];
    const uint32_t r0 = group_start_[os], r1 = group_start_[os + 1];
    entry_from.push_back(static_cast<uint32_t>(row_start_[r0]));
    if (row_values) row_from.push_back(r0);
    for (uint32_t r = r0; r < r1; ++r)
      mx.row_start.push_back(
          static_cast<uint32_t>(mx.row_start.back() + (row_start_[r + 1] - row_start_[r])));
    mx.group_start.push_back(static_cast<uint32_t>(mx.row_start.size() - 1));
  }
  row_start_.clear();
  group_start_.clear();
  std::shared_ptr<ExactModel> ex;
  if (exact_) {
    ex = std::make_shared<ExactModel>();
    ex->rewards.resize(prog_.rewards.size());
  }
  // Per-row values in the new state order.
  auto permute_choices = [&](auto& from, auto& to) {
    reserve_huge(to, nrows);
    const Prefault pf(to.data(), to.capacity() * sizeof(to[0]), threads_ > 1);
    for (uint32_t ns = 0; ns < n; ++ns) {
      if constexpr (requires { from.prefetch(0); })
        if (ns + kAhead < n) from.prefetch(row_from[ns + kAhead]);
      const uint32_t r0 = row_from[ns], r1 = r0 + mx.num_choices(ns);
      for (uint32_t r = r0; r < r1; ++r) to.push_back(std::move(from[r]));
    }
  };
  if (actions) {
    permute_choices(actions_, m.choice_action);
    actions_.clear();
  }
  m.rewards.resize(prog_.rewards.size());
  for (size_t rw = 0; rw < prog_.rewards.size(); ++rw) {
    m.rewards[rw].name = prog_.rewards[rw].name;
    if (!prog_.rewards[rw].has_transition_items) continue;
    permute_choices(trans_rewards_[rw], m.rewards[rw].choice);
    release(trans_rewards_[rw]);
    if (ex) {
      permute_choices(qtrans_rewards_[rw], ex->rewards[rw].choice);
      release(qtrans_rewards_[rw]);
    }
  }
  release(row_from);
  // What needs the renumbering, then the renumbering itself freed (8 bytes per state) before
  // the transitions' copies, the build's peak; the discovery order is new_id itself, and only
  // the POMDP fixed-grid method asks for it.
  for (uint32_t s : init) m.initial_states.push_back(new_id[s]);
  std::sort(m.initial_states.begin(), m.initial_states.end());
  Bitset init_set(n), dead(n);
  for (uint32_t s : m.initial_states) init_set.set(s);
  for (uint32_t s : deadlocks_) dead.set(new_id[s]);
  const uint32_t first_deadlock = deadlocks_.empty() ? 0 : new_id[deadlocks_[0]];
  if (m.type == ModelType::Pomdp) res.discovery_order = std::move(new_id);
  release(new_id);
  release(order);
  // Calls f(k) for each old entry index k in the new order, prefetch(k) for the first entry
  // of a state kAhead states ahead.
  auto for_each_entry = [&](auto&& f, auto&& prefetch) {
    for (uint32_t ns = 0; ns < n; ++ns) {
      if (ns + kAhead < n) prefetch(entry_from[ns + kAhead]);
      const uint64_t len = mx.row_start[mx.group_start[ns + 1]] - mx.row_start[mx.group_start[ns]];
      for (uint64_t k = entry_from[ns]; k < entry_from[ns] + len; ++k) f(k);
    }
  };
  mx.vals.clear();
  reserve_huge(mx.vals, nnz);
  std::optional<Prefault> pf_vals;
  pf_vals.emplace(mx.vals.data(), nnz * sizeof(double), threads_ > 1);
  for_each_entry([&](uint64_t k) { mx.vals.push_back(vals_[k]); },
                 [&](uint64_t k) { vals_.prefetch(k); });
  vals_.clear();
  if (exact_) {
    ex->probs.reserve(nnz);
    for_each_entry([&](uint64_t k) { ex->probs.push_back(std::move(qvals_[k])); },
                   [](uint64_t /*k*/) {});
    release(qvals_);
  }
  mx.cols.clear();
  reserve_huge(mx.cols, nnz);
  pf_vals.reset();
  const Prefault pf_cols(mx.cols.data(), nnz * sizeof(uint32_t), threads_ > 1);
  for_each_entry([&](uint64_t k) { mx.cols.push_back(cols_[k]); },
                 [&](uint64_t k) { cols_.prefetch(k); });
  cols_.clear();
  release(entry_from);
  if (!exact_)
    for (uint32_t r = 0; r < nrows; ++r)
      sort_row(mx.cols.data() + mx.row_start[r], mx.vals.data() + mx.row_start[r],
               mx.row_start[r + 1] - mx.row_start[r]);

  m.labels["init"] = std::move(init_set);
  m.labels["deadlock"] = std::move(dead);

  // State rewards and labels from each state's valuation.
  for (size_t r = 0; r < prog_.rewards.size(); ++r)
    if (prog_.rewards[r].has_state_items) {
      m.rewards[r].state.assign(n, 0.0);
      if (ex) ex->rewards[r].state.assign(n, Rational());
    }
  std::vector<Bitset> labels(prog_.labels.size(), Bitset(n));
  // States [s0, s1) on one thread each; the ranges start at multiples of 64, so no two threads
  // write the same word of a label's bitset.
  auto label_states = [&](uint32_t s0, uint32_t s1) {
    std::vector<int32_t> v(nvars_);  // the values of state s
    for (uint32_t s = s0; s < s1; ++s) {
      m.valuations.unpack(s, v);
      for (size_t r = 0; r < prog_.rewards.size(); ++r) {
        for (const auto& item : prog_.rewards[r].items) {
          if (item.transition) continue;
          try {
            if (ex) {
              if (bool_of(item.guard, v)) {
                ex->rewards[r].state[s] += exact_reward(item, v);
                m.rewards[r].state[s] = ex->rewards[r].state[s].to_double();
              }
            } else if (item.guard.eval_bool(v)) {
              m.rewards[r].state[s] += reward_value(item, v);
            }
          } catch (const lang::EvalError& err) {
            located(prog_, item.range, err.message + " in state " + valuation_text(prog_, v));
          }
        }
      }
      for (size_t l = 0; l < prog_.labels.size(); ++l) {
        try {
          if (bool_of(prog_.labels[l].second, v)) labels[l].set(s);
        } catch (const lang::EvalError& err) {
          located(prog_, prog_.labels[l].second.range(), err.message);
        }
      }
    }
  };
  {
    const uint32_t half = threads_ > 1 && n >= 65536 ? (n / 2) & ~63u : n;
    std::exception_ptr second;
    std::thread other;
    if (half < n)
      other = std::thread([&] {
        try {
          label_states(half, n);
        } catch (...) {
          second = std::current_exception();
        }
      });
    std::exception_ptr first;
    try {
      label_states(0, half);
    } catch (...) {
      first = std::current_exception();
    }
    if (other.joinable()) other.join();
    // The error of the first failing state, as one thread would report it.
    if (first) std::rethrow_exception(first);
    if (second) std::rethrow_exception(second);
  }
  for (size_t l = 0; l < prog_.labels.size(); ++l)
    m.labels[prog_.labels[l].first] = std::move(labels[l]);
  std::vector<int32_t> v(nvars_);  // the values of a state

  if (m.type == ModelType::Pomdp) {
    m.observable_names = prog_.observable_names;
    std::map<std::vector<int32_t>, uint32_t> obs_ids;
    m.observation.resize(n);
    std::vector<int32_t> o(prog_.observables.size());
    for (uint32_t s = 0; s < n; ++s) {
      m.valuations.unpack(s, v);
      for (size_t k = 0; k < o.size(); ++k) {
        lang::Value val;
        try {
          val = value_of(prog_.observables[k], v);
        } catch (const lang::EvalError& err) {
          located(prog_, prog_.observables[k].range(),
                  err.message + " in state " + valuation_text(prog_, v));
        }
        o[k] =
            static_cast<int32_t>(val.type == lang::ast::Type::Double ? std::lround(val.d) : val.i);
      }
      auto [it, inserted] = obs_ids.emplace(o, static_cast<uint32_t>(obs_ids.size()));
      if (inserted)
        m.observation_valuations.insert(m.observation_valuations.end(), o.begin(), o.end());
      m.observation[s] = it->second;
    }
    m.num_observations = static_cast<uint32_t>(obs_ids.size());
    // States with one observation must offer the same actions (PRISM checks this too).
    std::vector<int64_t> first_state(m.num_observations, -1);
    for (uint32_t s = 0; s < n; ++s) {
      uint32_t ob = m.observation[s];
      if (first_state[ob] < 0) {
        first_state[ob] = s;
        continue;
      }
      uint32_t t = static_cast<uint32_t>(first_state[ob]);
      bool same = mx.num_choices(s) == mx.num_choices(t);
      for (uint32_t k = 0; same && k < mx.num_choices(s); ++k)
        same = m.choice_action[mx.first_row(s) + k] == m.choice_action[mx.first_row(t) + k];
      if (!same) {
        std::vector<int32_t> vs(nvars_), vt(nvars_);
        m.valuations.unpack(s, vs);
        m.valuations.unpack(t, vt);
        throw Error::input(prog_.file_name + ": error: states " + valuation_text(prog_, vt) +
                           " and " + valuation_text(prog_, vs) +
                           " have the same observation but different available actions");
      }
    }
  }

  res.exact = std::move(ex);
  res.stats.states = n;
  res.stats.choices = mx.num_rows();
  res.stats.transitions = mx.num_entries();
  res.stats.initial_states = static_cast<uint32_t>(m.initial_states.size());
  res.stats.deadlocks = static_cast<uint32_t>(deadlocks_.size());
  res.stats.seconds = timer_.seconds();
  if (!deadlocks_.empty()) {
    m.valuations.unpack(first_deadlock, v);
    res.warnings.push_back("warning: " + std::to_string(deadlocks_.size()) + " deadlock state" +
                           (deadlocks_.size() > 1 ? "s" : "") +
                           " found and fixed by self-loops (first: " + valuation_text(prog_, v) +
                           ")");
  }
  return res;
}

}  // namespace

BuildResult build_model(const CheckedProgram& prog, const BuildOptions& opts) {
  BuildResult r = Explorer(prog, opts).run();
  // What exploration and the final copy freed into the allocator's heap below its top stays
  // resident beside the model otherwise (25 MB of crowds' 175 MB when its check began).
  malloc_trim(0);
  return r;
}

}  // namespace recur::model::build
