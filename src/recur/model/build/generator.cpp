#include "recur/model/build/generator.h"

#include <algorithm>
#include <cmath>

#include "recur/base/error.h"
#include "recur/model/build/state_store.h"

namespace recur::model::build {

using lang::CheckedProgram;
using lang::CompiledCommand;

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

Generator::Generator(const CheckedProgram& p, const BuildOptions& o, const StateEncoding& enc)
    : prog_(p), opts_(o), exact_(o.exact), enc_(enc) {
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
}

void Generator::build_index() {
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

void Generator::build_packed_tests() {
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

void Generator::build_update_plans() {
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

double Generator::eval_prob(const lang::CompiledExpr& e, std::span<const int32_t> vars,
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

Rational Generator::eval_prob_exact(const lang::CompiledExpr& e, std::span<const int32_t> vars,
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
void Generator::begin_choice(uint32_t action) {
  choices_.push_back({action, arena_.size(), 0});
  fresh_choice_ = true;
}

void Generator::end_choice() {
  if (fresh_choice_) {  // no command: the source state itself (a deadlock's self-loop)
    arena_.keys.insert(arena_.keys.end(), src_key_, src_key_ + enc_.words());
    arena_.prob.push_back(1.0);
    if (exact_) arena_.q.emplace_back(1);
  }
  choices_.back().end = arena_.size();
}

// Multiplies the branches of the current choice by the updates of c.
void Generator::add_command_branches(const CompiledCommand& c, std::span<const int32_t> src) {
  const size_t words = enc_.words();
  const size_t first = choices_.back().first;
  // The branches so far: the source state alone for the choice's first command, else the
  // choice's branches, moved aside.
  const uint64_t* base_keys = src_key_;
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

bool Generator::explore_state(const uint64_t* key, std::span<const int32_t> vars) {
  src_key_ = key;
  ++visit_;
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
      if (stamp_[c.action] != visit_) {
        stamp_[c.action] = visit_;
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
  // The successors' hashes now: the caller prefetches their table slots, so that the batch's
  // lookups find them in the cache instead of waiting for each in turn.
  const uint32_t words = enc_.words();
  hashes_.resize(arena_.size());
  for (size_t b = b0; b < arena_.size(); ++b)
    hashes_[b] = hash_key(arena_.keys.data() + b * words, words);
  return dead;
}

}  // namespace recur::model::build
