// Forward dynamic programming over one robot's (step, place, charge) graph, once per start
// charge: the end condition (charge at T >= start charge) couples the two ends, so each
// start charge is its own shortest-path problem. Layers hold P * (capacity + 1) costs and
// every layer keeps its parent indices, so the path is read back without a second pass.
#include "recur/plan/robot_pricing.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

namespace recur::plan {

using scenario::PlanProblem;
using scenario::PlanRobot;

StepPrices::StepPrices(const PlanProblem& problem) {
  places = static_cast<int>(problem.places.size());
  door_offset.assign(places + 1, 0);
  for (int p = 0; p < places; ++p)
    door_offset[p + 1] = door_offset[p] + static_cast<int>(problem.doors[p].size());
  door_slots = door_offset[places];
  const size_t steps = static_cast<size_t>(problem.period) + 1;
  at.assign(steps * places, 0.0);
  arrive.assign(steps * places, 0.0);
  stay.assign(steps * places, 0.0);
  move.assign(steps * std::max(door_slots, 1), 0.0);
}

void StepPrices::clear() {
  std::fill(at.begin(), at.end(), 0.0);
  std::fill(arrive.begin(), arrive.end(), 0.0);
  std::fill(stay.begin(), stay.end(), 0.0);
  std::fill(move.begin(), move.end(), 0.0);
}

void forbid_path(const PlanProblem& problem, const RobotPath& path, StepPrices& prices) {
  constexpr double kForbidden = 1e9;
  const int T = problem.period;
  const int P = prices.places;
  for (int t = 1; t < T; ++t) prices.at[static_cast<size_t>(t) * P + path.place[t]] += kForbidden;
  for (int t = 0; t < T; ++t) {
    const int a = path.place[t], b = path.place[t + 1];
    if (a == b) continue;
    const auto& db = problem.doors[b];
    const auto i = std::find(db.begin(), db.end(), a) - db.begin();
    prices.move[static_cast<size_t>(t) * prices.door_slots + prices.door_offset[b] + i] +=
        kForbidden;
  }
}

namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

std::vector<std::vector<char>> blocked_table(const PlanProblem& problem) {
  const int T = problem.period;
  std::vector<std::vector<char>> blocked(problem.places.size(), std::vector<char>(T, 0));
  for (const auto& room : problem.rooms)
    for (int t : room.blocked_steps)
      if (t >= 0 && t < T) blocked[room.place][t] = 1;
  return blocked;
}

// kExtended: the state carries the tracked cuts' bits and counters; without it the state is
// (place, charge) alone and the compiler drops the extra loops (the subgradient prices
// thousands of times a run, so the plain programme must not pay for the extension).
template <bool kExtended>
std::vector<RobotPath> price(const PlanProblem& problem, int robot, const StepPrices& prices,
                             double energy_weight, const std::vector<TrackedCut>& tracked,
                             const std::vector<TrackedCount>& counts) {
  const PlanRobot& r = problem.robots[robot];
  const int T = problem.period;
  const int P = static_cast<int>(problem.places.size());
  const int cap = r.capacity;
  const int W = cap + 1;  // charge 0..cap (0 is never kept)
  const auto blocked = blocked_table(problem);
  // Replanning starts at step t0 from the observed place and charge (its ω is then the least
  // end charge), and the places closed by robots that are down are out of reach after t0.
  const scenario::PlanStart* initial = problem.initial ? &*problem.initial : nullptr;
  const int t0 = initial ? initial->step : 0;
  const int from = initial ? initial->place[robot] : r.start;
  std::vector<char> closed(P, 0);
  if (initial)
    for (int p : initial->closed) closed[p] = 1;
  auto is_blocked = [&](int p, int t) { return blocked[p][t % T] != 0 || (t > t0 && closed[p]); };
  std::vector<RobotPath> out;
  if (is_blocked(from, t0)) return out;

  // The tracked cuts' coverage bits: being at place p at step t sets bits[t * P + p]; the
  // state is (place, charge, bits), and the bits' bonus is paid at the end.
  const int tracked_n = kExtended ? std::min<int>(static_cast<int>(tracked.size()), 4) : 0;
  const int M_bits = 1 << (3 * tracked_n);
  // The counters above the bits, in mixed radix (stride of counter i: stride[i]).
  const int counts_n = kExtended ? static_cast<int>(counts.size()) : 0;
  std::vector<int> stride(counts_n);
  int M = kExtended ? M_bits : 1;
  for (int i = 0; i < counts_n; ++i) {
    stride[i] = M;
    M *= counts[i].cap + 1;
  }
  std::vector<uint32_t> bits(tracked_n > 0 ? (static_cast<size_t>(T) + 1) * P : 0, 0);
  for (int i = 0; i < tracked_n; ++i)
    for (int j = 0; j < 3; ++j)
      for (int t : tracked[i].steps[j])
        if (t >= 1 && t <= T)
          bits[static_cast<size_t>(t) * P + tracked[i].place] |= 1u << (3 * i + j);
  std::vector<double> bonus(M, 0.0);
  for (int m = 0; m < M; ++m)
    for (int i = 0; i < tracked_n; ++i) {
      const int covered = std::popcount(static_cast<unsigned>(((m % M_bits) >> (3 * i)) & 7));
      const int half_up = (covered + 1) / 2;  // ceil(covered / 2), the cut's coefficient
      bonus[m] -= tracked[i].mu * half_up;
    }

  std::vector<int> starts;  // the start charges; with a start state, the observed one
  if (initial)
    starts.push_back(initial->charge[robot]);
  else if (r.omega)
    starts.push_back(*r.omega);
  else
    for (int c = 1; c <= cap; ++c) starts.push_back(c);

  const size_t layer = static_cast<size_t>(P) * W * M;
  std::vector<double> cur(layer), next(layer);
  std::vector<int32_t> parent((static_cast<size_t>(T) + 1) * layer, -1);
  auto index = [&](int p, int c, int m) {
    if constexpr (kExtended)
      return (static_cast<size_t>(p) * W + static_cast<size_t>(c)) * M + static_cast<size_t>(m);
    else
      return static_cast<size_t>(p) * W + static_cast<size_t>(c) + static_cast<size_t>(m);
  };
  for (int c0 : starts) {
    if (c0 < 1 || c0 > cap) continue;
    std::fill(cur.begin(), cur.end(), kUnreached);
    cur[index(from, c0, 0)] =
        energy_weight * (cap - c0) + prices.at[static_cast<size_t>(t0) * P + from];
    for (int t = t0; t < T; ++t) {
      std::fill(next.begin(), next.end(), kUnreached);
      const int t1 = t + 1;
      int32_t* par = parent.data() + static_cast<size_t>(t1) * layer;
      for (int p = 0; p < P; ++p) {
        const int deg = static_cast<int>(problem.doors[p].size());
        for (int c = 1; c <= cap; ++c) {
          for (int m = 0; m < (kExtended ? M : 1); ++m) {
            const size_t from_state = index(p, c, m);
            const double base = cur[from_state];
            if (base == kUnreached) continue;
            for (int k = -1; k < deg; ++k) {
              const int q = k < 0 ? p : problem.doors[p][k];
              if (is_blocked(q, t1)) continue;
              const int c1 =
                  problem.places[q].is_charger ? std::min(c + r.charge, cap) : c - r.discharge;
              if (c1 < 1) continue;
              double cost = base + prices.at[static_cast<size_t>(t1) * P + q];
              if (t1 < T) cost += energy_weight * (cap - c1);
              if (k < 0)
                cost += prices.stay[static_cast<size_t>(t1) * P + q];
              else
                cost += prices.arrive[static_cast<size_t>(t1) * P + q] +
                        prices.move[static_cast<size_t>(t) * prices.door_slots +
                                    prices.door_offset[p] + k];
              int m1 = m;
              if constexpr (kExtended) {
                if (tracked_n > 0) m1 |= static_cast<int>(bits[static_cast<size_t>(t1) * P + q]);
                for (int i = 0; i < counts_n; ++i) {
                  const TrackedCount& tc = counts[i];
                  const int iv = tc.interval_of[t1];
                  int d = (m / stride[i]) % (tc.cap + 1);
                  const int d0 = d;
                  if (iv < 0 || tc.interval_start[t1]) d = 0;
                  if (iv >= 0 && tc.in_set[q] && (k >= 0 || tc.interval_start[t1]) && d < tc.cap) {
                    ++d;
                    cost -= tc.rho[iv];
                  }
                  m1 += (d - d0) * stride[i];
                }
              }
              const size_t to = index(q, c1, m1);
              if (cost < next[to]) {
                next[to] = cost;
                par[to] = static_cast<int32_t>(from_state);
              }
            }
          }
        }
      }
      std::swap(cur, next);
    }
    // Home at T with at least the start charge (with a start state: its ω); the cheapest,
    // with the tracked cuts' bonus of its coverage bits.
    const int least_end = initial ? *r.omega : c0;
    size_t best = layer;
    double best_cost = kUnreached;
    for (int c = std::max(least_end, 1); c <= cap; ++c)
      for (int m = 0; m < M; ++m) {
        const size_t s = index(r.start, c, m);
        if (cur[s] == kUnreached) continue;
        const double v = cur[s] + bonus[m];
        if (best == layer || v < best_cost) best = s, best_cost = v;
      }
    if (best == layer) continue;
    RobotPath path;
    path.cost = best_cost;
    path.start_charge = initial ? *r.omega : c0;
    path.place.assign(T + 1, from);  // steps before t0 (replanning) keep the start place
    size_t s = best;
    for (int t = T; t >= t0; --t) {
      path.place[t] = static_cast<int>(s / (static_cast<size_t>(W) * M));
      if (t > t0) s = static_cast<size_t>(parent[static_cast<size_t>(t) * layer + s]);
    }
    int c = c0;
    path.energy = cap - c0;
    for (int t = t0 + 1; t < T; ++t) {
      const int q = path.place[t];
      c = problem.places[q].is_charger ? std::min(c + r.charge, cap) : c - r.discharge;
      path.energy += cap - c;
    }
    out.push_back(std::move(path));
  }
  std::sort(out.begin(), out.end(),
            [](const RobotPath& a, const RobotPath& b) { return a.cost < b.cost; });
  return out;
}

}  // namespace

std::vector<RobotPath> price_robot(const PlanProblem& problem, int robot, const StepPrices& prices,
                                   double energy_weight, const std::vector<TrackedCut>& tracked,
                                   const std::vector<TrackedCount>& counts) {
  if (tracked.empty() && counts.empty())
    return price<false>(problem, robot, prices, energy_weight, tracked, counts);
  return price<true>(problem, robot, prices, energy_weight, tracked, counts);
}

}  // namespace recur::plan
