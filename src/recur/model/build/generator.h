#pragma once
// The successors of one state of a checked PRISM program: its enabled commands (found through
// per-module indexes and the guards' `v = c` conjuncts tested on the packed words), PRISM's
// synchronisation of them into choices, the choices' branches as packed successor states with
// their probabilities, and the choices' transition rewards. Both the sequential and the
// parallel explorer drive one Generator per thread; a Generator holds no state ids.
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "recur/lang/program.h"
#include "recur/model/build/builder.h"
#include "recur/model/state_encoding.h"

namespace recur::model::build {

/// "(x=1,b=true)": a state's values for messages.
std::string valuation_text(const lang::CheckedProgram& prog, std::span<const int32_t> v);

/// Throws Error{Input} with the source line of `r` and `msg`.
[[noreturn]] void located(const lang::CheckedProgram& prog, SourceRange r, const std::string& msg);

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

class Generator {
 public:
  Generator(const lang::CheckedProgram& p, const BuildOptions& o, const StateEncoding& enc);

  // A choice of an explored state: action and branches [first, end) in arena().
  struct Choice {
    uint32_t action;
    size_t first, end;
  };
  /// Forgets the choices and branches of the states explored so far (a new batch).
  void clear_batch() {
    choices_.clear();
    arena_.clear();
    choice_rewards_.clear();
    choice_qrewards_.clear();
  }
  /// Frees the scratch arrays (exploration is over).
  void release() {
    arena_ = {};
    next_ = {};
  }
  /// Explores the state packed as `key` with values `vars`: appends its choices, their
  /// branches, their transition rewards (choices x reward structures) and the branches'
  /// hashes (hash_key) after those of the earlier states of the batch. Returns whether the
  /// state is a deadlock: then it has its self-loop (fix_deadlocks), or Error{Input} is thrown.
  bool explore_state(const uint64_t* key, std::span<const int32_t> vars);

  const std::vector<Choice>& choices() const { return choices_; }
  const Branches& arena() const { return arena_; }
  const std::vector<uint64_t>& hashes() const { return hashes_; }
  const std::vector<double>& choice_rewards() const { return choice_rewards_; }
  const std::vector<Rational>& choice_qrewards() const { return choice_qrewards_; }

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
  // A reward must be a finite number; PRISM rejects infinite and NaN rewards at build time.
  double reward_value(const lang::CompiledRewardItem& item, std::span<const int32_t> vars) const {
    double x = item.value.eval_double(vars);
    if (!std::isfinite(x))
      located(prog_, item.value.range(),
              std::string("reward is ") + (std::isnan(x) ? "NaN" : "infinite") + " in state " +
                  valuation_text(prog_, vars));
    return x;
  }

 private:
  void add_command_branches(const lang::CompiledCommand& c, std::span<const int32_t> src);
  void begin_choice(uint32_t action);
  void end_choice();
  double eval_prob(const lang::CompiledExpr& e, std::span<const int32_t> vars, SourceRange r);
  Rational eval_prob_exact(const lang::CompiledExpr& e, std::span<const int32_t> vars,
                           SourceRange r);
  void build_index();
  void build_packed_tests();
  void build_update_plans();

  const lang::CheckedProgram& prog_;
  const BuildOptions& opts_;
  bool exact_ = false;
  StateEncoding enc_;
  // Commands of one module, indexed by the value of the variable most of its guards test
  // with `v = c` conjuncts, so a state only evaluates the guards that can hold.
  struct ModuleIndex {
    int var = -1;
    int32_t low = 0;
    std::vector<std::vector<uint32_t>> by_value;
    std::vector<uint32_t> all;
  };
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
  std::vector<uint64_t> stamp_;                 // per action: visit_ when touched
  uint64_t visit_ = 0;                          // states explored so far
  std::vector<uint32_t> touched_, unlabelled_, follow_;
  std::vector<const std::vector<uint32_t>*> enabled_lists_;
  std::vector<size_t> pick_;
  std::vector<bool> covered_;                              // per module: see explore_state
  std::vector<std::vector<uint32_t>> module_action_cmds_;  // per (action, module)

  std::vector<Choice> choices_;
  std::vector<double> choice_rewards_;     // choices_.size() x number of reward structures
  std::vector<Rational> choice_qrewards_;  // exact mode: parallel to choice_rewards_
  Branches arena_, next_;
  bool fresh_choice_ = false;  // the current choice has no command yet
  static constexpr double kOne = 1.0;
  const Rational qone_{1};
  Rational qp_, qsum_;  // exact mode: scratch of add_command_branches
  std::vector<StateEncoding::Write> writes_;
  const uint64_t* src_key_ = nullptr;  // the packed state being explored
  std::vector<uint64_t> hashes_;       // per branch: its key's hash
};

}  // namespace recur::model::build
