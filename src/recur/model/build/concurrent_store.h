#pragma once
// The state table of the parallel explorer (parallel.h): packed states interned by several
// threads at once. Lookups of known states only read (no lock, no shared write), an insertion
// takes its slot with one compare-and-swap. Ids are handed out in pages of kPage ids: each
// thread fills pages it claimed itself (one atomic add per page), so ids are not dense; the
// explorer renumbers them when it is done. The table grows with all threads stopped at a
// barrier (about log2(states) times in all) and rehashed by all of them.
#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "recur/base/huge_pages.h"
#include "recur/model/build/state_store.h"

namespace recur::model::build {

class ConcurrentStore {
 public:
  static constexpr uint32_t kPageShift = 8, kPage = uint32_t{1} << kPageShift;
  static constexpr uint32_t kMaxPages = uint32_t{1} << (32 - kPageShift);
  /// A thread's side of the store: the page it fills and its counts.
  struct Writer {
    uint32_t page = UINT32_MAX;  // the open page, UINT32_MAX = none
    uint32_t fill = 0;           // ids of the open page used so far
    uint64_t since_growth = 0;   // insertions since the table last grew
    uint64_t inserted = 0;       // insertions in all
    std::vector<std::vector<uint64_t, HugePageAllocator<uint64_t>>> keys;  // its pages' keys
  };
  /// Thrown when the ids run out (more than kMaxPages pages claimed).
  struct Overflow {};

  ConcurrentStore(uint32_t words, unsigned threads);
  uint32_t words() const { return words_; }
  /// Id of the packed state (hash h = hash_key), inserting it into w's open page if new;
  /// `inserted` tells which. May stop at the growth barrier first. The caller hands over
  /// w's page when it is full (fill == kPage) and then sets w.page = UINT32_MAX. Throws
  /// Overflow, or std::bad_alloc when growing failed.
  uint32_t intern(Writer& w, const uint64_t* key, uint64_t h, bool& inserted);
  /// Takes over the states of `seq` (before any other insertion, on one thread) with their
  /// ids: they fill pages 0, 1, ... of writer w, the last one (if partly filled) left open.
  void adopt(Writer& w, const StateStore& seq);
  /// Loads the table slot of hash h into the cache.
  void prefetch_hash(uint64_t h) const {
    const size_t pos = h & mask_;
    __builtin_prefetch(words_ == 1 ? static_cast<const void*>(table1_.data() + 3 * pos)
                                   : static_cast<const void*>(table_.data() + pos));
  }
  /// The key of `id` (published: found in the table or handed over by its page's owner).
  const uint64_t* key(uint32_t id) const {
    const uint64_t* const page = dir_[id >> kPageShift];
    return &page[size_t{id & (kPage - 1)} * words_];
  }
  /// Pages claimed so far (ids below pages() * kPage).
  uint32_t pages() const { return next_page_.load(std::memory_order_acquire); }
  /// Whether another thread waits at the growth barrier: call join_growth soon.
  bool growth_pending() const { return grow_pending_.load(std::memory_order_acquire); }
  void join_growth(Writer& w);
  /// The calling thread takes no further part in growth (it is done, or failed).
  void leave(Writer& w) {
    count_.fetch_add(std::exchange(w.since_growth, 0), std::memory_order_relaxed);
    barrier_.arrive_and_drop();
  }
  /// Whether growing failed (out of memory): the threads should stop.
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  /// Frees the table (exploration is over; the keys stay readable).
  void drop_table() {
    table1_ = {};
    table_ = {};
  }
  size_t memory_bytes() const {
    return (words_ == 1 ? table1_.size() : table_.size()) * 4 +
           size_t{pages()} * kPage * words_ * 8;
  }

 private:
  struct Completion {
    ConcurrentStore* s;
    void operator()() noexcept { s->between_phases(); }
  };
  void between_phases() noexcept;
  void ensure_page(Writer& w);
  uint32_t new_id(Writer& w, const uint64_t* key) {
    const uint32_t id = w.page * kPage + w.fill++;
    std::copy_n(key, words_, dir_[w.page] + size_t{id & (kPage - 1)} * words_);
    ++w.since_growth;
    ++w.inserted;
    return id;
  }
  void rehash_part(size_t from, size_t to);

  uint32_t words_;
  unsigned threads_;
  // One-word keys: 3 words per slot (the key's low and high halves, then id + 1; 0 = empty);
  // longer keys: id + 1 per slot, the key compared in its page.
  ZeroedArray<uint32_t> table1_, table_;
  size_t slots_ = 0, mask_ = 0;
  uint64_t quota_ = 0;              // insertions per thread before the table must grow
  std::atomic<uint64_t> count_{0};  // insertions the writers reported at growths and on leaving
  ZeroedArray<uint64_t*> dir_;      // per page: its keys
  alignas(64) std::atomic<uint32_t> next_page_{0};
  // Growth: the first phase's completion maps the bigger table, the threads rehash parts of
  // the old one (next_part_), the second phase's completion swaps them in.
  alignas(64) std::atomic<bool> grow_pending_{false};
  std::atomic<bool> failed_{false};
  std::barrier<Completion> barrier_;
  int phase_ = 0;
  ZeroedArray<uint32_t> bigger_;
  std::atomic<size_t> next_part_{0};
};

}  // namespace recur::model::build
