#pragma once
// Fresh memory faulted in on another core. A fresh page is zeroed by the kernel when first
// touched, and on this kind of virtual machine that runs at about 1 GB/s: a quarter of
// building a model of 27M states. A Prefault thread touches a big array's pages
// (madvise MADV_POPULATE_WRITE: no user-visible writes) ahead of the thread that fills it, so
// that the zeroing runs beside the filling instead of before each write.
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>

namespace recur {

class Prefault {
 public:
  Prefault() = default;
  /// Starts faulting in the whole pages of [p, p + bytes), in order, in chunks of 16 MiB.
  /// `enabled` = false (one core) does nothing.
  Prefault(const void* p, size_t bytes, bool enabled) {
    constexpr uintptr_t kPage = 4096;
    const uintptr_t lo = (reinterpret_cast<uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
    const uintptr_t hi = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kPage - 1);
    if (!enabled || hi <= lo || hi - lo < (size_t{8} << 20)) return;
    thread_ = std::thread([this, lo, hi] {
      constexpr uintptr_t kChunk = uintptr_t{16} << 20;
      for (uintptr_t at = lo; at < hi && !stop_.load(std::memory_order_relaxed); at += kChunk)
        // Failure (an old kernel) only means the writer faults the pages in itself.
        if (madvise(reinterpret_cast<void*>(at), std::min(kChunk, hi - at), MADV_POPULATE_WRITE))
          return;
    });
  }
  Prefault(const Prefault&) = delete;
  Prefault& operator=(const Prefault&) = delete;
  /// Stops (the writer is done or gives up) and waits for the thread.
  ~Prefault() {
    stop_.store(true, std::memory_order_relaxed);
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace recur
