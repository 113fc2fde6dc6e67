#pragma once
// Append-only arrays for the transitions under construction.
#include <cstddef>
#include <initializer_list>
#include <vector>

#include "recur/model/build/state_store.h"

namespace recur::model::build {

// An append-only array in blocks of 2^20 elements: growing never copies what is stored (no
// reallocation peak, no overshoot beyond one block), which matters for the transitions.
template <class T>
class Blocks {
 public:
  static constexpr size_t kShift = 20, kSize = size_t{1} << kShift;
  Blocks() = default;
  Blocks(std::initializer_list<T> xs) {
    for (T x : xs) push_back(x);
  }
  void push_back(T x) {
    if (size_ == blocks_.size() * kSize) blocks_.emplace_back().reserve(kSize);  // huge pages
    blocks_.back().push_back(x);
    ++size_;
  }
  T& operator[](size_t i) { return blocks_[i >> kShift][i & (kSize - 1)]; }
  T operator[](size_t i) const { return blocks_[i >> kShift][i & (kSize - 1)]; }
  /// Hints that element i will be read soon.
  void prefetch(size_t i) const { __builtin_prefetch(&blocks_[i >> kShift][i & (kSize - 1)]); }
  size_t size() const { return size_; }
  void clear() {
    blocks_.clear();
    blocks_.shrink_to_fit();
    size_ = 0;
  }

 private:
  std::vector<std::vector<T, HugePageAllocator<T>>> blocks_;
  size_t size_ = 0;
};

}  // namespace recur::model::build
