#include "recur/base/timer.h"

#include <sys/resource.h>

namespace recur {

size_t peak_memory_bytes() {
  struct rusage u {};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return static_cast<size_t>(u.ru_maxrss) * 1024;  // Linux reports kilobytes
}

}  // namespace recur
