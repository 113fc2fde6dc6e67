#pragma once
// Bit-packed states (StateEncoding, recur/model/state_encoding.h) interned in an
// open-addressing hash table: a state costs its packed words plus one id. The packing
// preserves order, so sorting the states (PRISM's lexicographic order) needs no unpacking.
#include <cstdint>
#include <span>
#include <vector>

#include "recur/base/huge_pages.h"
#include "recur/model/state_encoding.h"

namespace recur::model::build {

class StateStore {
 public:
  explicit StateStore(uint32_t words);
  /// Id of the packed state, inserting it if new; `inserted` tells which. Ids are dense and
  /// given in insertion order.
  uint32_t intern(const uint64_t* key, bool& inserted) { return intern(key, hash(key), inserted); }
  /// The same with the key's hash (hash(key)) computed by the caller.
  uint32_t intern(const uint64_t* key, uint64_t h, bool& inserted);
  uint64_t hash(const uint64_t* key) const;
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
  const uint64_t* key(uint32_t id) const { return keys_.data() + size_t{id} * words_; }
  size_t memory_bytes() const {
    return keys_.capacity() * 8 + table_.capacity() * 4 + table1_.capacity() * sizeof(Slot1);
  }
  /// The ids in ascending order of their keys (word by word, unsigned): a stable LSD radix
  /// sort over the `bits_in_word` used bits of each word.
  std::vector<uint32_t> sorted_ids(const StateEncoding& enc) const;
  /// Frees the hash table (the keys stay readable).
  void drop_table() {
    table_ = {};
    table1_ = {};
  }

 private:
  static bool same(const uint64_t* a, const uint64_t* b, uint32_t words) {
    uint64_t diff = 0;  // no memcmp call for keys of a few words
    for (uint32_t i = 0; i < words; ++i) diff |= a[i] ^ b[i];
    return diff == 0;
  }
  void grow();
  uint32_t words_;
  uint32_t count_ = 0;
  std::vector<uint64_t, HugePageAllocator<uint64_t>> keys_;
  std::vector<uint32_t, HugePageAllocator<uint32_t>>
      table_;  // UINT32_MAX = empty (keys of two words or more)
  // One-word keys (most models) sit in the table beside their id: a probe touches one
  // cache line instead of two (the slot, then the key).
  struct Slot1 {
    uint64_t key;
    uint32_t id;  // UINT32_MAX = empty
  };
  std::vector<Slot1, HugePageAllocator<Slot1>> table1_;
  size_t slots() const { return words_ == 1 ? table1_.size() : table_.size(); }
};

}  // namespace recur::model::build
