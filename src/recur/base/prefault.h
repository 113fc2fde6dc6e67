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
  /// `enabled` = false (one core) does nothing, nor does a range below `min_bytes` (by
  /// default 8 MiB: below that a thread costs about what it saves, unless the caller has
  /// work to do meanwhile).
  Prefault(void* p, size_t bytes, bool enabled, size_t min_bytes = size_t{8} << 20) {
    constexpr size_t kPage = 4096;
    char* const base = static_cast<char*>(p);
    const size_t lead = (kPage - (reinterpret_cast<uintptr_t>(base) & (kPage - 1))) & (kPage - 1);
    if (!enabled || bytes < lead + min_bytes || bytes <= lead) return;
    char* const lo = base + lead;
    const size_t len = (bytes - lead) & ~(kPage - 1);
    thread_ = std::thread([this, lo, len] {
      constexpr size_t kChunk = size_t{16} << 20;
      for (size_t at = 0; at < len && !stop_.load(std::memory_order_relaxed); at += kChunk)
        // Failure (an old kernel) only means the writer faults the pages in itself.
        if (madvise(lo + at, std::min(kChunk, len - at), MADV_POPULATE_WRITE)) return;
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
