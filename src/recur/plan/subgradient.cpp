#include "recur/plan/subgradient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "recur/plan/robot_pricing.h"

namespace recur::plan {

using scenario::PlanProblem;

namespace {

constexpr double kDeflection = 0.7;
// Steps without a better bound before the step length halves.
constexpr int kPatience = 40;
// Each cut is scaled to right-hand side kCutScale: a room has one to four cuts against a
// window per step, and unscaled the cuts' multipliers grow far too slowly (measured).
constexpr double kCutScale = 20.0;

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
  // Multipliers: the windows, then the cuts (each scaled to right-hand side kCutScale).
  const size_t C = options.cuts.size();
  std::vector<double> pi(W + C, 0.0), g(W + C), d(W + C, 0.0);
  if (options.start.size() == W + C)
    for (size_t i = 0; i < W + C; ++i) pi[i] = std::max(0.0, options.start[i]);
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
    for (size_t c = 0; c < C; ++c) {
      if (pi[W + c] == 0) continue;
      const VisitCut& cut = options.cuts[c];
      const int pj = problem.rooms[cut.room].place;
      const double rhs = static_cast<double>(cut.rhs) / kCutScale;
      for (int t = 1; t <= problem.period; ++t) {
        prices.at[static_cast<size_t>(t) * P + pj] -=
            pi[W + c] * static_cast<double>(cut.presence) / rhs;
        prices.arrive[static_cast<size_t>(t) * P + pj] -=
            pi[W + c] * static_cast<double>(cut.arrivals) / rhs;
      }
    }
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (int w = 0; w < n; ++w)
      pool.emplace_back([&, w] {
        for (int r = w; r < k; r += n) paths[r] = price_robot(problem, r, prices, 1.0);
      });
    for (auto& th : pool) th.join();
    // The value in floating point, less a margin for rounding: each multiplier enters at
    // most (its steps + 2) prices, and each robot's programme adds a price at most once per
    // step, so k * 1e-9 of the multipliers' magnitudes bounds the error for T below 1e6.
    double value = 0, magnitude = 1;
    for (size_t w = 0; w < W; ++w) {
      value += pi[w];
      magnitude += pi[w] * static_cast<double>(cover.windows[w].steps.size() + 2);
    }
    for (size_t c = 0; c < C; ++c) {
      value += kCutScale * pi[W + c];
      magnitude += kCutScale * pi[W + c] * static_cast<double>(2 * problem.period + 1);
    }
    for (int r = 0; r < k; ++r) {
      if (paths[r].empty()) return out;  // a robot with no path: the caller reports it
      value += paths[r].front().cost;
      magnitude += std::abs(paths[r].front().cost);
    }
    value -= 1e-9 * static_cast<double>(k) * magnitude;
    ++out.steps;
    if (value > out.bound + 1e-9) {
      out.bound = value;
      out.multipliers = pi;
      out.paths.clear();
      for (int r = 0; r < k; ++r) out.paths.push_back(paths[r].front());
      since_better = 0;
      if (options.on_better) options.on_better(out.steps, value);
    } else if (++since_better >= kPatience) {
      theta /= 2;
      since_better = 0;
      if (theta < 1e-4) break;
    }
    // g = 1 - coverage of each window by the robots' cheapest paths
    double norm = 0, g_norm = 0;
    for (size_t w = 0; w < W; ++w) {
      const CoverWindow& win = cover.windows[w];
      const int pj = problem.rooms[win.room].place;
      double c = 0;
      for (int r = 0; r < k; ++r) c += window_count(win, pj, paths[r].front());
      g[w] = 1 - c;
    }
    for (size_t c = 0; c < C; ++c) {
      const VisitCut& cut = options.cuts[c];
      const int pj = problem.rooms[cut.room].place;
      double lhs = 0;
      for (int r = 0; r < k; ++r) {
        const auto& place = paths[r].front().place;
        for (int t = 1; t <= problem.period; ++t) {
          if (place[t] != pj) continue;
          lhs += static_cast<double>(cut.presence);
          if (place[t - 1] != pj) lhs += static_cast<double>(cut.arrivals);
        }
      }
      g[W + c] = kCutScale * (1 - lhs / static_cast<double>(cut.rhs));
    }
    // Deflection (a share of the last direction): the iterates' average, not any one of them,
    // is what violates the rows whose multipliers must grow, the cuts' above all.
    for (size_t i = 0; i < W + C; ++i) {
      d[i] = g[i] + kDeflection * d[i];
      if (pi[i] <= 0 && d[i] < 0) d[i] = 0;  // projected: a multiplier at 0 cannot go down
      norm += d[i] * d[i];
      if (pi[i] > 0 || g[i] > 0) g_norm += g[i] * g[i];
    }
    if (options.on_cover && std::all_of(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(W),
                                        [](double gw) { return gw <= 0; })) {
      std::vector<RobotPath> cheapest;
      cheapest.reserve(k);
      for (int r = 0; r < k; ++r) cheapest.push_back(paths[r].front());
      options.on_cover(cheapest);
    }
    if (g_norm == 0) break;       // the relaxed paths cover every window exactly: optimal duals
    if (norm < 1e-12 * g_norm) {  // the deflection cancelled out: plain subgradient
      d = g;
      norm = g_norm;
    }
    // Polyak's step length (on the subgradient), taken along the deflected direction.
    const double target = std::max(options.upper_bound, value + 1.0);
    const double s = theta * (target - value) / std::sqrt(g_norm * norm);
    for (size_t w = 0; w < W + C; ++w) pi[w] = std::max(0.0, pi[w] + s * d[w]);
  }
  return out;
}

}  // namespace recur::plan
