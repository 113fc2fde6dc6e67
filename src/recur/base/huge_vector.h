#pragma once
// Per-state vectors of the checker and the solvers on transparent huge pages (huge_pages.h).
// A fresh vector of 16 MB (two million doubles) costs 4,096 page faults when first written,
// about 27 ms on this kind of virtual machine, and 8 faults (5 ms) on huge pages; the check of
// a model of a few million states makes a dozen such vectors (values, bounds, component ids).
#include <cstddef>
#include <vector>

#include "recur/base/huge_pages.h"

namespace recur {

/// `v` becomes `n` copies of `value`, in fresh memory marked for huge pages unless its own
/// capacity is enough already.
template <class T>
void assign_huge(std::vector<T>& v, size_t n, const T& value) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);  // free first: the old block would sit beside the new one
    reserve_huge(v, n);
  }
  v.assign(n, value);
}

/// `v` becomes a copy of `from`, likewise.
template <class T>
void copy_huge(std::vector<T>& v, const std::vector<T>& from) {
  if (v.capacity() < from.size()) {
    std::vector<T>().swap(v);
    reserve_huge(v, from.size());
  }
  v.assign(from.begin(), from.end());
}

/// Frees the memory of `v`. (`v = {}` does not: it assigns an empty initializer list, which
/// keeps the capacity.)
template <class V>
void release(V& v) {
  V().swap(v);
}

/// A vector of `n` copies of `value` on huge pages.
template <class T>
std::vector<T> huge_vector(size_t n, const T& value) {
  std::vector<T> v;
  assign_huge(v, n, value);
  return v;
}

/// A copy of `from` on huge pages.
template <class T>
std::vector<T> huge_copy(const std::vector<T>& from) {
  std::vector<T> v;
  copy_huge(v, from);
  return v;
}

}  // namespace recur
