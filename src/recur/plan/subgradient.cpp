#include "recur/plan/subgradient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "recur/plan/robot_pricing.h"

namespace recur::plan {

using scenario::PlanProblem;

namespace {

// How often a window counts a path: presence at its first step plus each arrival at a
// later step (the master's u/v link counting, so the two bounds relax the same rows).
double window_count(const CoverWindow& w, int room_place, const RobotPath& path) {
  double n = 0;
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const int t = w.steps[i];
    if (path.place[t] != room_place) continue;
    if (i == 0 || path.place[t - 1] != room_place) n += 1;
  }
  return n;
}

}  // namespace

SubgradientResult subgradient_bound(const PlanProblem& problem, const RoomCover& cover,
                                    const SubgradientOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  SubgradientResult out;
  const int k = static_cast<int>(problem.robots.size());
  const int P = static_cast<int>(problem.places.size());
  const size_t W = cover.windows.size();
  if (W == 0 || k == 0) return out;
  std::vector<double> pi(W, 0.0), g(W);
  StepPrices prices(problem);
  double theta = 2.0;
  int since_better = 0;
  out.bound = -1e300;
  const int n = std::max(1, std::min(options.threads, k));
  std::vector<std::vector<RobotPath>> paths(k);
  for (int step = 0; step < options.max_steps && elapsed() < options.time_limit_s; ++step) {
    prices.clear();
    for (size_t w = 0; w < W; ++w) {
      if (pi[w] == 0) continue;
      const CoverWindow& win = cover.windows[w];
      const int pj = problem.rooms[win.room].place;
      for (int t : win.steps) prices.arrive[static_cast<size_t>(t) * P + pj] -= pi[w];
      prices.stay[static_cast<size_t>(win.steps.front()) * P + pj] -= pi[w];
    }
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (int w = 0; w < n; ++w)
      pool.emplace_back([&, w] {
        for (int r = w; r < k; r += n) paths[r] = price_robot(problem, r, prices, 1.0);
      });
    for (auto& th : pool) th.join();
    double value = 0;
    for (size_t w = 0; w < W; ++w) value += pi[w];
    for (int r = 0; r < k; ++r) {
      if (paths[r].empty()) return out;  // a robot with no path: the caller reports it
      value += paths[r].front().cost;
    }
    ++out.steps;
    if (value > out.bound + 1e-9) {
      out.bound = value;
      since_better = 0;
    } else if (++since_better >= 20) {
      theta /= 2;
      since_better = 0;
      if (theta < 1e-4) break;
    }
    // g = 1 - coverage of each window by the robots' cheapest paths
    double norm = 0;
    for (size_t w = 0; w < W; ++w) {
      const CoverWindow& win = cover.windows[w];
      const int pj = problem.rooms[win.room].place;
      double c = 0;
      for (int r = 0; r < k; ++r) c += window_count(win, pj, paths[r].front());
      g[w] = 1 - c;
      if (pi[w] > 0 || g[w] > 0) norm += g[w] * g[w];
    }
    if (options.on_cover &&
        std::all_of(g.begin(), g.end(), [](double gw) { return gw <= 0; })) {
      std::vector<RobotPath> cheapest;
      cheapest.reserve(k);
      for (int r = 0; r < k; ++r) cheapest.push_back(paths[r].front());
      options.on_cover(cheapest);
    }
    if (norm == 0) break;  // the relaxed paths cover every window exactly: optimal duals
    const double target = std::max(options.upper_bound, value + 1.0);
    const double s = theta * (target - value) / norm;
    for (size_t w = 0; w < W; ++w) pi[w] = std::max(0.0, pi[w] + s * g[w]);
  }
  return out;
}

}  // namespace recur::plan
