// Levels of the SCC graph and a small parallel loop (see block_schedule.h).
#include "recur/solve/block_schedule.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace recur::solve {

std::vector<std::vector<uint32_t>> component_levels(const model::SparseMatrix& m,
                                                    const Components& comp,
                                                    const std::vector<uint32_t>& start,
                                                    const std::vector<uint32_t>& members,
                                                    const Bitset* rows) {
  std::vector<uint32_t> level(comp.count, 0);
  uint32_t top = 0;
  for (uint32_t k = 0; k < comp.count; ++k) {  // successor components come first
    for (uint32_t i = start[k]; i < start[k + 1]; ++i) {
      uint32_t s = members[i];
      for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) {
        if (rows && !rows->test(r)) continue;
        for (uint32_t t : m.row_cols(r))
          if (uint32_t c = comp.of[t]; c != kNoComponent && c != k)
            level[k] = std::max(level[k], level[c] + 1);
      }
    }
    top = std::max(top, level[k]);
  }
  std::vector<std::vector<uint32_t>> levels(comp.count > 0 ? top + 1 : 0);
  for (uint32_t k = 0; k < comp.count; ++k) levels[level[k]].push_back(k);
  return levels;
}

void run_parallel(uint32_t count, uint32_t workers,
                  const std::function<void(uint32_t, uint32_t)>& task) {
  workers = std::max<uint32_t>(1, std::min(workers, count));
  std::atomic<uint32_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](uint32_t worker) {
    try {
      for (uint32_t i = next++; i < count; i = next++) task(i, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = count;  // the others stop after their current task
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (uint32_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace recur::solve
