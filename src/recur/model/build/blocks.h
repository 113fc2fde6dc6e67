#pragma once
// Append-only arrays for the transitions under construction.
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

#include "recur/base/prefault.h"
#include "recur/model/build/state_store.h"

namespace recur::model::build {

// An append-only array in blocks of 2^20 elements: growing never copies what is stored (no
// reallocation peak, no overshoot beyond one block), which matters for the transitions.
//
// From its second block on, the block after the one being filled is mapped ahead and its
// pages are faulted in on another core (base/prefault.h): on this kind of virtual machine the
// kernel's zeroing of fresh pages was about a tenth of exploring consensus N=6, all of it on
// the exploring thread. A model of one block (most) never maps a second one.
template <class T>
class Blocks {
 public:
  static constexpr size_t kShift = 20, kSize = size_t{1} << kShift;
  using Block = std::vector<T, HugePageAllocator<T>>;
  Blocks() = default;
  Blocks(std::initializer_list<T> xs) {
    for (T x : xs) push_back(x);
  }
  Blocks(const Blocks&) = delete;
  Blocks& operator=(const Blocks&) = delete;
  Blocks(Blocks&& o) noexcept { take(o); }
  Blocks& operator=(Blocks&& o) noexcept {
    if (this != &o) {
      clear();
      take(o);
    }
    return *this;
  }
  ~Blocks() { clear(); }
  /// Whether later blocks are faulted in ahead on another thread (off: one core).
  void set_fault_ahead(bool on) { fault_ahead_ = on; }
  void push_back(T x) {
    if (size_ == blocks_.size() * kSize) start_block();
    blocks_.back().push_back(x);
    ++size_;
  }
  /// Appends f(x) for each element x of o but its first `skip` (at most a block), freeing
  /// o's blocks as they are copied (o ends empty).
  template <class F>
  void append_from(Blocks& o, F f, size_t skip = 0) {
    for (Block& src : o.blocks_) {
      for (size_t i = std::exchange(skip, 0); i < src.size();) {
        if (size_ == blocks_.size() * kSize) start_block();
        Block& dst = blocks_.back();
        const size_t n = std::min(src.size() - i, kSize - dst.size());
        for (size_t k = i; k < i + n; ++k) dst.push_back(f(src[k]));
        size_ += n;
        i += n;
      }
      Block().swap(src);
    }
    o.clear();
  }
  /// Applies f to each element in place.
  template <class F>
  void transform(F f) {
    for (Block& b : blocks_)
      for (T& x : b) x = f(x);
  }
  T& operator[](size_t i) { return blocks_[i >> kShift][i & (kSize - 1)]; }
  T operator[](size_t i) const { return blocks_[i >> kShift][i & (kSize - 1)]; }
  /// Hints that element i will be read soon.
  void prefetch(size_t i) const { __builtin_prefetch(&blocks_[i >> kShift][i & (kSize - 1)]); }
  size_t size() const { return size_; }
  /// Unmaps the block mapped ahead (the array is complete).
  void drop_spare() {
    faulting_.reset();  // joins the thread before its block goes
    spare_.reset();
  }
  void clear() {
    drop_spare();
    blocks_.clear();
    blocks_.shrink_to_fit();
    size_ = 0;
  }

 private:
  // The moved-from array is left empty; its faulting thread (on the block now ours) goes on.
  void take(Blocks& o) noexcept {
    blocks_ = std::move(o.blocks_);
    spare_ = std::move(o.spare_);
    faulting_ = std::move(o.faulting_);
    fault_ahead_ = o.fault_ahead_;
    size_ = std::exchange(o.size_, 0);
  }
  void start_block() {
    if (spare_) {
      faulting_.reset();
      blocks_.push_back(std::move(*spare_));
      spare_.reset();
    } else {
      blocks_.emplace_back().reserve(kSize);  // huge pages
    }
    if (fault_ahead_ && blocks_.size() >= 2) {
      spare_ = std::make_unique<Block>();
      spare_->reserve(kSize);
      faulting_ = std::make_unique<Prefault>(spare_->data(), kSize * sizeof(T), true, 0);
    }
  }
  std::vector<Block> blocks_;
  std::unique_ptr<Block> spare_;        // the next block, mapped ahead
  std::unique_ptr<Prefault> faulting_;  // faulting in spare_'s pages
  bool fault_ahead_ = false;
  size_t size_ = 0;
};

}  // namespace recur::model::build
