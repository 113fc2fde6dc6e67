#include "recur/model/build/concurrent_store.h"

#include <cstring>
#include <new>

#include "recur/base/cpu_relax.h"

namespace recur::model::build {

namespace {

constexpr size_t kFirstSlots = size_t{1} << 12;  // small: most builds are of small models
constexpr size_t kPart = size_t{1} << 16;        // old slots per part of a rehash
constexpr uint32_t kBusyId = UINT32_MAX;         // a slot being written (id + 1 never is)

bool same(const uint64_t* a, const uint64_t* b, uint32_t words) {
  uint64_t diff = 0;
  for (uint32_t i = 0; i < words; ++i) diff |= a[i] ^ b[i];
  return diff == 0;
}

// Claims the slot whose id word is `id` if it is empty (true: the caller writes the key and
// publishes id + 1 with release); otherwise waits until the thread that claimed it has published
// and leaves the published id + 1 in v, after which the slot's key may be read.
bool claim_or_read(std::atomic_ref<uint32_t> id, uint32_t& v) {
  v = id.load(std::memory_order_acquire);
  if (v == 0 && id.compare_exchange_strong(v, kBusyId, std::memory_order_acquire)) return true;
  while (v == kBusyId) {
    cpu_relax();
    v = id.load(std::memory_order_acquire);
  }
  return false;
}

}  // namespace

ConcurrentStore::ConcurrentStore(uint32_t words, unsigned threads)
    : words_(words),
      threads_(threads),
      slots_(kFirstSlots),
      mask_(kFirstSlots - 1),
      dir_(kMaxPages),
      barrier_(static_cast<std::ptrdiff_t>(threads), Completion{this}) {
  if (words_ == 1)
    table1_ = ZeroedArray<uint32_t>(3 * slots_);
  else
    table_ = ZeroedArray<uint32_t>(slots_);
  quota_ = slots_ * 7 / 10 / threads_;
}

void ConcurrentStore::ensure_page(Writer& w) {
  if (w.page != UINT32_MAX) return;
  const uint32_t p = next_page_.fetch_add(1, std::memory_order_acq_rel);
  if (p >= kMaxPages) throw Overflow{};
  // The keys of a writer's pages lie in chunks of 256 pages that never move.
  constexpr size_t kChunkPages = 256;
  const size_t page_words = size_t{kPage} * words_;
  if (w.keys.empty() || w.keys.back().size() == w.keys.back().capacity()) {
    w.keys.emplace_back();
    w.keys.back().reserve(kChunkPages * page_words);
  }
  auto& chunk = w.keys.back();
  const size_t at = chunk.size();
  chunk.resize(at + page_words);
  dir_[p] = chunk.data() + at;
  w.page = p;
  w.fill = 0;
}

void ConcurrentStore::adopt(Writer& w, const StateStore& seq) {
  const uint32_t n = seq.size();
  while (slots_ * 7 / 20 < n) slots_ *= 2;  // room for as many again before the first growth
  mask_ = slots_ - 1;
  if (words_ == 1)
    table1_ = ZeroedArray<uint32_t>(3 * slots_);
  else
    table_ = ZeroedArray<uint32_t>(slots_);
  for (uint32_t i = 0; i < n; ++i) {
    ensure_page(w);  // page i / kPage: the pages are claimed in order
    const uint64_t* k = seq.key(i);
    const uint32_t id = new_id(w, k);
    if (w.fill == kPage) w.page = UINT32_MAX;
    for (size_t pos = hash_key(k, words_) & mask_;; pos = (pos + 1) & mask_) {
      uint32_t* slot = words_ == 1 ? table1_.data() + 3 * pos + 2 : table_.data() + pos;
      if (*slot != 0) continue;
      *slot = id + 1;
      if (words_ == 1) std::memcpy(slot - 2, k, sizeof(uint64_t));
      break;
    }
  }
  count_.store(w.since_growth, std::memory_order_relaxed);
  w.since_growth = 0;
  quota_ = (slots_ * 7 / 10 - n) / threads_;
}

uint32_t ConcurrentStore::intern(Writer& w, const uint64_t* key, uint64_t h, bool& inserted) {
  if (grow_pending_.load(std::memory_order_acquire)) join_growth(w);
  if (w.since_growth >= quota_) {
    grow_pending_.store(true, std::memory_order_release);
    join_growth(w);
  }
  ensure_page(w);
  if (words_ == 1) {
    // One-word keys live in the slot beside their id: a match costs no second cache miss.
    uint32_t* const t = table1_.data();
    for (size_t pos = h & mask_;; pos = (pos + 1) & mask_) {
      uint32_t* const slot = t + 3 * pos;
      std::atomic_ref<uint32_t> id(slot[2]);
      uint32_t v = 0;
      if (claim_or_read(id, v)) {
        const uint32_t nid = new_id(w, key);
        std::memcpy(slot, key, sizeof(uint64_t));
        id.store(nid + 1, std::memory_order_release);
        inserted = true;
        return nid;
      }
      uint64_t k;
      std::memcpy(&k, slot, sizeof k);
      if (k == key[0]) {
        inserted = false;
        return v - 1;
      }
    }
  }
  uint32_t* const t = table_.data();
  for (size_t pos = h & mask_;; pos = (pos + 1) & mask_) {
    std::atomic_ref<uint32_t> id(t[pos]);
    uint32_t v = 0;
    if (claim_or_read(id, v)) {
      const uint32_t nid = new_id(w, key);
      id.store(nid + 1, std::memory_order_release);
      inserted = true;
      return nid;
    }
    if (same(this->key(v - 1), key, words_)) {
      inserted = false;
      return v - 1;
    }
  }
}

void ConcurrentStore::join_growth(Writer& w) {
  count_.fetch_add(std::exchange(w.since_growth, 0), std::memory_order_relaxed);
  barrier_.arrive_and_wait();  // all stopped; the bigger table is mapped
  if (!failed_.load(std::memory_order_acquire))
    for (size_t from; (from = next_part_.fetch_add(kPart, std::memory_order_relaxed)) < slots_;)
      rehash_part(from, std::min(slots_, from + kPart));
  barrier_.arrive_and_wait();  // rehashed and swapped in
  if (failed_.load(std::memory_order_acquire)) throw std::bad_alloc();
}

void ConcurrentStore::between_phases() noexcept {
  if (phase_ == 0) {
    try {
      bigger_ = ZeroedArray<uint32_t>((words_ == 1 ? 3 : 1) * slots_ * 2);
    } catch (...) {
      failed_.store(true, std::memory_order_release);
    }
    next_part_.store(0, std::memory_order_relaxed);
    phase_ = 1;
    return;
  }
  if (!failed_.load(std::memory_order_acquire)) {
    (words_ == 1 ? table1_ : table_) = std::move(bigger_);
    slots_ *= 2;
    mask_ = slots_ - 1;
  }
  const uint64_t count = count_.load(std::memory_order_relaxed);
  const uint64_t room = slots_ * 7 / 10;
  quota_ = room > count ? (room - count) / threads_ : 0;
  grow_pending_.store(false, std::memory_order_release);
  phase_ = 0;
}

// Moves the entries of old slots [from, to) into bigger_; the threads' parts are disjoint and
// their keys distinct, so a slot is taken with one compare-and-swap of its id.
void ConcurrentStore::rehash_part(size_t from, size_t to) {
  const size_t mask = slots_ * 2 - 1;
  uint32_t* const dst = bigger_.data();
  if (words_ == 1) {
    const uint32_t* const src = table1_.data();
    for (size_t i = from; i < to; ++i) {
      const uint32_t v = src[3 * i + 2];
      if (v == 0) continue;
      uint64_t k;
      std::memcpy(&k, src + 3 * i, sizeof k);
      for (size_t pos = hash_key(&k, 1) & mask;; pos = (pos + 1) & mask) {
        uint32_t zero = 0;
        if (std::atomic_ref<uint32_t>(dst[3 * pos + 2])
                .compare_exchange_strong(zero, v, std::memory_order_relaxed)) {
          std::memcpy(dst + 3 * pos, &k, sizeof k);
          break;
        }
      }
    }
    return;
  }
  const uint32_t* const src = table_.data();
  for (size_t i = from; i < to; ++i) {
    const uint32_t v = src[i];
    if (v == 0) continue;
    for (size_t pos = hash_key(key(v - 1), words_) & mask;; pos = (pos + 1) & mask) {
      uint32_t zero = 0;
      if (std::atomic_ref<uint32_t>(dst[pos]).compare_exchange_strong(zero, v,
                                                                      std::memory_order_relaxed))
        break;
    }
  }
}

}  // namespace recur::model::build
