#pragma once
// The pause of a spin-wait: tells the core that this loop only waits for another thread, so
// that it yields its pipeline to the sibling hyper-thread and leaves the loop without a
// memory-order mis-speculation when the awaited write lands.
#include <thread>

namespace recur {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__) || defined(__arm__)
  asm volatile("yield");
#else
  std::this_thread::yield();
#endif
}

}  // namespace recur
