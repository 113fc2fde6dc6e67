// The pair neighbourhood of neighbourhood.h. A pair's search prices its two robots at the
// multipliers of the windows the fixed robots leave open (the same link counting as the
// subgradient bound: presence at a window's first step or an arrival later earns its
// multiplier), and repairs at every step, both ways round: x's priced path kept, y priced
// around it on what x leaves open. Both Lagrangian values are lower bounds of what they
// relax, so a pair whose value reaches its energy, or a repair whose value reaches what y may
// still spend, is given up at once.
#include "recur/plan/neighbourhood.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>
#include <utility>

#include "recur/plan/row_cuts.h"

namespace recur::plan {

using scenario::PlanProblem;

namespace {

using Clock = std::chrono::steady_clock;

// Path costs at or above this used a forbidden place or move (forbid_path adds 1e9).
constexpr double kForbiddenCost = 1e8;

// Runs f(0) and f(1), side by side when there are two threads.
template <class F>
void both(int threads, F&& f) {
  if (threads < 2) {
    f(0);
    f(1);
    return;
  }
  std::thread other([&] { f(1); });
  f(0);
  other.join();
}

bool hits(const CoverWindow& win, int place, const RobotPath& path) {
  return std::any_of(win.steps.begin(), win.steps.end(),
                     [&](int t) { return path.place[t] == place; });
}

// Each visit cut is scaled to right-hand side kCutScale, as in the subgradient bound
// (subgradient.cpp), so that its multipliers carry over.
constexpr double kCutScale = 20.0;

// The rows a Lagrangian of the pair or of one robot dualises: the windows still open and the
// visit cuts with what the other robots' paths already put on their left-hand sides taken
// off the right (in the scaled units; a cut they already meet is dropped). Multipliers are
// the windows' then the cuts'.
struct Rows {
  std::vector<int> windows;
  std::vector<int> cuts;
  std::vector<double> cut_rhs;
  size_t size() const { return windows.size() + cuts.size(); }
};

// A cut's left-hand side for one path, scaled: (arrivals * A + presence * S) * kCutScale / rhs.
double cut_lhs(const PlanProblem& problem, const VisitCut& cut, const RobotPath& path) {
  const int pj = problem.rooms[cut.room].place;
  double lhs = 0;
  for (int t = 1; t <= problem.period; ++t) {
    if (path.place[t] != pj) continue;
    lhs += static_cast<double>(cut.presence);
    if (path.place[t - 1] != pj) lhs += static_cast<double>(cut.arrivals);
  }
  return lhs * kCutScale / static_cast<double>(cut.rhs);
}

void add_rewards(const PlanProblem& problem, const RoomCover& cover,
                 const std::vector<VisitCut>& cuts, const Rows& rows, const std::vector<double>& mu,
                 StepPrices& prices) {
  const size_t P = static_cast<size_t>(prices.places);
  for (size_t i = 0; i < rows.windows.size(); ++i) {
    if (mu[i] == 0) continue;
    const CoverWindow& win = cover.windows[rows.windows[i]];
    const size_t pj = static_cast<size_t>(problem.rooms[win.room].place);
    for (int t : win.steps) prices.arrive[static_cast<size_t>(t) * P + pj] -= mu[i];
    prices.stay[static_cast<size_t>(win.steps.front()) * P + pj] -= mu[i];
  }
  for (size_t i = 0; i < rows.cuts.size(); ++i) {
    const double m = mu[rows.windows.size() + i];
    if (m == 0) continue;
    const VisitCut& cut = cuts[rows.cuts[i]];
    const size_t pj = static_cast<size_t>(problem.rooms[cut.room].place);
    const double scale = m * kCutScale / static_cast<double>(cut.rhs);
    for (int t = 1; t <= problem.period; ++t) {
      prices.at[static_cast<size_t>(t) * P + pj] -= scale * static_cast<double>(cut.presence);
      prices.arrive[static_cast<size_t>(t) * P + pj] -= scale * static_cast<double>(cut.arrivals);
    }
  }
}

// The Lagrangian's constant (sum of multipliers times right-hand sides) and, into g, each
// row's right-hand side less what `paths` put on its left.
double rows_value(const Rows& rows, const std::vector<double>& mu) {
  double v = 0;
  for (size_t i = 0; i < rows.windows.size(); ++i) v += mu[i];
  for (size_t i = 0; i < rows.cuts.size(); ++i) v += mu[rows.windows.size() + i] * rows.cut_rhs[i];
  return v;
}

void subgradient_of(const PlanProblem& problem, const RoomCover& cover,
                    const std::vector<VisitCut>& cuts, const Rows& rows,
                    const std::vector<const RobotPath*>& paths, std::vector<double>& g) {
  g.assign(rows.size(), 0.0);
  for (size_t i = 0; i < rows.windows.size(); ++i) {
    const CoverWindow& win = cover.windows[rows.windows[i]];
    const int pj = problem.rooms[win.room].place;
    g[i] = 1;
    for (const RobotPath* p : paths) g[i] -= window_visits(win, pj, *p);
  }
  for (size_t i = 0; i < rows.cuts.size(); ++i) {
    double& gi = g[rows.windows.size() + i];
    gi = rows.cut_rhs[i];
    for (const RobotPath* p : paths) gi -= cut_lhs(problem, cuts[rows.cuts[i]], *p);
  }
}

// The rows of `from` left once `others` are fixed too: the windows none of them hits, the cuts
// they do not meet yet (right-hand sides lowered by their share); `mu` (indexed as `from`'s
// rows) gives the starting multipliers, into `mu_out`.
Rows restrict(const PlanProblem& problem, const RoomCover& cover, const std::vector<VisitCut>& cuts,
              const Rows& from, const std::vector<double>& mu,
              const std::vector<const RobotPath*>& others, std::vector<double>& mu_out) {
  Rows rows;
  std::vector<double> cut_mu;
  mu_out.clear();
  for (size_t i = 0; i < from.windows.size(); ++i) {
    const CoverWindow& win = cover.windows[from.windows[i]];
    const int pj = problem.rooms[win.room].place;
    if (std::any_of(others.begin(), others.end(),
                    [&](const RobotPath* p) { return hits(win, pj, *p); }))
      continue;
    rows.windows.push_back(from.windows[i]);
    mu_out.push_back(mu[i]);
  }
  for (size_t i = 0; i < from.cuts.size(); ++i) {
    double rhs = from.cut_rhs[i];
    for (const RobotPath* p : others) rhs -= cut_lhs(problem, cuts[from.cuts[i]], *p);
    if (rhs <= 1e-9) continue;
    rows.cuts.push_back(from.cuts[i]);
    rows.cut_rhs.push_back(rhs);
    cut_mu.push_back(mu[from.windows.size() + i]);
  }
  mu_out.insert(mu_out.end(), cut_mu.begin(), cut_mu.end());
  return rows;
}

// No two robots in one place at a step, no two through one door in opposite directions.
bool conflict_free(const std::vector<RobotPath>& paths, int T) {
  const size_t k = paths.size();
  for (int t = 0; t <= T; ++t)
    for (size_t a = 0; a < k; ++a)
      for (size_t b = a + 1; b < k; ++b) {
        if (paths[a].place[t] == paths[b].place[t]) return false;
        if (t < T && paths[a].place[t] == paths[b].place[t + 1] &&
            paths[a].place[t + 1] == paths[b].place[t])
          return false;
      }
  return true;
}

bool covers_all(const PlanProblem& problem, const RoomCover& cover,
                const std::vector<RobotPath>& paths) {
  for (const CoverWindow& win : cover.windows) {
    const int pj = problem.rooms[win.room].place;
    if (std::none_of(paths.begin(), paths.end(),
                     [&](const RobotPath& p) { return hits(win, pj, p); }))
      return false;
  }
  return true;
}

// Polyak's step towards `target` along g (projected: a multiplier at 0 does not go down).
// False when g is 0 where it could move, i.e. the multipliers cannot change.
bool polyak_step(std::vector<double>& mu, const std::vector<double>& g, double theta, double target,
                 double value) {
  double norm = 0;
  for (size_t i = 0; i < mu.size(); ++i)
    if (mu[i] > 0 || g[i] > 0) norm += g[i] * g[i];
  if (norm == 0) return false;
  const double s = theta * std::max(target - value, 1.0) / norm;
  for (size_t i = 0; i < mu.size(); ++i) mu[i] = std::max(0.0, mu[i] + s * g[i]);
  return true;
}

// Robot y's cheapest path found around `base` (the fixed robots' and x's paths forbidden)
// that covers every window of `rows`, starting from multipliers `mu`, when one costs less
// than `budget` energy; none when a step's Lagrangian value shows that no such path exists
// (every path of y that covers the windows and meets the cuts costs at least that value), or
// the steps run out.
std::optional<RobotPath> repair(const PlanProblem& problem, const RoomCover& cover,
                                const std::vector<VisitCut>& cuts, int y, const StepPrices& base,
                                const Rows& rows, std::vector<double> mu, int64_t budget,
                                int steps) {
  if (budget <= 0) return std::nullopt;
  double theta = 1.0, best_value = -1e300;
  std::vector<double> g;
  for (int s = 0; s < steps; ++s) {
    StepPrices prices = base;
    add_rewards(problem, cover, cuts, rows, mu, prices);
    const std::vector<RobotPath> priced = price_robot(problem, y, prices);
    if (priced.empty() || priced.front().cost >= kForbiddenCost) return std::nullopt;
    const RobotPath& p = priced.front();
    const bool all = std::all_of(rows.windows.begin(), rows.windows.end(), [&](int w) {
      return hits(cover.windows[w], problem.rooms[cover.windows[w].room].place, p);
    });
    if (all) {
      if (p.energy < budget) return p;
      return std::nullopt;
    }
    const double value = p.cost + rows_value(rows, mu);
    if (value > static_cast<double>(budget) - 1 + 1e-6) return std::nullopt;
    if (value > best_value)
      best_value = value;
    else
      theta /= 2;
    subgradient_of(problem, cover, cuts, rows, {&p}, g);
    if (!polyak_step(mu, g, theta, static_cast<double>(budget), value)) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

NeighbourhoodResult improve_by_pairs(const PlanProblem& problem, const RoomCover& cover,
                                     std::vector<RobotPath> paths,
                                     const NeighbourhoodOptions& options) {
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  NeighbourhoodResult out;
  const int k = static_cast<int>(paths.size());
  const int T = problem.period;
  const size_t W = cover.windows.size();
  auto total = [&] {
    int64_t e = 0;
    for (const RobotPath& p : paths) e += p.energy;
    return e;
  };
  out.energy = total();
  out.paths = paths;
  if (k < 2 || problem.initial) return out;

  // Every row of the floor, with the start multipliers.
  Rows all_rows;
  for (size_t w = 0; w < W; ++w) all_rows.windows.push_back(static_cast<int>(w));
  for (size_t c = 0; c < options.cuts.size(); ++c) {
    all_rows.cuts.push_back(static_cast<int>(c));
    all_rows.cut_rhs.push_back(kCutScale);
  }
  std::vector<double> all_mu(all_rows.size(), 0.0);
  for (size_t i = 0; i < all_mu.size() && i < options.start.size(); ++i)
    all_mu[i] = std::max(0.0, options.start[i]);

  // The pairs: robots whose parts share a door, the ones whose charge rates differ most first
  // (a fast robot can take over a slow one's tour: docs/large-scale-method.md).
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b) {
      bool touch = options.owner.empty();
      for (size_t p = 0; p < options.owner.size() && !touch; ++p) {
        if (options.owner[p] != a) continue;
        for (int q : problem.doors[p]) touch = touch || options.owner[q] == b;
      }
      if (touch) pairs.emplace_back(a, b);
    }
  auto rate_gap = [&](const std::pair<int, int>& ab) {
    return std::abs(problem.robots[ab.first].charge - problem.robots[ab.second].charge);
  };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const auto& x, const auto& y) { return rate_gap(x) > rate_gap(y); });

  // The robot whose part holds a row's room (-1: none, or no parts given).
  auto owner_of_row = [&](const Rows& rows, size_t j) {
    const int room = j < rows.windows.size()
                         ? cover.windows[rows.windows[j]].room
                         : options.cuts[rows.cuts[j - rows.windows.size()]].room;
    const int place = problem.rooms[room].place;
    return static_cast<size_t>(place) < options.owner.size() ? options.owner[place] : -1;
  };

  // One pair's search; true when the caller took a cheaper schedule.
  auto search_pair = [&](int a, int b) -> bool {
    ++out.pairs;
    const std::array<int, 2> robot{a, b};
    const int64_t energy = paths[a].energy + paths[b].energy;
    StepPrices base(problem);
    std::vector<const RobotPath*> fixed;
    for (int r = 0; r < k; ++r)
      if (r != a && r != b) {
        forbid_path(problem, paths[r], base);
        fixed.push_back(&paths[r]);
      }
    std::vector<double> lambda;
    const Rows rows = restrict(problem, cover, options.cuts, all_rows, all_mu, fixed, lambda);
    double theta = 1.0, best_value = -1e300;
    int since_better = 0;
    std::vector<double> g;
    for (int step = 0; step < options.steps && elapsed() < options.time_limit_s; ++step) {
      ++out.steps;
      StepPrices prices = base;
      add_rewards(problem, cover, options.cuts, rows, lambda, prices);
      std::array<std::vector<RobotPath>, 2> priced;
      both(options.threads, [&](int i) { priced[i] = price_robot(problem, robot[i], prices); });
      if (priced[0].empty() || priced[1].empty()) return false;
      const double value =
          priced[0].front().cost + priced[1].front().cost + rows_value(rows, lambda);
      // Every pair of paths around the fixed robots that covers the open windows costs at
      // least `value`: energies are integers, so none is cheaper than the pair's now.
      if (value > static_cast<double>(energy) - 1 + 1e-6) return false;
      // Repairs both ways round: robot[i]'s path kept, the other priced around it. At the
      // pair's multipliers the first robot's cheapest path is an extreme (the relaxation's
      // fast robot does both parts' rounds, the slow one stays home), so it is also priced
      // with the other robot's rooms worth a little less (alpha < 1), which gives it the
      // days in between: some of the neighbour's rounds, not all.
      std::vector<std::pair<int, double>> variants;
      for (int i = 0; i < 2; ++i)
        for (double alpha : options.alphas) variants.emplace_back(i, alpha);
      std::vector<std::optional<std::pair<RobotPath, RobotPath>>> found(variants.size());
      std::atomic<size_t> next_variant{0};
      auto work = [&] {
        for (size_t v = next_variant++; v < variants.size(); v = next_variant++) {
          const auto [i, alpha] = variants[v];
          RobotPath x = priced[i].front();
          if (alpha < 1) {
            std::vector<double> scaled = lambda;
            for (size_t j = 0; j < rows.size(); ++j)
              if (owner_of_row(rows, j) == robot[1 - i]) scaled[j] *= alpha;
            StepPrices own = base;
            add_rewards(problem, cover, options.cuts, rows, scaled, own);
            const std::vector<RobotPath> px = price_robot(problem, robot[i], own);
            if (px.empty()) continue;
            x = px.front();
          }
          if (x.cost >= kForbiddenCost || x.energy >= energy) continue;
          std::vector<double> mu;
          const Rows left = restrict(problem, cover, options.cuts, rows, lambda, {&x}, mu);
          StepPrices around = base;
          forbid_path(problem, x, around);
          std::optional<RobotPath> y =
              repair(problem, cover, options.cuts, robot[1 - i], around, left, std::move(mu),
                     energy - x.energy, options.repair_steps);
          if (y) found[v] = std::make_pair(std::move(x), std::move(*y));
        }
      };
      {
        std::vector<std::thread> pool;
        for (int w = 1; w < options.threads; ++w) pool.emplace_back(work);
        work();
        for (auto& th : pool) th.join();
      }
      for (size_t v = 0; v < variants.size(); ++v) {
        if (!found[v]) continue;
        ++out.repairs;
        const int i = variants[v].first;
        std::vector<RobotPath> next = paths;
        next[robot[i]] = found[v]->first;
        next[robot[1 - i]] = found[v]->second;
        if (!conflict_free(next, T) || !covers_all(problem, cover, next)) continue;
        if (options.accept && !options.accept(next)) continue;
        paths = std::move(next);
        ++out.improvements;
        return true;
      }
      // The pair's subgradient step (Polyak towards the pair's energy).
      if (value > best_value + 1e-9) {
        best_value = value;
        since_better = 0;
      } else if (++since_better >= 10) {
        theta /= 2;
        since_better = 0;
      }
      subgradient_of(problem, cover, options.cuts, rows, {&priced[0].front(), &priced[1].front()},
                     g);
      if (!polyak_step(lambda, g, theta, static_cast<double>(energy), value)) return false;
    }
    return false;
  };

  bool improved = true;
  while (improved && elapsed() < options.time_limit_s) {
    improved = false;
    for (const auto& [a, b] : pairs) {
      if (elapsed() >= options.time_limit_s) break;
      while (elapsed() < options.time_limit_s && search_pair(a, b)) improved = true;
    }
  }
  out.paths = paths;
  out.energy = total();
  return out;
}

}  // namespace recur::plan
