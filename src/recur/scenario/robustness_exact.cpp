// The exact analysis: the schedule fixes every choice, so the disturbed collective is a
// Markov chain whose state includes the global step. Its layers (the states at step g) are
// computed forwards, g = 0..n*T, with each state's probability; a run that watches one
// requirement removes the mass of every path at its first violation, so the removed mass at
// step T (n*T) is the probability that it is violated within one period (n periods). The
// chain is acyclic in time, so this forward pass is the exact solution (no iteration to
// converge); the only error is floating point, which two passes bound: one with every
// operation rounded down, one rounded up (all quantities are sums of products of
// non-negative numbers, monotone in each operand). This file is built with -frounding-math
// so that the compiler keeps the rounding mode's effect.
#include <cfenv>
#include <chrono>
#include <climits>
#include <cmath>
#include <unordered_map>

#include "recur/base/error.h"
#include "recur/scenario/robustness.h"
#include "recur/scenario/robustness_model.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

namespace {

struct StateHash {
  size_t operator()(const DisturbedState& x) const {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&h](int64_t v) {
      h ^= static_cast<uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    };
    for (int64_t v : x.index) mix(v);
    for (int64_t v : x.down) mix(v);
    for (int64_t v : x.charge) mix(v);
    for (int64_t v : x.contamination) mix(v);
    for (int64_t v : x.overrun) mix(v);
    mix(x.stopped ? 1 : 0);
    mix(x.tracked_worst);
    return static_cast<size_t>(h);
  }
};

using Layer = std::unordered_map<DisturbedState, double, StateHash>;

// Calls emit(y, q) for every successor y of x at step g with its probability q > 0.
template <typename Emit>
void successors(const DisturbedModel& model, const DisturbedState& x, uint64_t g, Emit emit) {
  std::vector<size_t> prefix, taken, counts;
  for (;;) {
    taken.clear();
    counts.clear();
    double q = 1;
    size_t pos = 0;
    const Chooser choose = [&](const std::vector<double>& ps) {
      const size_t c = pos < prefix.size() ? prefix[pos] : 0;
      taken.push_back(c);
      counts.push_back(ps.size());
      q *= ps[c];
      ++pos;
      return c;
    };
    DisturbedState y = model.step(x, g, choose);
    if (q > 0) emit(std::move(y), q);
    size_t k = taken.size();
    while (k > 0 && taken[k - 1] + 1 >= counts[k - 1]) --k;
    if (k == 0) return;
    prefix.assign(taken.begin(), taken.begin() + static_cast<std::ptrdiff_t>(k - 1));
    prefix.push_back(taken[k - 1] + 1);
  }
}

// What one run watches: a requirement of a subject, every requirement (who = nullptr,
// any = true) or nothing (the fan of contamination).
struct Watch {
  const RiskSubject* who = nullptr;
  bool any = false;
  bool safety_only = false;  ///< with any: only MOVE, BC, CT, UT
  int tracked_room = -1;     ///< CT runs also follow the room's worst contamination
};

struct RunOutcome {
  double killed_first = 0, killed_all = 0;
  double worst_first = 0, worst_all = 0;  ///< expected tracked worst contamination
  /// The tracked room's expected slack plus one (a sum of non-negative terms, so that the
  /// rounding bounds hold; a violated run counts 0) and its least slack with positive mass.
  double slack1_first = 0, slack1_all = 0;
  int64_t least_first = INT64_MAX, least_all = INT64_MAX;
  uint64_t largest = 0;
};

class Propagation {
 public:
  Propagation(const DisturbedModel& model, const RobustnessOptions& o,
              std::chrono::steady_clock::time_point t0)
      : model_(model), o_(o), t0_(t0) {}

  RunOutcome run(const Watch& w) const {
    const uint32_t T = model_.period();
    const uint64_t horizon = static_cast<uint64_t>(T) * o_.periods;
    const int64_t thr = w.tracked_room >= 0
                            ? model_.scenario().rooms[static_cast<size_t>(w.tracked_room)].threshold
                            : 0;
    RunOutcome out;
    auto hit = [&](const DisturbedState& x, const DisturbedState& y, uint64_t g) {
      if (w.any) return model_.any_violated(x, y, g, w.safety_only);
      return w.who != nullptr && model_.violated(*w.who, x, y, g);
    };
    double killed = 0;
    Layer layer;
    DisturbedState x0 = model_.initial();
    if (w.tracked_room >= 0)
      x0.tracked_worst = x0.contamination[static_cast<size_t>(w.tracked_room)];
    if (hit(x0, x0, 0))
      killed = 1;
    else
      layer.emplace(x0, 1.0);
    auto expected_worst = [&](const Layer& l) {
      double e = killed * static_cast<double>(thr);
      for (const auto& [x, p] : l) e += p * static_cast<double>(x.tracked_worst);
      return e;
    };
    const int64_t rate =
        w.tracked_room >= 0 ? model_.scenario().rooms[static_cast<size_t>(w.tracked_room)].rate : 1;
    auto slack = [&](const Layer& l, double& slack1, int64_t& least) {
      slack1 = 0;
      least = killed > 0 ? -1 : INT64_MAX;
      for (const auto& [x, p] : l) {
        const int64_t k = room_slack(thr, rate, x.tracked_worst,
                                     static_cast<int64_t>(model_.scenario().period()));
        slack1 += p * static_cast<double>(k + 1);
        least = std::min(least, k);
      }
    };
    for (uint64_t g = 0; g < horizon; ++g) {
      Layer next;
      next.reserve(layer.size() * 2);
      // Named references rather than a structured binding: clang before 16 cannot capture one.
      for (const auto& entry : layer) {
        const DisturbedState& x = entry.first;
        const double p = entry.second;
        successors(model_, x, g, [&](DisturbedState y, double q) {
          const double pq = p * q;
          if (w.tracked_room >= 0)
            y.tracked_worst =
                std::max(y.tracked_worst, y.contamination[static_cast<size_t>(w.tracked_room)]);
          if (hit(x, y, g + 1))
            killed += pq;
          else
            next[std::move(y)] += pq;
        });
      }
      out.largest = std::max<uint64_t>(out.largest, next.size());
      if (next.size() > o_.max_states)
        throw Error::limit("the disturbed chain has more than " + std::to_string(o_.max_states) +
                           " states at step " + std::to_string(g + 1) +
                           " (--max-states; --method monte-carlo has no such limit)");
      if (o_.time_limit_s > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count() >
              o_.time_limit_s)
        throw Error::limit("the exact analysis did not finish within " +
                           std::to_string(o_.time_limit_s) + " s");
      layer = std::move(next);
      if (g + 1 == T) {
        out.killed_first = killed;
        out.worst_first = expected_worst(layer);
        slack(layer, out.slack1_first, out.least_first);
      }
    }
    out.killed_all = killed;
    out.worst_all = expected_worst(layer);
    slack(layer, out.slack1_all, out.least_all);
    return out;
  }

  // The distribution of each room's contamination at steps 0..T of period 1.
  std::vector<std::vector<std::vector<double>>> marginals(uint64_t& largest) const {
    const Scenario& s = model_.scenario();
    const uint32_t T = model_.period();
    std::vector<std::vector<std::vector<double>>> h(T + 1);
    Layer layer;
    layer.emplace(model_.initial(), 1.0);
    auto record = [&](uint32_t t) {
      h[t].resize(s.rooms.size());
      for (size_t i = 0; i < s.rooms.size(); ++i)
        h[t][i].assign(static_cast<size_t>(s.rooms[i].threshold) + 1, 0.0);
      for (const auto& [x, p] : layer)
        for (size_t i = 0; i < s.rooms.size(); ++i)
          h[t][i][static_cast<size_t>(x.contamination[i])] += p;
    };
    record(0);
    for (uint32_t g = 0; g < T; ++g) {
      Layer next;
      for (const auto& entry : layer) {
        const double p = entry.second;
        successors(model_, entry.first, g,
                   [&](DisturbedState y, double q) { next[std::move(y)] += p * q; });
      }
      largest = std::max<uint64_t>(largest, next.size());
      if (next.size() > o_.max_states)
        throw Error::limit("the disturbed chain has more than " + std::to_string(o_.max_states) +
                           " states at step " + std::to_string(g + 1));
      layer = std::move(next);
      record(g + 1);
    }
    return h;
  }

 private:
  const DisturbedModel& model_;
  const RobustnessOptions& o_;
  std::chrono::steady_clock::time_point t0_;
};

// Runs f once rounding down and once rounding up (restoring the mode after either).
template <typename F>
std::pair<RunOutcome, RunOutcome> bounded(F f) {
  const int saved = std::fegetround();
  struct Restore {
    int mode;
    ~Restore() { std::fesetround(mode); }
  } restore{saved};
  std::fesetround(FE_DOWNWARD);
  RunOutcome lo = f();
  std::fesetround(FE_UPWARD);
  RunOutcome hi = f();
  return {lo, hi};
}

Estimate between(double lo, double hi, double cap, double floor = 0) {
  lo = std::max(floor, std::min(lo, cap));
  hi = std::max(lo, std::min(hi, cap));
  return {lo + (hi - lo) / 2, lo, hi};
}

// The expected slack from its bounds plus one: subtracting 1 rounds (to nearest), so each
// bound is widened by one ulp to stay a bound.
Estimate slack_between(double lo1, double hi1, double cap) {
  return between(std::nextafter(lo1 - 1, -HUGE_VAL), std::nextafter(hi1 - 1, HUGE_VAL), cap, -1);
}

// The q-quantile of a distribution over 0..n-1 (the least v with P(X <= v) >= q).
double quantile(const std::vector<double>& d, double q) {
  double c = 0;
  for (size_t v = 0; v < d.size(); ++v) {
    c += d[v];
    if (c >= q - 1e-12) return static_cast<double>(v);
  }
  return static_cast<double>(d.size() - 1);
}

}  // namespace

RobustnessResult analyse_exact(const Scenario& s, const Schedule& schedule,
                               const RobustnessOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RobustnessResult out;
  out.method = "exact";
  out.periods = o.periods;
  out.disturbed = !s.disturbances.none();
  nominal_slack(s, schedule, out);
  const Omega omega = resolve_omega(s, schedule);
  DisturbedModel model(s, schedule, omega);
  Propagation prop(model, o, t0);
  for (const RiskSubject& who : model.subjects()) {
    Watch w;
    w.who = &who;
    if (who.id == "CT") w.tracked_room = static_cast<int>(who.index);
    auto [lo, hi] = bounded([&] { return prop.run(w); });
    out.largest_layer = std::max({out.largest_layer, lo.largest, hi.largest});
    out.requirements.push_back({who.id, who.subject, between(lo.killed_first, hi.killed_first, 1),
                                between(lo.killed_all, hi.killed_all, 1)});
    if (who.id == "CT") {
      RoomRisk& room = out.rooms[who.index];
      const double thr = static_cast<double>(room.threshold);
      room.expected_worst_first = between(lo.worst_first, hi.worst_first, thr);
      room.expected_worst_all = between(lo.worst_all, hi.worst_all, thr);
      const double cap =
          static_cast<double>(room_slack(room.threshold, s.rooms[who.index].rate, 0,
                                                  static_cast<int64_t>(s.period())));
      room.expected_slack_first = slack_between(lo.slack1_first, hi.slack1_first, cap);
      room.expected_slack_all = slack_between(lo.slack1_all, hi.slack1_all, cap);
      // The pass rounding up keeps every state of positive probability (none underflows).
      room.least_slack_first = hi.least_first;
      room.least_slack_all = hi.least_all;
    }
  }
  for (const bool safety : {true, false}) {
    Watch any;
    any.any = true;
    any.safety_only = safety;
    auto [lo, hi] = bounded([&] { return prop.run(any); });
    out.requirements.push_back({safety ? "safety" : "any", "all",
                                between(lo.killed_first, hi.killed_first, 1),
                                between(lo.killed_all, hi.killed_all, 1)});
  }
  const auto h = prop.marginals(out.largest_layer);
  for (size_t i = 0; i < s.rooms.size(); ++i) {
    auto& fan = out.rooms[i].fan;
    for (const auto& step : h) {
      const auto& d = step[i];
      double mean = 0;
      for (size_t v = 0; v < d.size(); ++v) mean += static_cast<double>(v) * d[v];
      fan.push_back({quantile(d, 0.05), quantile(d, 0.25), quantile(d, 0.5), quantile(d, 0.75),
                     quantile(d, 0.95), mean});
    }
  }
  return out;
}

}  // namespace recur::scenario
