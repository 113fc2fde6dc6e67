// Breadth-first exploration of a checked PRISM program. Each state is unpacked into an array
// of variable values, guards and updates run as compiled code, and successors are packed and
// interned. Commands are indexed by action, so a state only tests the commands of its own
// modules' actions. For DTMCs the choices of a state are merged with equal weight, as PRISM
// does; within a choice, transitions to the same successor are summed.
#include "recur/model/build/builder.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <thread>
#include <tuple>

#include "recur/base/error.h"
#include "recur/base/heap_trim.h"
#include "recur/base/huge_vector.h"
#include "recur/base/prefault.h"
#include "recur/base/timer.h"
#include "recur/model/build/concurrent_store.h"
#include "recur/model/build/generator.h"
#include "recur/model/build/parallel.h"
#include "recur/model/build/probabilities.h"
#include "recur/model/build/state_store.h"

namespace recur::model::build {

namespace {

using lang::CheckedProgram;

size_t current_rss_bytes() {
  std::ifstream f("/proc/self/statm");
  size_t pages = 0, rss = 0;
  if (f >> pages >> rss) return rss * 4096;
  return 0;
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
class Explorer {
 public:
  Explorer(const CheckedProgram& p, const BuildOptions& o)
      : prog_(p),
        opts_(o),
        exact_(o.exact),
        nvars_(p.vars.size()),
        enc_(encoding(p)),
        gen_(p, o, enc_) {
    RECUR_REQUIRE(!o.exact || p.exact, "an exact build needs a program checked in exact mode");
    threads_ = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
    store_ = std::make_unique<StateStore>(enc_.words());
    trans_rewards_.resize(p.rewards.size());
    qtrans_rewards_.resize(p.rewards.size());
    if (exact_) vals_ = ProbabilityColumn(false);  // written in place when renumbering
    set_fault_ahead(threads_ > 1);
  }

  BuildResult run();

 private:
  static StateEncoding encoding(const CheckedProgram& p) {
    std::vector<int32_t> lo, hi;
    for (const auto& v : p.vars) {
      lo.push_back(v.low);
      hi.push_back(v.high);
    }
    return StateEncoding(lo, hi);
  }
  using Choice = Generator::Choice;
  uint32_t intern(std::span<const int32_t> vars);
  void finish_state(size_t c0, size_t c1);
  void explore_batch(uint32_t s0, uint32_t s1, std::vector<int32_t>& vars);
  enum class Outcome { Sequential, Parallel, Redo };
  Outcome explore(bool split, std::vector<uint32_t>& init);
  bool explore_on_threads(uint32_t explored, std::vector<uint32_t>& init);
  void reset();
  void set_fault_ahead(bool ahead) {
    store_->set_fault_ahead(ahead);
    group_start_.set_fault_ahead(ahead);
    row_start_.set_fault_ahead(ahead);
    cols_.set_fault_ahead(ahead);
    actions_.set_fault_ahead(ahead);
    vals_.set_fault_ahead(ahead);
  }
  bool bool_of(const lang::CompiledExpr& e, std::span<const int32_t> vars) const {
    return gen_.bool_of(e, vars);
  }
  lang::Value value_of(const lang::CompiledExpr& e, std::span<const int32_t> vars) const {
    return gen_.value_of(e, vars);
  }
  static Rational exact_reward(const lang::CompiledRewardItem& item,
                               std::span<const int32_t> vars) {
    return Generator::exact_reward(item, vars);
  }
  double reward_value(const lang::CompiledRewardItem& item, std::span<const int32_t> vars) {
    return gen_.reward_value(item, vars);
  }
  void add_row(const Choice& ch);
  void add_exact_row(const Choice& ch);
  void check_limits();
  std::vector<uint32_t> initial_states(
      const std::function<uint32_t(std::span<const int32_t>)>& intern);

  const CheckedProgram& prog_;
  const BuildOptions& opts_;
  bool exact_ = false;
  unsigned threads_ = 1;
  size_t nvars_;
  StateEncoding enc_;
  Generator gen_;
  std::unique_ptr<StateStore> store_;
  Timer timer_;

  std::vector<uint64_t> src_key_;  // the packed state being explored
  std::vector<uint32_t> succ_;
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
  std::vector<uint32_t> deadlocks_;                    // the first is the first in discovery order
  std::vector<uint64_t> key_;
};

uint32_t Explorer::intern(std::span<const int32_t> vars) {
  key_.resize(enc_.words());
  enc_.pack(vars, key_.data());
  bool inserted = false;
  uint32_t id = store_->intern(key_.data(), inserted);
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

// Interns the successors of one explored state (its choices [c0, c1) of the batch) and
// appends its rows. Successors are numbered in generation order (PRISM's discovery order),
// before any reordering of the choices.
void Explorer::finish_state(size_t c0, size_t c1) {
  const size_t words = enc_.words();
  const size_t nrew = prog_.rewards.size();
  const auto& choices = gen_.choices();
  const Branches& arena = gen_.arena();
  const size_t b0 = choices[c0].first, b1 = choices[c1 - 1].end;
  succ_.resize(arena.size());
  for (size_t b = b0; b < b1; ++b) {
    bool inserted = false;
    succ_[b] = store_->intern(arena.keys.data() + b * words, gen_.hashes()[b], inserted);
    if (inserted) check_limits();
  }
  choice_order_.resize(c1 - c0);
  std::iota(choice_order_.begin(), choice_order_.end(), c0);
  if (prog_.type == lang::ast::ModelType::Pomdp)
    std::stable_sort(choice_order_.begin(), choice_order_.end(),
                     [&](size_t x, size_t y) { return choices[x].action < choices[y].action; });
  for (size_t ci : choice_order_) {
    const Choice& ch = choices[ci];
    if (exact_)
      add_exact_row(ch);
    else
      add_row(ch);
    row_start_.push_back(cols_.size());
    actions_.push_back(ch.action);
    for (size_t r = 0; r < nrew; ++r) {
      if (!prog_.rewards[r].has_transition_items) continue;
      trans_rewards_[r].push_back(gen_.choice_rewards()[ci * nrew + r]);
      if (exact_) qtrans_rewards_[r].push_back(gen_.choice_qrewards()[ci * nrew + r]);
    }
  }
  group_start_.push_back(static_cast<uint32_t>(actions_.size()));
}

// Explores states [s0, s1) (all interned already), then interns their successors and appends
// their rows in state order: the ids, rows and errors are those of one state at a time, but
// the table slots of a whole batch are prefetched before the first lookup.
void Explorer::explore_batch(uint32_t s0, uint32_t s1, std::vector<int32_t>& vars) {
  gen_.clear_batch();
  batch_choices_.assign(1, 0);
  std::exception_ptr failed;
  for (uint32_t s = s0; s < s1; ++s) {
    std::copy_n(store_->key(s), enc_.words(), src_key_.begin());
    enc_.unpack(src_key_.data(), vars);
    const size_t b0 = gen_.arena().size();
    try {
      if (gen_.explore_state(src_key_.data(), vars)) deadlocks_.push_back(s);
    } catch (...) {
      // Reported after the earlier states' successors, as without batching (one of them may
      // reach a limit first).
      failed = std::current_exception();
      break;
    }
    // The successors' table slots prefetched: finish_state's lookups then find them in the
    // cache instead of waiting for each in turn.
    const auto& hashes = gen_.hashes();
    for (size_t b = b0; b < hashes.size(); ++b) store_->prefetch_hash(hashes[b]);
    batch_choices_.push_back(gen_.choices().size());
  }
  for (size_t k = 0; k + 1 < batch_choices_.size(); ++k)
    finish_state(batch_choices_[k], batch_choices_[k + 1]);
  if (failed) std::rethrow_exception(failed);
}

// One row's entries from the choice's branches: sorted by successor, duplicates summed.
void Explorer::add_row(const Choice& ch) {
  row_.clear();
  for (size_t b = ch.first; b < ch.end; ++b) row_.emplace_back(succ_[b], gen_.arena().prob[b]);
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
  for (size_t b = ch.first; b < ch.end; ++b) qrow_.emplace_back(succ_[b], gen_.arena().q[b]);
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

std::vector<uint32_t> Explorer::initial_states(
    const std::function<uint32_t(std::span<const int32_t>)>& intern) {
  std::vector<uint32_t> init;
  std::vector<int32_t> vars(nvars_);
  if (!prog_.has_init_block) {
    for (size_t i = 0; i < nvars_; ++i) vars[i] = prog_.vars[i].init;
    init.push_back(intern(vars));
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
    if (ok) init.push_back(intern(vars));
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

// Explores breadth-first on this thread; where the ids need not be PRISM's discovery order
// (the states are sorted, there are no observations, doubles suffice: `split`), hands over to
// the parallel explorer (parallel.h) once the model has BuildOptions::parallel_from_states.
Explorer::Outcome Explorer::explore(bool split, std::vector<uint32_t>& init) {
  init = initial_states([&](std::span<const int32_t> vars) { return intern(vars); });
  std::vector<int32_t> vars(nvars_);
  src_key_.resize(enc_.words());
  constexpr uint32_t kBatch = 16;
  for (uint32_t s = 0; s < store_->size();) {
    if (split && store_->size() >= opts_.parallel_from_states && s % ConcurrentStore::kPage == 0)
      return explore_on_threads(s, init) ? Outcome::Parallel : Outcome::Redo;
    // States known now: the batch never waits for a successor found within it. Batches end
    // at multiples of kBatch, so that s meets the multiples of a page.
    const uint32_t s1 = std::min(store_->size(), (s / kBatch + 1) * kBatch);
    explore_batch(s, s1, vars);
    s = s1;
  }
  return Outcome::Sequential;
}

bool Explorer::explore_on_threads(uint32_t explored, std::vector<uint32_t>& init) {
  Exploration start;
  start.store = std::move(store_);
  start.group_start = std::move(group_start_);
  start.row_start = std::move(row_start_);
  start.cols = std::move(cols_);
  start.vals = std::move(vals_);
  start.actions = std::move(actions_);
  start.trans_rewards = std::move(trans_rewards_);
  start.initial = init;
  start.deadlocks = std::move(deadlocks_);
  auto e =
      build::explore_parallel(prog_, opts_, enc_, threads_, timer_, std::move(start), explored);
  trans_rewards_.assign(prog_.rewards.size(), {});
  if (!e) return false;
  store_ = std::move(e->store);
  group_start_ = std::move(e->group_start);
  row_start_ = std::move(e->row_start);
  cols_ = std::move(e->cols);
  vals_ = std::move(e->vals);
  actions_ = std::move(e->actions);
  for (size_t r = 0; r < e->trans_rewards.size(); ++r)
    trans_rewards_[r] = std::move(e->trans_rewards[r]);
  deadlocks_ = std::move(e->deadlocks);
  init = std::move(e->initial);
  return true;
}

// Empty rows and store, for a sequential exploration from the start.
void Explorer::reset() {
  store_ = std::make_unique<StateStore>(enc_.words());
  group_start_ = Blocks<uint32_t>{0};
  row_start_ = Blocks<uint64_t>{0};
  cols_ = Blocks<uint32_t>();
  vals_ = ProbabilityColumn();
  actions_ = Blocks<uint32_t>();
  trans_rewards_.assign(prog_.rewards.size(), {});
  deadlocks_.clear();
  set_fault_ahead(threads_ > 1);
}

BuildResult Explorer::run() {
  BuildResult res;
  std::vector<uint32_t> init;
  const bool split = threads_ > 1 && !exact_ && opts_.sort_states && nvars_ > 0 &&
                     prog_.type != lang::ast::ModelType::Pomdp;
  // The discovery order (POMDPs only) is new_id of a sequential exploration: POMDPs never
  // split, and a parallel exploration that failed is redone sequentially.
  if (explore(split, init) == Outcome::Redo) {
    reset();
    explore(false, init);
  }
  const uint32_t n = store_->size();
  require_entries(cols_.size());  // before the final arrays take their memory
  store_->drop_table();
  gen_.release();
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
  // One-word keys come out of the sort with their ids: they are the valuations already.
  std::optional<std::vector<uint64_t>> sorted_keys;
  if (opts_.sort_states && nvars_ > 0 && enc_.words() == 1) {
    order = store_->sorted_ids_and_keys(enc_, threads_, sorted_keys.emplace());
    store_.reset();
  } else if (opts_.sort_states && nvars_ > 0) {
    order = store_->sorted_ids(enc_, threads_);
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
  if (sorted_keys) {
    m.valuations = Valuations::from_packed(enc_, std::move(*sorted_keys));
  } else {
    m.valuations = Valuations(enc_);
    m.valuations.reserve(n);
    for (uint32_t ns = 0; ns < n; ++ns) {
      if (ns + 16 < n) __builtin_prefetch(store_->key(order[ns + 16]));
      m.valuations.push_packed(store_->key(order[ns]));
    }
    store_.reset();
  }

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
  trim_free_heap();
  return r;
}

}  // namespace recur::model::build
