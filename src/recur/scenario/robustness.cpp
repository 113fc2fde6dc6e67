// The Monte Carlo analysis, the choice between it and the exact one, and the nominal slack.
// Monte Carlo runs are independent, each with its own random stream derived from (seed,
// run number), and every statistic is a sum of integers over runs, so the result does not
// depend on how the runs are shared among threads.
#include "recur/scenario/robustness.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "recur/base/error.h"
#include "recur/scenario/robustness_model.h"
#include "recur/scenario/simulate.h"

namespace recur::scenario {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): one 64-bit state, good enough for these simulations
// and cheap to start per run.
struct SplitMix {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

struct Tally {
  std::vector<uint64_t> hits_first, hits_all;           // by subject, then "any"
  std::vector<int64_t> worst_first, worst_all;          // sums by room
  std::vector<double> worst_first_sq, worst_all_sq;     // sums of squares (for intervals)
  std::vector<std::vector<std::vector<uint64_t>>> fan;  // [step][room][value]
};

Tally simulate_runs(const DisturbedModel& model, const RobustnessOptions& o, uint64_t from,
                    uint64_t to) {
  const Scenario& s = model.scenario();
  const auto& subjects = model.subjects();
  const uint32_t T = model.period();
  const uint64_t horizon = static_cast<uint64_t>(T) * o.periods;
  const size_t m = s.rooms.size(), n = subjects.size();
  Tally t;
  t.hits_first.assign(n + 2, 0);
  t.hits_all.assign(n + 2, 0);
  t.worst_first.assign(m, 0);
  t.worst_all.assign(m, 0);
  t.worst_first_sq.assign(m, 0);
  t.worst_all_sq.assign(m, 0);
  t.fan.assign(T + 1, {});
  for (auto& step : t.fan) {
    step.resize(m);
    for (size_t i = 0; i < m; ++i) step[i].assign(static_cast<size_t>(s.rooms[i].threshold) + 1, 0);
  }
  std::vector<bool> hit(n + 2);  // by subject, then safety, then any
  std::vector<int64_t> worst(m);
  for (uint64_t run = from; run < to; ++run) {
    // Each run starts at a hashed position: runs whose starts were a step apart would see
    // the same stream shifted by one, and their results would be correlated.
    SplitMix rng{SplitMix{SplitMix{o.seed}.next() ^ run}.next()};
    const Chooser choose = [&rng](const std::vector<double>& ps) {
      const double u = rng.uniform();
      double c = 0;
      for (size_t i = 0; i + 1 < ps.size(); ++i) {
        c += ps[i];
        if (u < c) return i;
      }
      return ps.size() - 1;
    };
    std::fill(hit.begin(), hit.end(), false);
    DisturbedState x = model.initial();
    auto check = [&](const DisturbedState& a, const DisturbedState& b, uint64_t g) {
      bool any = false, safety = false;
      for (size_t j = 0; j < n; ++j)
        if (model.violated(subjects[j], a, b, g)) {
          hit[j] = true;
          any = true;
          safety = safety || subjects[j].safety();
        }
      if (safety) hit[n] = true;
      if (any) hit[n + 1] = true;
    };
    auto count = [&](std::vector<uint64_t>& into) {
      for (size_t j = 0; j < n + 2; ++j)
        if (hit[j]) ++into[j];
    };
    check(x, x, 0);
    for (size_t i = 0; i < m; ++i) {
      worst[i] = x.contamination[i];
      ++t.fan[0][i][static_cast<size_t>(x.contamination[i])];
    }
    for (uint64_t g = 0; g < horizon; ++g) {
      DisturbedState y = model.step(x, g, choose);
      check(x, y, g + 1);
      for (size_t i = 0; i < m; ++i) {
        worst[i] = std::max(worst[i], y.contamination[i]);
        if (g + 1 <= T) ++t.fan[g + 1][i][static_cast<size_t>(y.contamination[i])];
      }
      x = std::move(y);
      if (g + 1 == T) {
        count(t.hits_first);
        for (size_t i = 0; i < m; ++i) {
          t.worst_first[i] += worst[i];
          t.worst_first_sq[i] += static_cast<double>(worst[i]) * static_cast<double>(worst[i]);
        }
      }
    }
    count(t.hits_all);
    for (size_t i = 0; i < m; ++i) {
      t.worst_all[i] += worst[i];
      t.worst_all_sq[i] += static_cast<double>(worst[i]) * static_cast<double>(worst[i]);
    }
  }
  return t;
}

void add(Tally& a, const Tally& b) {
  for (size_t j = 0; j < a.hits_first.size(); ++j) {
    a.hits_first[j] += b.hits_first[j];
    a.hits_all[j] += b.hits_all[j];
  }
  for (size_t i = 0; i < a.worst_first.size(); ++i) {
    a.worst_first[i] += b.worst_first[i];
    a.worst_all[i] += b.worst_all[i];
    a.worst_first_sq[i] += b.worst_first_sq[i];
    a.worst_all_sq[i] += b.worst_all_sq[i];
  }
  for (size_t t = 0; t < a.fan.size(); ++t)
    for (size_t i = 0; i < a.fan[t].size(); ++i)
      for (size_t v = 0; v < a.fan[t][i].size(); ++v) a.fan[t][i][v] += b.fan[t][i][v];
}

// The mean of n values with this sum and sum of squares, and its normal 99 % interval.
Estimate mean_interval(int64_t sum, double sum_sq, uint64_t n, double cap) {
  const double nn = static_cast<double>(n);
  const double mean = static_cast<double>(sum) / nn;
  const double var = n > 1 ? std::max(0.0, (sum_sq - nn * mean * mean) / (nn - 1)) : 0;
  const double half = 2.5758293035489004 * std::sqrt(var / nn);
  return {mean, std::max(0.0, mean - half), std::min(cap, mean + half)};
}

double quantile(const std::vector<uint64_t>& counts, uint64_t n, double q) {
  uint64_t c = 0;
  for (size_t v = 0; v < counts.size(); ++v) {
    c += counts[v];
    if (static_cast<double>(c) >= q * static_cast<double>(n)) return static_cast<double>(v);
  }
  return static_cast<double>(counts.size() - 1);
}

void check_schedule(const Scenario& s, const Schedule& schedule, uint32_t periods) {
  const SimulationResult nominal = simulate(s, schedule);
  if (!nominal.legal) {
    for (const auto& q : nominal.requirements)
      if (q.id == "MOVE" && !q.holds)
        throw Error::input("error: the schedule's moves are not legal (" + q.detail +
                           "); recur robustness needs a schedule recur verify accepts as moves");
  }
  if (periods > 1)
    for (size_t r = 0; r < s.robots.size(); ++r)
      if (schedule.place.back()[r] != schedule.place.front()[r])
        throw Error::input("error: robot " + s.robots[r].name +
                           " does not end where it starts, so the schedule does not repeat: "
                           "--periods must be 1");
}

}  // namespace

Estimate wilson(uint64_t hits, uint64_t n, double z) {
  if (n == 0) return {0, 0, 1};
  const double nn = static_cast<double>(n), p = static_cast<double>(hits) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  double lo = std::max(0.0, centre - half), hi = std::min(1.0, centre + half);
  if (hits == 0) lo = 0;
  if (hits == n) hi = 1;
  return {p, lo, hi};
}

void nominal_slack(const Scenario& s, const Schedule& schedule, RobustnessResult& out) {
  const SimulationResult nominal = simulate(s, schedule);
  const Trace& tr = nominal.trace;
  out.rooms.clear();
  out.robots.clear();
  for (size_t i = 0; i < s.rooms.size(); ++i) {
    RoomRisk r;
    r.name = s.rooms[i].name;
    r.threshold = s.rooms[i].threshold;
    for (const auto& row : tr.contamination) r.nominal_worst = std::max(r.nominal_worst, row[i]);
    r.slack_steps =
        r.nominal_worst >= r.threshold ? -1
        // A rate-0 room (a corridor, a transit place) never gets dirtier: a whole period.
        : s.rooms[i].rate == 0 ? static_cast<int64_t>(s.period())
                               : (r.threshold - 1 - r.nominal_worst) / s.rooms[i].rate;
    out.rooms.push_back(r);
  }
  for (size_t k = 0; k < s.robots.size(); ++k) {
    RobotRisk r;
    r.name = s.robots[k].name;
    r.capacity = s.robots[k].capacity;
    r.nominal_least_charge = r.capacity;
    for (const auto& row : tr.charge)
      r.nominal_least_charge = std::min(r.nominal_least_charge, row[k]);
    r.slack_steps =
        r.nominal_least_charge <= 0 ? -1 : (r.nominal_least_charge - 1) / s.robots[k].discharge;
    out.robots.push_back(r);
  }
}

RobustnessResult analyse_monte_carlo(const Scenario& s, const Schedule& schedule,
                                     const RobustnessOptions& o) {
  if (o.samples == 0) throw Error::usage("error: --samples must be at least 1");
  RobustnessResult out;
  out.method = "monte-carlo";
  out.periods = o.periods;
  out.samples = o.samples;
  out.seed = o.seed;
  out.disturbed = !s.disturbances.none();
  nominal_slack(s, schedule, out);
  const DisturbedModel model(s, schedule, resolve_omega(s, schedule));
  const uint64_t threads = static_cast<uint64_t>(std::max(1, o.threads));
  std::vector<Tally> parts(threads);
  std::vector<std::thread> pool;
  for (uint64_t i = 0; i < threads; ++i) {
    const uint64_t from = o.samples * i / threads, to = o.samples * (i + 1) / threads;
    pool.emplace_back([&, i, from, to] { parts[i] = simulate_runs(model, o, from, to); });
  }
  for (auto& th : pool) th.join();
  Tally t = std::move(parts[0]);
  for (uint64_t i = 1; i < threads; ++i) add(t, parts[i]);
  const auto& subjects = model.subjects();
  const size_t n = subjects.size();
  for (size_t j = 0; j < n + 2; ++j) {
    const std::string id = j < n ? subjects[j].id : j == n ? "safety" : "any";
    out.requirements.push_back({id, j < n ? subjects[j].subject : "all",
                                wilson(t.hits_first[j], o.samples),
                                wilson(t.hits_all[j], o.samples)});
  }
  for (size_t i = 0; i < s.rooms.size(); ++i) {
    RoomRisk& r = out.rooms[i];
    const double thr = static_cast<double>(r.threshold);
    r.expected_worst_first = mean_interval(t.worst_first[i], t.worst_first_sq[i], o.samples, thr);
    r.expected_worst_all = mean_interval(t.worst_all[i], t.worst_all_sq[i], o.samples, thr);
    for (const auto& step : t.fan) {
      const auto& c = step[i];
      double mean = 0;
      for (size_t v = 0; v < c.size(); ++v)
        mean += static_cast<double>(v) * static_cast<double>(c[v]);
      mean /= static_cast<double>(o.samples);
      r.fan.push_back({quantile(c, o.samples, 0.05), quantile(c, o.samples, 0.25),
                       quantile(c, o.samples, 0.5), quantile(c, o.samples, 0.75),
                       quantile(c, o.samples, 0.95), mean});
    }
  }
  return out;
}

RobustnessResult analyse_robustness(const Scenario& s, const Schedule& schedule,
                                    const RobustnessOptions& o) {
  if (o.periods < 1) throw Error::usage("error: --periods must be at least 1");
  check_schedule(s, schedule, o.periods);
  if (o.method == "exact") return analyse_exact(s, schedule, o);
  if (o.method == "monte-carlo") return analyse_monte_carlo(s, schedule, o);
  if (o.method != "auto")
    throw Error::usage("error: unknown --method \"" + o.method + "\" (exact, monte-carlo or auto)");
  try {
    RobustnessResult r = analyse_exact(s, schedule, o);
    r.why =
        "auto: the chain fits (at most " + std::to_string(r.largest_layer) + " states per step)";
    return r;
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::Limit) throw;
    RobustnessResult r = analyse_monte_carlo(s, schedule, o);
    r.why = std::string("auto: ") + e.what();
    return r;
  }
}

}  // namespace recur::scenario
