#include "recur/plan/warm_start.h"

#include <algorithm>
#include <thread>

#include "recur/plan/subgradient.h"

namespace recur::plan {

using scenario::PlanProblem;

std::vector<double> part_multipliers(const PlanProblem& problem, const RoomCover& cover,
                                     const std::vector<VisitCut>& cuts,
                                     const std::vector<int>& owner,
                                     const std::vector<double>& upper,
                                     const WarmStartOptions& options) {
  const size_t W = cover.windows.size();
  std::vector<double> out(W + cuts.size(), 0.0);
  const int k = static_cast<int>(problem.robots.size());
  if (k == 0 || problem.initial) return out;
  auto owner_of_room = [&](int room) {
    const int place = problem.rooms[room].place;
    return place >= 0 && place < static_cast<int>(owner.size()) ? owner[place] : -1;
  };
  const int n = std::max(1, std::min(options.threads, k));
  // Parts run n at a time; each gets an equal share of the wall-clock budget.
  const int rounds = (k + n - 1) / n;
  const double per_part = options.time_limit_s / static_cast<double>(rounds);
  // Each part writes only its own rooms' entries of `out`, so the threads never share one.
  auto solve_part = [&](int r) {
    PlanProblem alone = problem;
    alone.robots = {problem.robots[r]};
    RoomCover part;
    std::vector<size_t> window_index, cut_index;
    for (size_t w = 0; w < W; ++w)
      if (owner_of_room(cover.windows[w].room) == r) {
        part.windows.push_back(cover.windows[w]);
        window_index.push_back(w);
      }
    if (part.windows.empty()) return;
    SubgradientOptions so;
    for (size_t c = 0; c < cuts.size(); ++c)
      if (owner_of_room(cuts[c].room) == r) {
        so.cuts.push_back(cuts[c]);
        cut_index.push_back(c);
      }
    so.time_limit_s = per_part;
    so.max_steps = options.max_steps;
    so.upper_bound = r < static_cast<int>(upper.size()) ? upper[r] : 0.0;
    so.threads = 1;
    const SubgradientResult sg = subgradient_bound(alone, part, so);
    if (sg.multipliers.size() != window_index.size() + cut_index.size()) return;
    for (size_t i = 0; i < window_index.size(); ++i) out[window_index[i]] = sg.multipliers[i];
    for (size_t i = 0; i < cut_index.size(); ++i)
      out[W + cut_index[i]] = sg.multipliers[window_index.size() + i];
  };
  std::vector<std::thread> pool;
  pool.reserve(n);
  for (int w = 0; w < n; ++w)
    pool.emplace_back([&, w] {
      for (int r = w; r < k; r += n) solve_part(r);
    });
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace recur::plan
