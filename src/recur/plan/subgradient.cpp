#include "recur/plan/subgradient.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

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

// The rows each robot's programme carries exactly: each robot's requests (valid indices below
// `rows`, no repeats) up to `limit`, as a list and as a mask over the rows.
struct Tracked {
  std::vector<std::vector<int>> lists;
  std::vector<std::vector<char>> exactly;
};
Tracked tracked(const std::vector<std::vector<int>>& requested, int robots, size_t rows,
                size_t limit) {
  Tracked t{std::vector<std::vector<int>>(robots),
            std::vector<std::vector<char>>(robots, std::vector<char>(rows, 0))};
  for (int r = 0; r < robots && r < static_cast<int>(requested.size()); ++r)
    for (int i : requested[r])
      if (i >= 0 && static_cast<size_t>(i) < rows && t.lists[r].size() < limit &&
          !t.exactly[r][i]) {
        t.lists[r].push_back(i);
        t.exactly[r][i] = 1;
      }
  return t;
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
  const size_t R = options.row_cuts.size();
  // Count rows: family f's interval i is multiplier W + C + R + row_base[f] + i.
  const size_t F = options.count_families.size();
  std::vector<size_t> row_base(F + 1, 0);
  for (size_t f = 0; f < F; ++f)
    row_base[f + 1] = row_base[f] + options.count_families[f].intervals.size();
  const size_t Q0 = W + C + R;
  const size_t N = Q0 + row_base[F];
  std::vector<double> pi(N, 0.0), g(N), d(N, 0.0);
  if (options.start.size() <= N)
    for (size_t i = 0; i < options.start.size(); ++i) pi[i] = std::max(0.0, options.start[i]);
  // Which robot prices which row cut (at most 4 each) and which count family (at most 2)
  // exactly; the rest price them by their visit counts.
  const Tracked cuts_tracked = tracked(options.row_tracking, k, R, 4);
  const Tracked counts_tracked = tracked(options.count_tracking, k, F, 2);
  const std::vector<std::vector<int>>& tracking = cuts_tracked.lists;
  const std::vector<std::vector<char>>& tracks = cuts_tracked.exactly;
  const std::vector<std::vector<int>>& counting = counts_tracked.lists;
  const std::vector<std::vector<char>>& counts_exactly = counts_tracked.exactly;
  // A count row's multiplier (scaled to right-hand side 1) prices each visit to its rooms in
  // its interval at rho / |Q|; `sign` as for the row cuts below.
  auto add_count_family = [&](StepPrices& to, size_t f, double sign) {
    const CountFamily& fam = options.count_families[f];
    const double q = static_cast<double>(fam.rooms.size());
    for (size_t i = 0; i < fam.intervals.size(); ++i) {
      const double rho = pi[Q0 + row_base[f] + i] / q;
      if (rho == 0) continue;
      const auto [first, last] = fam.intervals[i];
      for (int room : fam.rooms) {
        const int pj = problem.rooms[room].place;
        for (int t = first; t <= last; ++t)
          to.arrive[static_cast<size_t>(t) * P + pj] += sign * rho;
        to.stay[static_cast<size_t>(first) * P + pj] += sign * rho;
      }
    }
  };
  // A row cut's multiplier enters a window's prices like the window's own multiplier (its
  // visit-count upper bound); `sign` -1 adds it, +1 takes it back out.
  auto add_row_cut = [&](StepPrices& to, size_t c, double sign) {
    const RowCut& cut = options.row_cuts[c];
    const int pj = problem.rooms[cut.room].place;
    for (int w : cut.windows) {
      const auto& steps = cover.windows[w].steps;
      for (int t : steps) to.arrive[static_cast<size_t>(t) * P + pj] += sign * pi[W + C + c];
      to.stay[static_cast<size_t>(steps.front()) * P + pj] += sign * pi[W + C + c];
    }
  };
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
    for (size_t c = 0; c < R; ++c)
      if (pi[W + C + c] != 0) add_row_cut(prices, c, -1.0);
    for (size_t f = 0; f < F; ++f) add_count_family(prices, f, -1.0);
    auto price = [&](int r) {
      if (tracking[r].empty() && counting[r].empty()) {
        paths[r] = price_robot(problem, r, prices, 1.0);
        return;
      }
      StepPrices own = prices;
      std::vector<TrackedCut> exact;
      for (int c : tracking[r]) {
        if (pi[W + C + c] != 0) add_row_cut(own, static_cast<size_t>(c), 1.0);
        exact.push_back(tracked_cut(problem, cover, options.row_cuts[c], pi[W + C + c]));
      }
      std::vector<TrackedCount> exact_counts;
      for (int f : counting[r]) {
        add_count_family(own, static_cast<size_t>(f), 1.0);
        const CountFamily& fam = options.count_families[f];
        std::vector<double> rho;
        for (size_t i = 0; i < fam.intervals.size(); ++i)
          rho.push_back(pi[Q0 + row_base[f] + i] / static_cast<double>(fam.rooms.size()));
        exact_counts.push_back(tracked_count(problem, fam, rho));
      }
      paths[r] = price_robot(problem, r, own, 1.0, exact, exact_counts);
    };
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (int w = 0; w < n; ++w)
      pool.emplace_back([&, w] {
        for (int r = w; r < k; r += n) price(r);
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
    for (size_t c = 0; c < R; ++c) {
      value += 2 * pi[W + C + c];
      double steps = 0;
      for (int w : options.row_cuts[c].windows)
        steps += static_cast<double>(cover.windows[w].steps.size() + 2);
      magnitude += pi[W + C + c] * (2 + steps);
    }
    for (size_t f = 0; f < F; ++f)
      for (size_t i = 0; i < options.count_families[f].intervals.size(); ++i) {
        const double rho = pi[Q0 + row_base[f] + i];
        const auto [first, last] = options.count_families[f].intervals[i];
        value += rho;
        magnitude += rho * (1 + static_cast<double>(last - first + 2));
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
      for (int r = 0; r < k; ++r) c += window_visits(win, pj, paths[r].front());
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
    for (size_t c = 0; c < R; ++c) {
      double lhs = 0;
      for (int r = 0; r < k; ++r)
        lhs += tracks[r][c]
                   ? row_cut_coefficient(problem, cover, options.row_cuts[c], paths[r].front())
                   : row_cut_relaxed(problem, cover, options.row_cuts[c], paths[r].front());
      g[W + C + c] = 2 - lhs;
    }
    for (size_t f = 0; f < F; ++f) {
      const CountFamily& fam = options.count_families[f];
      const int q = static_cast<int>(fam.rooms.size());
      for (size_t i = 0; i < fam.intervals.size(); ++i) {
        double lhs = 0;
        for (int r = 0; r < k; ++r) {
          const int v = count_visits(problem, fam, i, paths[r].front());
          lhs += counts_exactly[r][f] ? std::min(v, q) : v;
        }
        g[Q0 + row_base[f] + i] = 1 - lhs / q;
      }
    }
    if (options.on_step) {
      std::vector<RobotPath> cheapest;
      cheapest.reserve(k);
      for (int r = 0; r < k; ++r) cheapest.push_back(paths[r].front());
      options.on_step(cheapest);
    }
    // Deflection (a share of the last direction): the iterates' average, not any one of them,
    // is what violates the rows whose multipliers must grow, the cuts' above all.
    for (size_t i = 0; i < N; ++i) {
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
    for (size_t w = 0; w < N; ++w) pi[w] = std::max(0.0, pi[w] + s * d[w]);
  }
  return out;
}

}  // namespace recur::plan
