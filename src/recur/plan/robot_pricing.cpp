// Forward dynamic programming over one robot's (step, place, charge) graph, once per start
// charge: the end condition (charge at T >= start charge) couples the two ends, so each
// start charge is its own shortest-path problem. Layers hold P * (capacity + 1) costs and
// every layer keeps its parent indices, so the path is read back without a second pass.
#include "recur/plan/robot_pricing.h"

#include <algorithm>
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

}  // namespace

std::vector<RobotPath> price_robot(const PlanProblem& problem, int robot, const StepPrices& prices,
                                   double energy_weight) {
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

  std::vector<int> starts;  // the start charges; with a start state, the observed one
  if (initial)
    starts.push_back(initial->charge[robot]);
  else if (r.omega)
    starts.push_back(*r.omega);
  else
    for (int c = 1; c <= cap; ++c) starts.push_back(c);

  const size_t layer = static_cast<size_t>(P) * W;
  std::vector<double> cur(layer), next(layer);
  std::vector<int32_t> parent((static_cast<size_t>(T) + 1) * layer, -1);
  for (int c0 : starts) {
    if (c0 < 1 || c0 > cap) continue;
    std::fill(cur.begin(), cur.end(), kUnreached);
    cur[static_cast<size_t>(from) * W + c0] =
        energy_weight * (cap - c0) + prices.at[static_cast<size_t>(t0) * P + from];
    for (int t = t0; t < T; ++t) {
      std::fill(next.begin(), next.end(), kUnreached);
      const int t1 = t + 1;
      int32_t* par = parent.data() + static_cast<size_t>(t1) * layer;
      for (int p = 0; p < P; ++p) {
        const int deg = static_cast<int>(problem.doors[p].size());
        for (int c = 1; c <= cap; ++c) {
          const double base = cur[static_cast<size_t>(p) * W + c];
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
              cost +=
                  prices.arrive[static_cast<size_t>(t1) * P + q] +
                  prices
                      .move[static_cast<size_t>(t) * prices.door_slots + prices.door_offset[p] + k];
            const size_t to = static_cast<size_t>(q) * W + c1;
            if (cost < next[to]) {
              next[to] = cost;
              par[to] = static_cast<int32_t>(static_cast<size_t>(p) * W + c);
            }
          }
        }
      }
      std::swap(cur, next);
    }
    // Home at T with at least the start charge (with a start state: its ω); the cheapest.
    const int least_end = initial ? *r.omega : c0;
    size_t best = layer;
    for (int c = std::max(least_end, 1); c <= cap; ++c) {
      const size_t s = static_cast<size_t>(r.start) * W + c;
      if (cur[s] != kUnreached && (best == layer || cur[s] < cur[best])) best = s;
    }
    if (best == layer) continue;
    RobotPath path;
    path.cost = cur[best];
    path.start_charge = initial ? *r.omega : c0;
    path.place.assign(T + 1, from);  // steps before t0 (replanning) keep the start place
    size_t s = best;
    for (int t = T; t >= t0; --t) {
      path.place[t] = static_cast<int>(s / W);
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

}  // namespace recur::plan
