// Each thread explores whole pages of states (the ids of one page of the ConcurrentStore, up
// to kPage states found by one thread) and appends their rows to its own arrays; the states it
// finds go into its own open page, which it hands to a shared queue when it is full, or
// earlier when another thread has nothing to do. When every thread is idle and the queue is
// empty, the pages are renumbered densely (each thread's pages in the order it explored them)
// and the threads' rows are joined in that order.
#include "recur/model/build/parallel.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <fstream>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include "recur/base/bitset.h"
#include "recur/base/error.h"
#include "recur/model/build/concurrent_store.h"
#include "recur/model/build/generator.h"

namespace recur::model::build {

namespace {

using lang::CheckedProgram;
using Page = std::pair<uint32_t, uint32_t>;  // page, states in it

constexpr uint32_t kPage = ConcurrentStore::kPage;
constexpr uint32_t kBatch = 16;        // states explored before their successors are interned
constexpr uint32_t kMinHandOver = 32;  // states of an open page worth handing to an idle thread

// Stops a thread whose work is void: another failed, or its own error is the sequential
// explorer's to report.
struct Stop {};

size_t current_rss_bytes() {
  std::ifstream f("/proc/self/statm");
  size_t pages = 0, rss = 0;
  if (f >> pages >> rss) return rss * 4096;
  return 0;
}

struct Shared {
  Shared(const CheckedProgram& p, const BuildOptions& o, const StateEncoding& e, unsigned t,
         const Timer& tm)
      : prog(p), opts(o), enc(e), threads(t), timer(tm), store(e.words(), t) {}
  const CheckedProgram& prog;
  const BuildOptions& opts;
  const StateEncoding& enc;
  const unsigned threads;
  const Timer& timer;
  ConcurrentStore store;
  std::mutex m;
  std::condition_variable cv;
  std::deque<Page> queue;  // pages handed over, not explored yet
  unsigned idle = 0;
  bool done = false;
  std::atomic<unsigned> hungry{0};  // threads waiting for a page
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> states{0};  // a lower bound of the states found, for the limits
  std::exception_ptr limit;         // the first --memory-limit or --timeout error
};

// One thread's exploration and its rows.
class Worker {
 public:
  Worker(Shared& sh, unsigned tid) : sh_(sh), tid_(tid), gen_(sh.prog, sh.opts, sh.enc) {
    trans_rewards.resize(sh.prog.rewards.size());
    vars_.resize(sh.prog.vars.size());
  }
  void run();
  uint32_t intern(const uint64_t* key, uint64_t h, bool& inserted);

  ConcurrentStore::Writer w;
  std::vector<Page> explored;  // in the order this thread explored them
  std::vector<uint32_t> deadlocks;
  Blocks<uint32_t> group_start{0};
  Blocks<uint64_t> row_start{0};
  Blocks<uint32_t> cols;
  ProbabilityColumn vals;
  Blocks<uint32_t> actions;
  std::vector<std::vector<double>> trans_rewards;
  bool rerun = false;  // the sequential explorer must build the model

 private:
  bool next_page(Page& p);
  void explore_page(Page p);
  void finish_state(size_t c0, size_t c1);
  void add_row(const Generator::Choice& ch);
  void hand_over();
  void counted();

  Shared& sh_;
  unsigned tid_;
  Generator gen_;
  std::vector<int32_t> vars_;
  std::vector<size_t> batch_choices_;
  std::vector<uint32_t> succ_;
  struct Entry {
    uint32_t col;
    double p;
    size_t first;  // the entry's first branch
  };
  std::vector<Entry> row_;
};

void Worker::hand_over() {
  if (w.page == UINT32_MAX) return;
  const Page p{w.page, w.fill};
  w.page = UINT32_MAX;
  if (p.second == 0) return;
  {
    const std::lock_guard lk(sh_.m);
    sh_.queue.push_back(p);
  }
  sh_.cv.notify_one();
}

// Takes a page to explore: a handed-over one, else this thread's open page; waits while
// another thread may still find states. False when exploration is over (or stopped).
bool Worker::next_page(Page& p) {
  std::unique_lock lk(sh_.m);
  while (true) {
    if (sh_.stop.load(std::memory_order_relaxed)) return false;
    if (!sh_.queue.empty()) {
      p = sh_.queue.front();
      sh_.queue.pop_front();
      return true;
    }
    if (w.page != UINT32_MAX && w.fill > 0) {
      p = {w.page, w.fill};
      w.page = UINT32_MAX;
      return true;
    }
    if (sh_.done) return false;
    if (sh_.store.growth_pending()) {
      lk.unlock();
      sh_.store.join_growth(w);
      lk.lock();
      continue;
    }
    if (++sh_.idle == sh_.threads) {
      sh_.done = true;
      sh_.cv.notify_all();
      return false;
    }
    sh_.hungry.store(sh_.idle, std::memory_order_relaxed);
    // Timed: a thread waiting at the table's growth barrier does not notify.
    sh_.cv.wait_for(lk, std::chrono::microseconds(200));
    --sh_.idle;
    sh_.hungry.store(sh_.idle, std::memory_order_relaxed);
  }
}

void Worker::run() {
  try {
    Page p;
    while (next_page(p)) explore_page(p);
  } catch (const Stop&) {
    rerun = true;
  } catch (const ConcurrentStore::Overflow&) {
    rerun = true;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Limit) {
      const std::lock_guard lk(sh_.m);
      if (!sh_.limit) sh_.limit = std::current_exception();
    } else {
      rerun = true;
    }
  } catch (...) {
    rerun = true;
  }
  if (rerun || sh_.limit) {
    sh_.stop.store(true, std::memory_order_relaxed);
    sh_.cv.notify_all();
  }
  sh_.store.leave(w);
}

void Worker::counted() {
  if ((w.inserted & 4095) != 0) return;
  const uint64_t n = sh_.states.fetch_add(4096, std::memory_order_relaxed) + 4096;
  const BuildOptions& o = sh_.opts;
  if (o.max_states && n > o.max_states) throw Stop{};  // the sequential explorer says so
  if ((w.inserted & 0xFFFF) != 0) return;
  if (o.memory_limit && current_rss_bytes() > o.memory_limit)
    throw Error::limit("limit reached: memory above --memory-limit after " + std::to_string(n) +
                       " states while building the model (raise --memory-limit)");
  if (o.timeout_seconds > 0 && sh_.timer.seconds() > o.timeout_seconds)
    throw Error::limit("limit reached: --timeout of " + std::to_string(o.timeout_seconds) +
                       " s after " + std::to_string(n) + " states while building the model");
  if (tid_ == 0 && o.progress && (w.inserted & 0x1FFFF) == 0)
    o.progress("building: " + std::to_string(n) + " states");
}

uint32_t Worker::intern(const uint64_t* key, uint64_t h, bool& inserted) {
  const uint32_t id = sh_.store.intern(w, key, h, inserted);
  if (inserted) {
    if (w.fill == kPage) hand_over();
    counted();
  }
  return id;
}

void Worker::explore_page(Page p) {
  explored.push_back(p);
  for (uint32_t s0 = 0; s0 < p.second; s0 += kBatch) {
    if (sh_.stop.load(std::memory_order_relaxed)) throw Stop{};
    const uint32_t s1 = std::min(p.second, s0 + kBatch);
    gen_.clear_batch();
    batch_choices_.assign(1, 0);
    for (uint32_t s = s0; s < s1; ++s) {
      const uint32_t id = p.first * kPage + s;
      const uint64_t* key = sh_.store.key(id);
      sh_.enc.unpack(key, vars_);
      const size_t b0 = gen_.arena().size();
      if (gen_.explore_state(key, vars_)) deadlocks.push_back(id);
      const auto& hashes = gen_.hashes();
      for (size_t b = b0; b < hashes.size(); ++b) sh_.store.prefetch_hash(hashes[b]);
      batch_choices_.push_back(gen_.choices().size());
    }
    for (size_t k = 0; k + 1 < batch_choices_.size(); ++k)
      finish_state(batch_choices_[k], batch_choices_[k + 1]);
    if (sh_.hungry.load(std::memory_order_relaxed) && w.page != UINT32_MAX &&
        w.fill >= kMinHandOver)
      hand_over();
  }
}

void Worker::finish_state(size_t c0, size_t c1) {
  const auto& choices = gen_.choices();
  const Branches& arena = gen_.arena();
  const size_t words = sh_.enc.words();
  const size_t nrew = sh_.prog.rewards.size();
  const size_t b0 = choices[c0].first, b1 = choices[c1 - 1].end;
  succ_.resize(arena.size());
  for (size_t b = b0; b < b1; ++b) {
    bool inserted = false;
    succ_[b] = intern(arena.keys.data() + b * words, gen_.hashes()[b], inserted);
  }
  for (size_t ci = c0; ci < c1; ++ci) {
    add_row(choices[ci]);
    row_start.push_back(cols.size());
    actions.push_back(choices[ci].action);
    for (size_t r = 0; r < nrew; ++r)
      if (sh_.prog.rewards[r].has_transition_items)
        trans_rewards[r].push_back(gen_.choice_rewards()[ci * nrew + r]);
  }
  group_start.push_back(static_cast<uint32_t>(actions.size()));
}

// One row's entries from the choice's branches, duplicates summed as the sequential explorer
// sums them (in ascending order of their probabilities), in the order of their first branch:
// the breadth-first pass (first_deadlock) then meets the successors as exploration did.
void Worker::add_row(const Generator::Choice& ch) {
  const Branches& arena = gen_.arena();
  row_.clear();
  for (size_t b = ch.first; b < ch.end; ++b) row_.push_back({succ_[b], arena.prob[b], b});
  auto by_col = [](const Entry& x, const Entry& y) {
    return x.col != y.col ? x.col < y.col : x.p < y.p;
  };
  auto by_first = [](const Entry& x, const Entry& y) { return x.first < y.first; };
  auto sort = [](std::vector<Entry>& v, auto less) {
    if (v.size() > 32) {
      std::sort(v.begin(), v.end(), less);
      return;
    }
    for (size_t k = 1; k < v.size(); ++k) {
      const Entry x = v[k];
      size_t j = k;
      for (; j > 0 && less(x, v[j - 1]); --j) v[j] = v[j - 1];
      v[j] = x;
    }
  };
  sort(row_, by_col);
  size_t end = 0;
  for (size_t k = 0; k < row_.size(); ++k) {
    if (end > 0 && row_[end - 1].col == row_[k].col) {
      row_[end - 1].p += row_[k].p;
      row_[end - 1].first = std::min(row_[end - 1].first, row_[k].first);
    } else {
      row_[end++] = row_[k];
    }
  }
  row_.resize(end);
  sort(row_, by_first);
  for (const Entry& e : row_) {
    cols.push_back(e.col);
    vals.push_back(e.p);
  }
}

// The deadlock met first by the sequential explorer: the rows list each state's successors in
// the order exploration generated them (add_row), so a breadth-first pass from the initial
// states numbers the states as it did; it stops at the first deadlock.
uint32_t first_deadlock(const Exploration& e, uint32_t n) {
  Bitset dead(n), seen(n);
  for (uint32_t s : e.deadlocks) dead.set(s);
  std::vector<uint32_t> queue;
  for (uint32_t s : e.initial) {
    if (seen.test(s)) continue;
    if (dead.test(s)) return s;
    seen.set(s);
    queue.push_back(s);
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    const uint32_t s = queue[q];
    for (uint32_t r = e.group_start[s]; r < e.group_start[s + 1]; ++r)
      for (uint64_t k = e.row_start[r]; k < e.row_start[r + 1]; ++k) {
        const uint32_t t = e.cols[k];
        if (seen.test(t)) continue;
        if (dead.test(t)) return t;
        seen.set(t);
        queue.push_back(t);
      }
  }
  return e.deadlocks[0];  // not reached: every state is reachable
}

}  // namespace

std::optional<Exploration> explore_parallel(const CheckedProgram& prog, const BuildOptions& opts,
                                            const StateEncoding& enc, unsigned threads,
                                            const Timer& timer, Exploration start,
                                            uint32_t explored) {
  Shared sh(prog, opts, enc, threads, timer);
  std::vector<std::unique_ptr<Worker>> workers;
  for (unsigned t = 0; t < threads; ++t) workers.push_back(std::make_unique<Worker>(sh, t));
  // The sequential explorer's states and rows become thread 0's; the pages of its states not
  // explored yet go to the queue, but the last one if partly filled, which thread 0 fills on.
  Worker& w0 = *workers[0];
  sh.store.adopt(w0.w, *start.store);
  const uint32_t known = start.store->size();
  start.store.reset();
  for (uint32_t p = 0; p < explored / kPage; ++p) w0.explored.push_back({p, kPage});
  for (uint32_t p = explored / kPage; p < known / kPage; ++p) sh.queue.push_back({p, kPage});
  sh.states.store(known);
  w0.group_start = std::move(start.group_start);
  w0.row_start = std::move(start.row_start);
  w0.cols = std::move(start.cols);
  w0.vals = std::move(start.vals);
  w0.actions = std::move(start.actions);
  // The other core explores now: no faulting ahead.
  w0.group_start.set_fault_ahead(false);
  w0.row_start.set_fault_ahead(false);
  w0.cols.set_fault_ahead(false);
  w0.vals.set_fault_ahead(false);
  w0.actions.set_fault_ahead(false);
  for (size_t r = 0; r < start.trans_rewards.size(); ++r)
    w0.trans_rewards[r] = std::move(start.trans_rewards[r]);
  w0.deadlocks = std::move(start.deadlocks);
  const std::vector<uint32_t> init = std::move(start.initial);
  std::vector<std::thread> others;
  try {
    for (unsigned t = 1; t < threads; ++t) others.emplace_back([&, t] { workers[t]->run(); });
  } catch (const std::system_error&) {
    // No thread to be had: the sequential explorer builds the model. The threads started
    // wait in the store's barrier or for a page; those of the others leave both.
    sh.stop.store(true);
    for (size_t t = others.size() + 1; t < threads; ++t) sh.store.leave(workers[t]->w);
    sh.store.leave(workers[0]->w);
    for (auto& t : others) t.join();
    return std::nullopt;
  }
  w0.run();
  for (auto& t : others) t.join();
  if (sh.limit) std::rethrow_exception(sh.limit);
  for (const auto& w : workers)
    if (w->rerun) return std::nullopt;

  sh.store.drop_table();
  // Dense ids: each thread's pages in the order it explored them, thread by thread.
  std::vector<uint32_t> base(sh.store.pages(), UINT32_MAX);
  uint64_t n = 0;
  for (const auto& w : workers)
    for (const Page& p : w->explored) {
      base[p.first] = static_cast<uint32_t>(n);
      n += p.second;
    }
  if (n >= UINT32_MAX || (opts.max_states && n > opts.max_states)) return std::nullopt;
  auto dense = [&](uint32_t id) {
    return base[id >> ConcurrentStore::kPageShift] + (id & (kPage - 1));
  };

  Exploration e;
  e.store = std::make_unique<StateStore>(enc.words());
  for (const auto& w : workers)
    for (const Page& p : w->explored) e.store->append(sh.store.key(p.first * kPage), p.second);
  for (uint32_t s : init) e.initial.push_back(dense(s));
  for (const auto& w : workers)
    for (uint32_t s : w->deadlocks) e.deadlocks.push_back(dense(s));
  for (auto& w : workers) w->w.keys = {};

  // The rows, thread by thread; thread 0's arrays become the joined ones. The columns (the
  // largest array, and renumbered) on a second thread.
  e.cols = std::move(w0.cols);
  std::thread columns([&] {
    e.cols.transform(dense);
    for (size_t t = 1; t < workers.size(); ++t) e.cols.append_from(workers[t]->cols, dense);
  });
  e.group_start = std::move(w0.group_start);
  e.row_start = std::move(w0.row_start);
  e.vals = std::move(w0.vals);
  e.actions = std::move(w0.actions);
  e.trans_rewards = std::move(w0.trans_rewards);
  for (size_t t = 1; t < workers.size(); ++t) {
    Worker& w = *workers[t];
    const uint32_t rows = static_cast<uint32_t>(e.actions.size());
    const uint64_t entries = e.row_start[e.row_start.size() - 1];
    // Their first element (0) is the end of the previous thread's.
    e.group_start.append_from(
        w.group_start, [&](uint32_t x) { return rows + x; }, 1);
    e.row_start.append_from(
        w.row_start, [&](uint64_t x) { return entries + x; }, 1);
    e.actions.append_from(w.actions, [](uint32_t x) { return x; });
    for (size_t r = 0; r < e.trans_rewards.size(); ++r) {
      e.trans_rewards[r].insert(e.trans_rewards[r].end(), w.trans_rewards[r].begin(),
                                w.trans_rewards[r].end());
      w.trans_rewards[r] = {};
    }
    e.vals.append_from(w.vals);
  }
  columns.join();
  if (e.deadlocks.size() > 1) {
    const uint32_t first = first_deadlock(e, static_cast<uint32_t>(n));
    std::swap(e.deadlocks[0], *std::find(e.deadlocks.begin(), e.deadlocks.end(), first));
  }
  return e;
}

}  // namespace recur::model::build
