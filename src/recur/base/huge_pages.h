#pragma once
// Big arrays on transparent huge pages (the system's mode is "madvise": only marked memory gets
// them). A fresh 4 KiB page costs a fault, and on this kind of virtual machine a fault costs
// more than zeroing the page: the builder's and the solvers' arrays of a few gigabytes are
// marked, so that they fault once per 2 MiB.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace recur {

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
    char* const begin = static_cast<char*>(raw);
    const size_t misalign = reinterpret_cast<uintptr_t>(raw) & (kHuge - 1);
    const size_t lead = misalign ? kHuge - misalign : 0;  // < kHuge
    char* const p = begin + lead;
    if (lead) munmap(begin, lead);
    munmap(p + bytes, kHuge - lead);  // the tail: what is left of the extra kHuge
    madvise(p, bytes, MADV_HUGEPAGE);
    return static_cast<T*>(static_cast<void*>(p));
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

}  // namespace recur
