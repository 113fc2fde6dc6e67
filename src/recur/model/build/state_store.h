#pragma once
// Bit-packed states (StateEncoding, recur/model/state_encoding.h) interned in an
// open-addressing hash table: a state costs its packed words plus one id. The packing
// preserves order, so sorting the states (PRISM's lexicographic order) needs no unpacking.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>
#include <span>
#include <vector>

#include "recur/model/state_encoding.h"

namespace recur::model::build {

/// Allocator for the big tables: blocks of 4 MiB or more are mapped on their own, 2 MiB-aligned
/// and marked for transparent huge pages (madvise), so that the random probes of a hash table
/// of a few gigabytes do not each miss the TLB as well as the cache; and so that freeing them
/// gives the memory back at once (malloc would keep blocks of a few MiB in its heap, where the
/// builder's freed transition blocks stayed resident beside the final model's arrays).
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHuge = size_t{2} << 20;
  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>& /*other*/) {}
  static bool mapped(size_t n) { return n * sizeof(T) >= 2 * kHuge; }
  static size_t mapped_bytes(size_t n) { return (n * sizeof(T) + kHuge - 1) / kHuge * kHuge; }
  T* allocate(size_t n) {
    if (!mapped(n)) {
      void* p = std::malloc(n ? n * sizeof(T) : 1);
      if (!p) throw std::bad_alloc();
      return static_cast<T*>(p);
    }
    // Map kHuge more than needed and unmap the unaligned ends.
    const size_t bytes = mapped_bytes(n);
    void* raw =
        mmap(nullptr, bytes + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t begin = reinterpret_cast<uintptr_t>(raw);
    const uintptr_t aligned = (begin + kHuge - 1) & ~(kHuge - 1);
    if (aligned > begin) munmap(raw, aligned - begin);
    const uintptr_t end = begin + bytes + kHuge;
    if (end > aligned + bytes)
      munmap(reinterpret_cast<void*>(aligned + bytes), end - aligned - bytes);
    void* p = reinterpret_cast<void*>(aligned);
    madvise(p, bytes, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (mapped(n))
      munmap(p, mapped_bytes(n));
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>& /*other*/) const {
    return true;
  }
};

/// Marks the whole 2 MiB pages inside [p, p + bytes) for transparent huge pages: for the big
/// arrays of std::allocator (the final model's), reserved and then filled, this replaces a
/// page fault per 4 KiB by one per 2 MiB.
inline void advise_huge_pages(void* p, size_t bytes) {
  constexpr size_t kHuge = size_t{2} << 20;
  const size_t misalign = reinterpret_cast<uintptr_t>(p) & (kHuge - 1);
  const size_t lead = misalign ? kHuge - misalign : 0;
  if (bytes <= lead) return;
  const size_t len = (bytes - lead) & ~(kHuge - 1);
  if (len) madvise(static_cast<char*>(p) + lead, len, MADV_HUGEPAGE);
}

/// Reserves room for `n` elements of `v` and marks it for huge pages.
template <class V>
void reserve_huge(V& v, size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(typename V::value_type));
}

class StateStore {
 public:
  explicit StateStore(uint32_t words);
  /// Id of the packed state, inserting it if new; `inserted` tells which. Ids are dense and
  /// given in insertion order.
  uint32_t intern(const uint64_t* key, bool& inserted);
  /// Hints that `key` will be looked up soon (loads its table slot into the cache).
  void prefetch(const uint64_t* key) const {
    const size_t n = slots();
    if (n == 0) return;
    const size_t pos = hash(key) & (n - 1);
    if (words_ == 1)
      __builtin_prefetch(table1_.data() + pos);
    else
      __builtin_prefetch(table_.data() + pos);
  }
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
  uint64_t hash(const uint64_t* key) const;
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
