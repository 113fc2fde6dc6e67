#pragma once
// Gives the allocator's free heap back to the system after a phase that freed much memory.
#if defined(__SANITIZE_ADDRESS__)
#define RECUR_HEAP_IS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RECUR_HEAP_IS_ASAN 1
#endif
#endif
#ifndef RECUR_HEAP_IS_ASAN
#include <malloc.h>
#endif

namespace recur {

inline void trim_free_heap() {
#ifndef RECUR_HEAP_IS_ASAN
  malloc_trim(0);
#endif
  // Under AddressSanitizer malloc is ASan's and glibc's heap holds nothing of ours; calling
  // glibc's malloc_trim there from a worker thread initialises glibc's arenas behind ASan's back,
  // and that thread's exit then aborts in __malloc_arena_thread_freeres (seen in a sweep).
}

}  // namespace recur
