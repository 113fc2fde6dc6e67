#include "recur/model/build/state_store.h"

#include <algorithm>
#include <bit>
#include <thread>

#include "recur/base/error.h"
#include "recur/base/huge_pages.h"
#include "recur/base/prefault.h"

namespace recur::model::build {

namespace {

constexpr uint32_t kDigit = 11;  // bits per radix pass
constexpr size_t kDigits = size_t{1} << kDigit;

// The radix sorts' work in parts, one per thread (small stores: one); each part's counts give
// it its own range within each digit's bucket, in part order, so every pass stays stable.
struct Parts {
  uint32_t n, count;  // ids, parts
  Parts(uint32_t size, unsigned threads)
      : n(size), count(size >= (1u << 18) ? std::max(1u, threads) : 1) {}
  uint32_t begin(uint32_t t) const { return static_cast<uint32_t>(uint64_t{n} * t / count); }
  template <class F>
  void run(F&& f) const {
    std::vector<std::thread> others;
    for (uint32_t t = 1; t < count; ++t) others.emplace_back(f, t);
    f(0);
    for (auto& th : others) th.join();
  }
};

// Turns the parts' digit counts into each part's first position in each digit's bucket.
void bucket_starts(std::vector<std::vector<uint32_t>>& count) {
  uint32_t sum = 0;
  for (size_t d = 0; d < kDigits; ++d)
    for (auto& c : count) {
      const uint32_t x = c[d];
      c[d] = sum;
      sum += x;
    }
}

}  // namespace

StateStore::StateStore(uint32_t words) : words_(words) {
  if (words_ == 1)
    table1_ = ZeroedArray<Slot1>(1024);
  else
    table_ = ZeroedArray<uint32_t>(1024);
}

void StateStore::add_key(const uint64_t* k) {
  if ((count_ & (kChunk - 1)) == 0) chunks_.emplace_back().reserve(size_t{kChunk} * words_);
  chunks_.back().insert(chunks_.back().end(), k, k + words_);
  ++count_;
}

void StateStore::grow() {
  if (words_ == 1) {
    ZeroedArray<Slot1> bigger(table1_.size() * 2);
    // The rehash touches every page of the new table; another core faults them in beside it.
    const Prefault pf(bigger.data(), bigger.size() * sizeof(Slot1), fault_ahead_);
    const size_t mask = bigger.size() - 1;
    for (size_t i = 0; i < table1_.size(); ++i) {
      const Slot1 e = table1_[i];
      if (e.id == 0) continue;
      const uint64_t k = e.key;
      size_t pos = hash(&k) & mask;
      while (bigger[pos].id != 0) pos = (pos + 1) & mask;
      bigger[pos] = e;
    }
    table1_ = std::move(bigger);
    return;
  }
  ZeroedArray<uint32_t> bigger(table_.size() * 2);
  const Prefault pf(bigger.data(), bigger.size() * sizeof(uint32_t), fault_ahead_);
  const size_t mask = bigger.size() - 1;
  for (uint32_t id = 0; id < count_; ++id) {
    size_t pos = hash(key(id)) & mask;
    while (bigger[pos] != 0) pos = (pos + 1) & mask;
    bigger[pos] = id + 1;
  }
  table_ = std::move(bigger);
}

uint32_t StateStore::find(const uint64_t* k) const {
  if (words_ == 1) {
    if (table1_.size() == 0) return UINT32_MAX;
    const size_t mask = table1_.size() - 1;
    for (size_t pos = hash(k) & mask;; pos = (pos + 1) & mask) {
      const Slot1 e = table1_[pos];
      if (e.id == 0) return UINT32_MAX;
      if (e.key == k[0]) return e.id - 1;
    }
  }
  if (table_.size() == 0) return UINT32_MAX;
  const size_t mask = table_.size() - 1;
  for (size_t pos = hash(k) & mask;; pos = (pos + 1) & mask) {
    const uint32_t slot = table_[pos];
    if (slot == 0) return UINT32_MAX;
    if (same(key(slot - 1), k, words_)) return slot - 1;
  }
}

uint32_t StateStore::intern(const uint64_t* k, uint64_t h, bool& inserted) {
  if ((size_t{count_} + 1) * 10 > slots() * 7) grow();
  if (words_ == 1) {
    const size_t mask = table1_.size() - 1;
    size_t pos = h & mask;
    while (true) {
      const Slot1 e = table1_[pos];
      if (e.id == 0) break;
      if (e.key == k[0]) {
        inserted = false;
        return e.id - 1;
      }
      pos = (pos + 1) & mask;
    }
    const uint32_t id = count_;
    add_key(k);
    table1_[pos] = {k[0], id + 1};
    inserted = true;
    return id;
  }
  const size_t mask = table_.size() - 1;
  size_t pos = h & mask;
  while (true) {
    const uint32_t slot = table_[pos];
    if (slot == 0) break;
    if (same(k, key(slot - 1), words_)) {
      inserted = false;
      return slot - 1;
    }
    pos = (pos + 1) & mask;
  }
  const uint32_t id = count_;
  add_key(k);
  table_[pos] = id + 1;
  inserted = true;
  return id;
}

std::vector<uint32_t> StateStore::sorted_ids(const StateEncoding& enc, unsigned threads) const {
  const uint32_t n = count_;
  std::vector<uint32_t> ids(n), tmp(n);
  for (uint32_t i = 0; i < n; ++i) ids[i] = i;
  const Parts parts(n, threads);
  std::vector<std::vector<uint32_t>> count(parts.count, std::vector<uint32_t>(kDigits));
  std::vector<uint16_t> digit(n);
  // Least significant word first, least significant used digit first; each pass is stable.
  for (uint32_t w = words_; w-- > 0;) {
    const uint32_t used = enc.bits_in_word(w);
    for (uint32_t low = 64 - used; low < 64; low += kDigit) {
      const uint32_t width = std::min(kDigit, 64 - low);
      const uint64_t mask = (uint64_t{1} << width) - 1;
      parts.run([&](uint32_t t) {
        auto& c = count[t];
        std::fill(c.begin(), c.end(), 0);
        const uint32_t end = parts.begin(t + 1);
        for (uint32_t i = parts.begin(t); i < end; ++i) {
          // The keys are read in the order of the previous pass: at random.
          if (i + 16 < end) __builtin_prefetch(key(ids[i + 16]) + w);
          digit[i] = static_cast<uint16_t>((key(ids[i])[w] >> low) & mask);
          ++c[digit[i]];
        }
      });
      bucket_starts(count);
      parts.run([&](uint32_t t) {
        auto& c = count[t];
        const uint32_t end = parts.begin(t + 1);
        for (uint32_t i = parts.begin(t); i < end; ++i) tmp[c[digit[i]]++] = ids[i];
      });
      ids.swap(tmp);
    }
  }
  return ids;
}

std::vector<uint32_t> StateStore::sorted_ids_and_keys(const StateEncoding& enc, unsigned threads,
                                                      std::vector<uint64_t>& sorted) const {
  RECUR_REQUIRE(words_ == 1, "sorted_ids_and_keys takes one-word keys");
  const uint32_t n = count_;
  const Parts parts(n, threads);
  std::vector<uint64_t> keys, tmp_keys;
  std::vector<uint32_t> ids, tmp_ids;
  reserve_huge(keys, n);
  reserve_huge(ids, n);
  reserve_huge(tmp_keys, n);
  reserve_huge(tmp_ids, n);
  // The scatter buffers' fresh pages are faulted in (by resizing) on another thread while
  // this one copies the keys out of their chunks.
  std::thread zero;
  auto resize_tmp = [&] {
    tmp_keys.resize(n);
    tmp_ids.resize(n);
  };
  if (parts.count > 1)
    zero = std::thread(resize_tmp);
  else
    resize_tmp();
  for (const auto& chunk : chunks_) keys.insert(keys.end(), chunk.begin(), chunk.end());
  for (uint32_t i = 0; i < n; ++i) ids.push_back(i);
  if (zero.joinable()) zero.join();
  std::vector<std::vector<uint32_t>> count(parts.count, std::vector<uint32_t>(kDigits));
  const uint32_t used = enc.bits_in_word(0);
  for (uint32_t low = 64 - used; low < 64; low += kDigit) {
    const uint32_t width = std::min(kDigit, 64 - low);
    const uint64_t mask = (uint64_t{1} << width) - 1;
    parts.run([&](uint32_t t) {
      auto& c = count[t];
      std::fill(c.begin(), c.end(), 0);
      const uint32_t end = parts.begin(t + 1);
      for (uint32_t i = parts.begin(t); i < end; ++i) ++c[(keys[i] >> low) & mask];
    });
    bucket_starts(count);
    parts.run([&](uint32_t t) {
      auto& c = count[t];
      const uint32_t end = parts.begin(t + 1);
      for (uint32_t i = parts.begin(t); i < end; ++i) {
        const uint32_t at = c[(keys[i] >> low) & mask]++;
        tmp_keys[at] = keys[i];
        tmp_ids[at] = ids[i];
      }
    });
    keys.swap(tmp_keys);
    ids.swap(tmp_ids);
  }
  sorted = std::move(keys);
  return ids;
}

}  // namespace recur::model::build
