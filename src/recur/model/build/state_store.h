#pragma once
// Bit-packed states (StateEncoding, recur/model/state_encoding.h) interned in an
// open-addressing hash table: a state costs its packed words plus one id. The packing
// preserves order, so sorting the states (PRISM's lexicographic order) needs no unpacking.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "recur/base/huge_pages.h"
#include "recur/model/state_encoding.h"

namespace recur::model::build {

// A fixed-size array whose elements start as zero bytes without being written: big ones are
// fresh mappings (the kernel hands out zeroed pages, on huge pages), small ones are cleared.
// The hash tables' empty slot is all zeros, so a table of a gigabyte is not filled by hand
// after the kernel has already zeroed it.
template <class T>
class ZeroedArray {
 public:
  ZeroedArray() = default;
  explicit ZeroedArray(size_t n) : p_(HugePageAllocator<T>().allocate(n)), n_(n) {
    if (!HugePageAllocator<T>::mapped(n)) std::memset(static_cast<void*>(p_), 0, n * sizeof(T));
  }
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  ZeroedArray(ZeroedArray&& o) noexcept : p_(o.p_), n_(o.n_) { o.p_ = nullptr, o.n_ = 0; }
  ZeroedArray& operator=(ZeroedArray&& o) noexcept {
    if (this != &o) {
      release();
      p_ = o.p_, n_ = o.n_;
      o.p_ = nullptr, o.n_ = 0;
    }
    return *this;
  }
  ~ZeroedArray() { release(); }
  T& operator[](size_t i) { return p_[i]; }
  const T& operator[](size_t i) const { return p_[i]; }
  T* data() { return p_; }
  const T* data() const { return p_; }
  size_t size() const { return n_; }

 private:
  void release() {
    if (p_) HugePageAllocator<T>().deallocate(p_, n_);
    p_ = nullptr, n_ = 0;
  }
  T* p_ = nullptr;
  size_t n_ = 0;
};

// Each word goes through a full 64-bit finaliser (splitmix64) before it is folded in: the
// packing puts a state's bits at the top of its words, and a plain multiply only carries
// bits upwards, so without the finaliser the low bits (the table index) would hardly vary.
inline uint64_t hash_key(const uint64_t* key, uint32_t words) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (uint32_t i = 0; i < words; ++i) {
    uint64_t x = key[i] ^ h;
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    x ^= x >> 31;
    h = x + 0x9E3779B97F4A7C15ull * (i + 1);
  }
  return h;
}

class StateStore {
 public:
  explicit StateStore(uint32_t words);
  /// Whether growing the table faults its new pages in on another thread (off: one core).
  void set_fault_ahead(bool on) { fault_ahead_ = on; }
  /// Id of the packed state, inserting it if new; `inserted` tells which. Ids are dense and
  /// given in insertion order.
  uint32_t intern(const uint64_t* key, bool& inserted) { return intern(key, hash(key), inserted); }
  /// The same with the key's hash (hash(key)) computed by the caller.
  uint32_t intern(const uint64_t* key, uint64_t h, bool& inserted);
  uint64_t hash(const uint64_t* key) const { return hash_key(key, words_); }
  /// Hints that a key of hash `h` will be looked up soon (loads its table slot into the cache).
  void prefetch_hash(uint64_t h) const {
    const size_t n = slots();
    if (n == 0) return;
    const size_t pos = h & (n - 1);
    if (words_ == 1)
      __builtin_prefetch(table1_.data() + pos);
    else
      __builtin_prefetch(table_.data() + pos);
  }
  void prefetch(const uint64_t* key) const { prefetch_hash(hash(key)); }
  /// Id of the packed state, or UINT32_MAX if absent.
  uint32_t find(const uint64_t* key) const;
  uint32_t size() const { return count_; }
  uint32_t words() const { return words_; }
  /// The key of `id`: `words` words, stable while the store lives (the keys are kept in
  /// chunks that never move, so growing copies none).
  const uint64_t* key(uint32_t id) const {
    return chunks_[id >> kChunkShift].data() + size_t{id & (kChunk - 1)} * words_;
  }
  size_t memory_bytes() const {
    const size_t key_words = static_cast<size_t>(kChunk) * words_ * chunks_.size();
    return key_words * 8 + table_.size() * 4 + table1_.size() * sizeof(Slot1);
  }
  /// The ids in ascending order of their keys (word by word, unsigned): a stable LSD radix
  /// sort over the `bits_in_word` used bits of each word, on up to `threads` threads.
  std::vector<uint32_t> sorted_ids(const StateEncoding& enc, unsigned threads = 1) const;
  /// For one-word keys: sorted_ids, and the keys in that order in `sorted` (the valuations of
  /// the sorted states). Each pass moves the keys with their ids, so it reads them in sequence
  /// instead of at random through the ids (rabin N=5: about half the sort's time), and the
  /// valuations need no copy in the new order after it.
  std::vector<uint32_t> sorted_ids_and_keys(const StateEncoding& enc, unsigned threads,
                                            std::vector<uint64_t>& sorted) const;
  /// Appends `count` keys (`words` each) with the next ids, without the table: for a store
  /// filled elsewhere (the parallel explorer), whose intern and find are then not used.
  void append(const uint64_t* keys, uint32_t count) {
    while (count > 0) {
      if ((count_ & (kChunk - 1)) == 0) chunks_.emplace_back().reserve(size_t{kChunk} * words_);
      const uint32_t n = std::min(count, kChunk - (count_ & (kChunk - 1)));
      chunks_.back().insert(chunks_.back().end(), keys, keys + size_t{n} * words_);
      keys += size_t{n} * words_;
      count -= n;
      count_ += n;
    }
  }
  /// Frees the hash table (the keys stay readable).
  void drop_table() {
    table_ = {};
    table1_ = {};
  }

 private:
  static constexpr uint32_t kChunkShift = 16, kChunk = uint32_t{1} << kChunkShift;
  static bool same(const uint64_t* a, const uint64_t* b, uint32_t words) {
    uint64_t diff = 0;  // no memcmp call for keys of a few words
    for (uint32_t i = 0; i < words; ++i) diff |= a[i] ^ b[i];
    return diff == 0;
  }
  void grow();
  void add_key(const uint64_t* k);
  uint32_t words_;
  uint32_t count_ = 0;
  bool fault_ahead_ = false;
  std::vector<std::vector<uint64_t, HugePageAllocator<uint64_t>>> chunks_;  // kChunk keys each
  ZeroedArray<uint32_t> table_;  // id + 1, 0 = empty (keys of two words or more)
  // One-word keys (most models) sit in the table beside their id: a probe touches one
  // cache line instead of two (the slot, then the key). Packed to 12 bytes: rabin N=5's
  // table is then 0.75 GB, not 1 GB.
  struct __attribute__((packed)) Slot1 {
    uint64_t key;
    uint32_t id;  // id + 1, 0 = empty
  };
  static_assert(sizeof(Slot1) == 12);
  ZeroedArray<Slot1> table1_;
  size_t slots() const { return words_ == 1 ? table1_.size() : table_.size(); }
};

}  // namespace recur::model::build
