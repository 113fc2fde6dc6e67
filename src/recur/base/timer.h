#pragma once
#include <chrono>
#include <cstddef>

namespace recur {

/// Wall-clock stopwatch started at construction.
class Timer {
 public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Peak resident set size of this process in bytes (0 when unknown).
size_t peak_memory_bytes();

/// Current resident set size of this process in bytes (0 when unknown): what --memory-limit
/// bounds.
size_t current_memory_bytes();

}  // namespace recur
