// Exact optimal recurrent schedules by layered dynamic programming with dominance.
//
// Every quantity of the integer model (scenario-format.md) evolves deterministically, so
// a schedule is a path in the graph of states (step t, robot places, robot charges, room
// contamination), and its energy is a sum of per-step deficits. The search builds the
// layers t = 0..T of that graph forward, from the worst state of ω, keeping only states
// that (a) satisfy BC, CT and UT, (b) are not dominated: a state with the same step and
// places, no less charge, no more contamination, no tighter ω obligations and no more
// energy so far has a completion at least as good for every completion of the other,
// because the dynamics are monotone in charge and contamination, and (c) pass the
// admissible bound of exact_tables.cpp (robots alone, plus the rooms that still need a
// visit), which also proves dead ends. Auto ω is part of the state: a robot's start
// charge is a choice recorded in the state and the end condition is "charge at T >= start
// charge", and an auto room's ω is the contamination it has at T, with the room's first
// visit recording how much contamination the period's start could have had (the schedule
// is a cycle rather than a path from a fixed state).
//
// Passes: a beam pass (the same layers, truncated to the best states by bound) finds an
// incumbent quickly; without one, a pass whose dominance ignores energy decides
// feasibility; the exact pass then keeps only states whose bound is below the incumbent.
// When the exact pass completes, the incumbent (or a better schedule found) is optimal,
// and no schedule at all proves infeasibility. When a budget stops it, the least bound
// over the current layer is a lower bound on the optimum. Layers are expanded by all
// threads; the dominance filter is partitioned by the hash of the robots' places.
// The result does not depend on the threads: each layer is put in one total order of its
// states (CandidateOrder), a state reached several ways keeps the parent of least energy
// and then of least index, and the beam's cut and the goal break ties by that order, so the
// same problem gives the same schedule with any number of threads and any timing (short of a
// time budget that stops the search).
// Interchangeable robots are handled by sorting robots of one class in each state. The
// reconstructed schedule is re-simulated by check_schedule before it is returned.
#include "recur/scenario/exact/exact_search.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <numeric>
#include <set>
#include <string>
#include <thread>

#include "recur/base/error.h"
#include "recur/base/timer.h"
#include "recur/scenario/exact/exact_tables.h"

namespace recur::scenario {

const char* to_string(ExactStatus status) {
  switch (status) {
    case ExactStatus::Optimal:
      return "optimal";
    case ExactStatus::Infeasible:
      return "infeasible";
    case ExactStatus::Feasible:
      return "feasible";
    case ExactStatus::Unknown:
      return "unknown";
  }
  return "unknown";
}

namespace {

using namespace exact_detail;

/// One layer of the search: states as fixed-size byte strings, energy so far, bound, parent.
struct Layer {
  std::vector<uint8_t> bytes;
  std::vector<int32_t> g, f;
  std::vector<uint32_t> parent;
  size_t size() const { return g.size(); }
};

/// Candidates produced by one thread for one partition, with a local duplicate filter.
struct Bucket {
  std::vector<uint8_t> bytes;
  std::vector<int32_t> g, f;
  std::vector<uint32_t> parent;
  std::vector<uint32_t> table;  // open addressing: candidate index + 1, 0 = empty
  size_t used = 0;
  void clear() {
    bytes.clear(), g.clear(), f.clear(), parent.clear();
    std::fill(table.begin(), table.end(), 0u);
    used = 0;
  }
};

uint64_t hash_bytes(const uint8_t* s, int n) {
  uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(n);
  for (int i = 0; i < n; ++i) {
    h ^= s[i];
    h *= 0x100000001B3ull;
  }
  return h ^ (h >> 29);
}

enum class PassKind { Beam, Feasibility, Exact };

/// A candidate of the next layer as the dominance filter sees it: its places as a key, its
/// state (in a thread's bucket), energy so far, bound and parent.
struct Candidate {
  uint64_t key;  // the robots' places, one byte each (at most 8 robots)
  uint32_t sum;  // of the state's bytes after the places
  int32_t g;
  const uint8_t* state;
  int32_t f;
  uint32_t parent;
};

/// The total order of a layer's candidates, which fixes the layer's order whatever the
/// threads: by places, energy (unless `blind`: the pass ignores energy), sum and the state's
/// bytes; then one state reached several ways comes first with its least energy and, among
/// those, least parent. Dominance keeps the first of equal states, so that one stays.
struct CandidateOrder {
  int stride;
  bool blind;
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.key != b.key) return a.key < b.key;
    if (!blind && a.g != b.g) return a.g < b.g;
    if (a.sum != b.sum) return a.sum < b.sum;
    if (const int c = std::memcmp(a.state, b.state, static_cast<size_t>(stride)); c != 0)
      return c < 0;
    if (a.g != b.g) return a.g < b.g;
    return a.parent < b.parent;
  }
};

class Search {
 public:
  Search(const Prepared& pre, const ExactOptions& opt, const Timer& timer,
         const std::optional<PlanStart>& start)
      : pre_(pre), opt_(opt), timer_(timer), start_(start) {
    k_ = pre.k;
    m_ = pre.m;
    auto_robot_.assign(k_, -1);
    for (int r = 0; r < k_; ++r)
      if (pre.robot_omega[r] < 0) auto_robot_[r] = ka_++;
    auto_room_.assign(m_, -1);
    for (int j = 0; j < m_; ++j)
      if (pre.room_omega[j] < 0) auto_room_[j] = ma_++;
    off_def_ = k_;
    off_c0_ = 2 * k_;
    off_cont_ = off_c0_ + ka_;
    off_code_ = off_cont_ + m_;
    S_ = off_code_ + ma_;
    // robot classes
    class_of_.resize(k_);
    for (int r = 0; r < k_; ++r) {
      class_of_[r] = r;
      if (!opt.interchangeable) continue;
      for (int q = 0; q < r; ++q)
        if (pre.cap[q] == pre.cap[r] && pre.chg[q] == pre.chg[r] && pre.dis[q] == pre.dis[r] &&
            pre.robot_omega[q] == pre.robot_omega[r]) {
          class_of_[r] = class_of_[q];
          break;
        }
    }
    owner_of_place_.assign(256, -1);
    for (int r = 0; r < k_; ++r) owner_of_place_[pre.home[r]] = r;
    for (int r = 0; r < k_; ++r) {
      std::vector<int> homes;
      for (int q = 0; q < k_; ++q)
        if (class_of_[q] == class_of_[r]) homes.push_back(pre.home[q]);
      tables_.emplace_back(pre, r, homes, true);
    }
    threads_ = opt.threads > 0 ? opt.threads
                               : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  }

  int stride() const { return S_; }
  int threads() const { return threads_; }
  ExactStats& stats() { return stats_; }

  /// Runs one pass; returns true when it completed (no budget hit). Goals land in layers_.
  bool run(PassKind kind, int64_t upper_bound);
  /// Best goal of the last pass: index in the last layer, or -1.
  int64_t best_goal() const { return best_goal_; }
  int64_t best_goal_energy() const { return best_goal_energy_; }
  int64_t stopped_bound() const { return stopped_bound_; }
  ExactSchedule reconstruct(const PlanProblem& problem, int64_t goal) const;

 private:
  int robot_charge(const uint8_t* s, int slot) const { return pre_.cap[slot] - s[off_def_ + slot]; }
  // The ω of robot r's home: its start charge, chosen by the search when auto. Stored by
  // robot (by home), never permuted: a robot ending at a home must bring back that home's ω.
  int home_w(const uint8_t* s, int r) const {
    return auto_robot_[r] >= 0 ? s[off_c0_ + auto_robot_[r]] : pre_.robot_omega[r];
  }
  // The least charge the robot in `slot` must have at T: its own home's ω, or with
  // interchangeable robots the least ω of its class's homes (the goal test is exact).
  int robot_w(const uint8_t* s, int slot) const {
    if (!opt_.interchangeable) return home_w(s, slot);
    int w = home_w(s, slot);
    for (int r = 0; r < k_; ++r)
      if (class_of_[r] == class_of_[slot]) w = std::min(w, home_w(s, r));
    return w;
  }
  // At T: every robot stands on a home of its class with at least that home's ω.
  bool goal_ok(const uint8_t* s) const {
    if (!opt_.interchangeable) return true;  // the tables require the robot's own home
    for (int slot = 0; slot < k_; ++slot) {
      const int o = owner_of_place_[s[slot]];
      if (o < 0 || class_of_[o] != class_of_[slot] || robot_charge(s, slot) < home_w(s, o))
        return false;
    }
    return true;
  }
  int32_t bound(const uint8_t* s, int t) const;
  bool room_window(const uint8_t* s, int j, int t, int& d1, int& l2) const;
  void canonicalize(uint8_t* s, uint8_t* perm) const;
  template <class F>
  void successors(const uint8_t* s, int t, F&& emit) const;
  bool initial_layer(Layer& layer) const;
  void start_layer(Layer& layer) const;
  bool expand(const Layer& cur, int t, Layer& next, PassKind kind, int64_t upper_bound);
  void filter_partition(int d, PassKind kind, std::vector<Candidate>& kept);
  bool over_budget() const {
    return (opt_.time_limit_s > 0 && timer_.seconds() > opt_.time_limit_s) ||
           (opt_.max_states > 0 && stats_.states_kept > opt_.max_states);
  }

  const Prepared& pre_;
  const ExactOptions& opt_;
  const Timer& timer_;
  const std::optional<PlanStart>& start_;
  int k_ = 0, m_ = 0, ka_ = 0, ma_ = 0;
  int off_def_ = 0, off_c0_ = 0, off_cont_ = 0, off_code_ = 0, S_ = 0;
  std::vector<int> auto_robot_, auto_room_, class_of_;
  std::vector<int> owner_of_place_;  // the robot whose home a place is, or -1
  std::vector<RobotTables> tables_;
  int threads_ = 1;
  ExactStats stats_;
  std::vector<Layer> layers_;
  std::vector<std::vector<Bucket>> buckets_;  // [thread][partition]
  std::atomic<bool> stop_{false};
  int64_t best_goal_ = -1, best_goal_energy_ = -1, stopped_bound_ = 0;
};

// A room's obligations at step t: it must be visited at some step in (t, d1] (d1 = 0:
// no such obligation) and its last visit must be at a step >= l2 (l2 = 0: none). Returns
// false when the room can no longer satisfy CT or ωC.
bool Search::room_window(const uint8_t* s, int j, int t, int& d1, int& l2) const {
  const int rate = pre_.rate[j], thr = pre_.thr[j], T = pre_.T;
  d1 = 0;
  l2 = 0;
  if (rate == 0) {
    // Contamination never grows; only a start state can put it above ω, and then one visit
    // by T is needed (a rate-0 room always has a fixed ω, prepare() makes auto 0).
    if (pre_.room_end_free || s[off_cont_ + j] <= pre_.room_omega[j]) return true;
    d1 = T;
    return t < T;
  }
  const int a = auto_room_[j];
  if (a >= 0 && s[off_code_ + a] == thr) {  // auto room not visited yet
    const int rem = thr - 1 - rate * t;
    if (rem < 0) return false;
    d1 = std::min(T, 1 + (thr - 1) / rate);
    l2 = std::max(t + 1, T - rem / rate);
    return d1 > t;
  }
  const int c = s[off_cont_ + j];
  const int e = pre_.room_end_free ? 1 << 20
                : a >= 0           ? thr - 1 - s[off_code_ + a]
                                   : pre_.room_omega[j];
  const int n_ct = (thr - c + rate - 1) / rate;
  if (t + n_ct <= T) d1 = t + n_ct;
  if (c + rate * (T - t) > e) {
    if (d1 == 0) d1 = T;
    l2 = std::max(t + 1, T - e / rate);
  }
  return d1 == 0 || d1 > t;
}

int32_t Search::bound(const uint8_t* s, int t) const {
  int64_t base = 0;
  int32_t hs[8];
  for (int r = 0; r < k_; ++r) {
    const int32_t h = tables_[r].h(robot_w(s, r), t, s[r], robot_charge(s, r));
    if (h >= kInf) return kInf;
    hs[r] = h;
    base += h;
  }
  int32_t excl[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int32_t shared = 0;
  for (int j = 0; j < m_; ++j) {
    int d1, l2;
    if (!room_window(s, j, t, d1, l2)) return kInf;
    if (d1 == 0 && l2 == 0) continue;
    int count = 0, who = -1;
    bool late_ok = l2 == 0;
    int32_t least = kInf;
    for (int r = 0; r < k_; ++r) {
      const int w = robot_w(s, r), c = robot_charge(s, r);
      if (l2 > 0 && tables_[r].latest(w, t, s[r], c, j) >= l2) late_ok = true;
      if (d1 > 0 && tables_[r].earliest(w, t, s[r], c, j) <= d1) {
        ++count;
        who = r;
        if (opt_.visit_bound)
          least = std::min(least, tables_[r].with_visit(w, t, s[r], c, j) - hs[r]);
      }
    }
    if (!late_ok || (d1 > 0 && count == 0)) return kInf;
    if (d1 == 0 || !opt_.visit_bound) continue;
    if (count == 1) excl[who] = std::max(excl[who], least);
    shared = std::max(shared, least);
  }
  int64_t sum_excl = 0;
  for (int r = 0; r < k_; ++r) sum_excl += excl[r];
  const int64_t total = base + std::max<int64_t>(sum_excl, shared);
  return total >= kInf ? kInf : static_cast<int32_t>(total);
}

// Sorts the robots of each class by (place, deficit); perm[new] = old slot. The homes' ω
// (start charges) are stored by home and stay where they are.
void Search::canonicalize(uint8_t* s, uint8_t* perm) const {
  for (int r = 0; r < k_; ++r) perm[r] = static_cast<uint8_t>(r);
  if (!opt_.interchangeable) return;
  auto key = [&](int slot) { return (s[slot] << 8) | s[off_def_ + slot]; };
  for (int r = 1; r < k_; ++r)
    for (int q = r; q > 0; --q) {
      const int a = q - 1, b = q;
      if (class_of_[a] != class_of_[b] || key(a) <= key(b)) continue;
      std::swap(s[a], s[b]);
      std::swap(s[off_def_ + a], s[off_def_ + b]);
      std::swap(perm[a], perm[b]);
    }
}

// Calls emit(child, g_add, new_places_by_slot, perm) for every joint move from state s at
// step t that keeps BC, CT, UT and the per-robot completion tables finite.
template <class F>
void Search::successors(const uint8_t* s, int t, F&& emit) const {
  struct Option {
    uint8_t place, charge;
  };
  Option options[8][32];
  int count[8] = {};
  int32_t g_add = 0;
  for (int r = 0; r < k_; ++r) {
    const int p = s[r], c = robot_charge(s, r), w = robot_w(s, r);
    g_add += pre_.cap[r] - c;
    count[r] = 0;
    for (int q : pre_.moves[p]) {
      const int c2 = pre_.next_charge(r, q, c);
      if (c2 <= 0 || tables_[r].h(w, t + 1, q, c2) >= kInf) continue;
      if (count[r] < 32)
        options[r][count[r]++] = {static_cast<uint8_t>(q), static_cast<uint8_t>(c2)};
    }
    if (count[r] == 0) return;
  }
  int choice[8];
  int places[8];
  std::vector<uint8_t> child_store(S_);
  uint8_t* child = child_store.data();
  uint8_t perm[8];
  std::vector<uint8_t> occupied(m_);
  int r = 0;
  choice[0] = -1;
  while (r >= 0) {
    if (++choice[r] >= count[r]) {
      --r;
      continue;
    }
    const int q = options[r][choice[r]].place;
    bool ok = true;
    for (int o = 0; o < r && ok; ++o)
      ok = places[o] != q && !(places[o] == s[r] && q == s[o] && q != s[r]);
    if (!ok) continue;
    places[r] = q;
    if (r + 1 < k_) {
      choice[++r] = -1;
      continue;
    }
    // complete joint move: build the child
    std::memcpy(child, s, S_);
    std::fill(occupied.begin(), occupied.end(), 0);
    for (int o = 0; o < k_; ++o) {
      const Option& op = options[o][choice[o]];
      child[o] = op.place;
      child[off_def_ + o] = static_cast<uint8_t>(pre_.cap[o] - op.charge);
      const int j = pre_.room_of_place[op.place];
      if (j >= 0) occupied[j] = 1;
    }
    bool valid = true;
    for (int j = 0; j < m_ && valid; ++j) {
      const int rate = pre_.rate[j], thr = pre_.thr[j], a = auto_room_[j];
      uint8_t& cont = child[off_cont_ + j];
      if (a >= 0 && child[off_code_ + a] == thr) {
        if (occupied[j]) {
          if (rate * t > thr - 1) valid = false;
          child[off_code_ + a] = static_cast<uint8_t>(rate * t);
          cont = 0;
        } else {
          if (rate * (t + 1) > thr - 1) valid = false;
          cont = static_cast<uint8_t>(std::min(255, rate * (t + 1)));
        }
      } else if (occupied[j]) {
        cont = 0;
      } else {
        const int c2 = cont + rate;
        if (c2 >= thr) valid = false;
        cont = static_cast<uint8_t>(c2);
      }
    }
    if (!valid) continue;
    canonicalize(child, perm);
    emit(child, g_add, places, perm);
  }
}

// Replanning: the one observed state (every ω is fixed, so there is no choice to make).
void Search::start_layer(Layer& layer) const {
  std::vector<uint8_t> s(S_);
  for (int r = 0; r < k_; ++r) {
    s[r] = static_cast<uint8_t>(start_->place[r]);
    s[off_def_ + r] = static_cast<uint8_t>(pre_.cap[r] - start_->charge[r]);
  }
  for (int j = 0; j < m_; ++j) s[off_cont_ + j] = static_cast<uint8_t>(start_->contamination[j]);
  const int32_t f = bound(s.data(), pre_.t0);
  if (f < kInf) {
    layer.bytes = s;
    layer.g.push_back(0);
    layer.f.push_back(f);
    layer.parent.push_back(0);
  }
}

// The start states (one per choice of the auto robots' start charges); false when the budget
// ran out first (auto ω on many robots gives up to capacity^robots of them).
bool Search::initial_layer(Layer& layer) const {
  if (start_) {
    start_layer(layer);
    return true;
  }
  std::vector<int> c0(k_, 1);
  std::vector<uint8_t> s(S_);
  uint8_t perm[8];
  std::set<std::string> seen;  // start states already in the layer (as byte strings)
  for (uint64_t n = 1;; ++n) {
    if (n % 1024 == 0 && over_budget()) return false;
    for (int r = 0; r < k_; ++r) {
      s[r] = static_cast<uint8_t>(pre_.home[r]);
      const int charge = auto_robot_[r] >= 0 ? c0[r] : pre_.robot_omega[r];
      s[off_def_ + r] = static_cast<uint8_t>(pre_.cap[r] - charge);
      if (auto_robot_[r] >= 0) s[off_c0_ + auto_robot_[r]] = static_cast<uint8_t>(c0[r]);
    }
    for (int j = 0; j < m_; ++j) {
      s[off_cont_ + j] = static_cast<uint8_t>(auto_room_[j] >= 0 ? 0 : pre_.room_omega[j]);
      if (auto_room_[j] >= 0) s[off_code_ + auto_room_[j]] = static_cast<uint8_t>(pre_.thr[j]);
    }
    bool ok = true;
    for (int j = 0; j < m_; ++j)
      if (pre_.room_omega[j] >= pre_.thr[j]) ok = false;  // CT at step 0 (Pareto limits)
    canonicalize(s.data(), perm);
    const int32_t f = ok ? bound(s.data(), 0) : kInf;
    if (f < kInf && seen.insert(std::string(s.begin(), s.end())).second) {
      layer.bytes.insert(layer.bytes.end(), s.begin(), s.end());
      layer.g.push_back(0);
      layer.f.push_back(f);
      layer.parent.push_back(0);
    }
    int r = 0;
    while (r < k_ && (auto_robot_[r] < 0 || c0[r] == pre_.cap[r])) c0[r++] = 1;
    if (r == k_) return true;
    ++c0[r];
  }
}

bool Search::run(PassKind kind, int64_t upper_bound) {
  // Layers are indexed by step; a replanning problem leaves those before its start empty.
  layers_.clear();
  layers_.resize(pre_.t0 + 1);
  best_goal_ = -1;
  best_goal_energy_ = -1;
  stopped_bound_ = 0;
  stop_ = false;
  if (!initial_layer(layers_[pre_.t0])) return false;
  buckets_.assign(threads_, std::vector<Bucket>(threads_));
  for (int t = pre_.t0; t < pre_.T; ++t) {
    Layer& cur = layers_[t];
    if (cur.size() == 0) return true;
    int32_t least = kInf;
    for (int32_t f : cur.f) least = std::min(least, f);
    stopped_bound_ = std::min<int64_t>(least, upper_bound);
    if (over_budget()) return false;
    Layer next;
    if (!expand(cur, t, next, kind, upper_bound)) return false;
    stats_.states_kept += next.size();
    stats_.largest_layer = std::max<uint64_t>(stats_.largest_layer, next.size());
    layers_.push_back(std::move(next));
  }
  const Layer& last = layers_.back();
  for (size_t i = 0; i < last.size(); ++i)
    if (last.f[i] < kInf && (best_goal_ < 0 || last.g[i] < best_goal_energy_)) {
      best_goal_ = static_cast<int64_t>(i);
      best_goal_energy_ = last.g[i];
    }
  stopped_bound_ = best_goal_ >= 0 ? best_goal_energy_ : upper_bound;
  return true;
}

bool Search::expand(const Layer& cur, int t, Layer& next, PassKind kind, int64_t upper_bound) {
  const size_t n = cur.size();
  std::atomic<size_t> cursor{0};
  std::atomic<uint64_t> generated{0};
  auto worker = [&](int id) {
    std::vector<Bucket>& mine = buckets_[id];
    for (Bucket& b : mine) b.clear();
    uint64_t local_generated = 0;
    while (!stop_) {
      const size_t begin = cursor.fetch_add(256);
      if (begin >= n) break;
      if (over_budget()) {
        stop_ = true;
        break;
      }
      const size_t end = std::min(n, begin + 256);
      for (size_t i = begin; i < end; ++i) {
        const uint8_t* s = &cur.bytes[i * S_];
        const int32_t g = cur.g[i];
        successors(s, t, [&](const uint8_t* child, int32_t g_add, const int*, const uint8_t*) {
          ++local_generated;
          const int32_t g2 = g + g_add;
          const int32_t h = bound(child, t + 1);
          if (h >= kInf) return;
          if (t + 1 == pre_.T && !goal_ok(child)) return;
          const int64_t f = static_cast<int64_t>(g2) + h;
          if (kind == PassKind::Exact && f >= upper_bound) return;
          uint64_t key = 0;
          for (int r = 0; r < k_; ++r) key = key * 1315423911u + child[r];
          Bucket& b = mine[(key >> 7) % threads_];
          if (b.table.size() < 2 * (b.used + 1)) {
            b.table.assign(std::max<size_t>(1024, b.table.size() * 2), 0u);
            b.used = 0;
            for (uint32_t c = 0; c < b.g.size(); ++c) {
              size_t slot = hash_bytes(&b.bytes[size_t{c} * S_], S_) & (b.table.size() - 1);
              while (b.table[slot] != 0) slot = (slot + 1) & (b.table.size() - 1);
              b.table[slot] = c + 1;
              ++b.used;
            }
          }
          size_t slot = hash_bytes(child, S_) & (b.table.size() - 1);
          while (b.table[slot] != 0) {
            const uint32_t c = b.table[slot] - 1;
            if (std::memcmp(&b.bytes[size_t{c} * S_], child, S_) == 0) {
              // The least energy, then the least parent: the same for any threads.
              if (g2 < b.g[c] || (g2 == b.g[c] && i < b.parent[c])) {
                b.g[c] = g2;
                b.f[c] = static_cast<int32_t>(f);
                b.parent[c] = static_cast<uint32_t>(i);
              }
              return;
            }
            slot = (slot + 1) & (b.table.size() - 1);
          }
          b.table[slot] = static_cast<uint32_t>(b.g.size()) + 1;
          ++b.used;
          b.bytes.insert(b.bytes.end(), child, child + S_);
          b.g.push_back(g2);
          b.f.push_back(static_cast<int32_t>(f));
          b.parent.push_back(static_cast<uint32_t>(i));
        });
      }
    }
    generated += local_generated;
  };
  {
    std::vector<std::thread> pool;
    for (int id = 1; id < threads_; ++id) pool.emplace_back(worker, id);
    worker(0);
    for (auto& th : pool) th.join();
  }
  stats_.states_expanded += std::min(n, cursor.load());
  stats_.states_generated += generated.load();
  if (stop_) return false;
  // dominance filter, one partition per thread
  std::vector<std::vector<Candidate>> kept(threads_);
  {
    std::vector<std::thread> pool;
    for (int d = 1; d < threads_; ++d)
      pool.emplace_back([&, d] { filter_partition(d, kind, kept[d]); });
    filter_partition(0, kind, kept[0]);
    for (auto& th : pool) th.join();
  }
  if (stop_) return false;
  // The partitions, each in CandidateOrder, merged into one layer in that order.
  std::vector<Candidate> picks;
  std::vector<size_t> run_start;
  for (int d = 0; d < threads_; ++d) {
    run_start.push_back(picks.size());
    if (picks.empty())
      picks = std::move(kept[d]);
    else
      picks.insert(picks.end(), kept[d].begin(), kept[d].end());
    std::vector<Candidate>().swap(kept[d]);
  }
  const CandidateOrder order{S_, kind == PassKind::Feasibility};
  for (size_t width = 1; width < run_start.size(); width *= 2)
    for (size_t r = 0; r + width < run_start.size(); r += 2 * width) {
      const size_t last = std::min(run_start.size(), r + 2 * width);
      const auto end = last < run_start.size()
                           ? picks.begin() + static_cast<std::ptrdiff_t>(run_start[last])
                           : picks.end();
      std::inplace_merge(picks.begin() + static_cast<std::ptrdiff_t>(run_start[r]),
                         picks.begin() + static_cast<std::ptrdiff_t>(run_start[r + width]), end,
                         order);
    }
  if (kind == PassKind::Beam && opt_.beam_width > 0 && picks.size() > opt_.beam_width) {
    // The best by bound, then energy, then the layer's order (the position).
    std::vector<uint32_t> pos(picks.size());
    std::iota(pos.begin(), pos.end(), 0u);
    const auto width = static_cast<std::ptrdiff_t>(opt_.beam_width);
    std::nth_element(pos.begin(), pos.begin() + width, pos.end(), [&](uint32_t a, uint32_t b) {
      if (picks[a].f != picks[b].f) return picks[a].f < picks[b].f;
      if (picks[a].g != picks[b].g) return picks[a].g < picks[b].g;
      return a < b;
    });
    pos.resize(opt_.beam_width);
    std::sort(pos.begin(), pos.end());
    std::vector<Candidate> beam;
    beam.reserve(pos.size());
    for (uint32_t q : pos) beam.push_back(picks[q]);
    picks.swap(beam);
  }
  next.bytes.resize(picks.size() * S_);
  next.g.resize(picks.size());
  next.f.resize(picks.size());
  next.parent.resize(picks.size());
  for (size_t i = 0; i < picks.size(); ++i) {
    std::memcpy(&next.bytes[i * S_], picks[i].state, S_);
    next.g[i] = picks[i].g;
    next.f[i] = picks[i].f;
    next.parent[i] = picks[i].parent;
  }
  return true;
}

// Keeps the candidates of partition d that no other candidate with the same places
// dominates (bytes after the places componentwise <=, and energy <= unless blind), in
// CandidateOrder.
void Search::filter_partition(int d, PassKind kind, std::vector<Candidate>& kept_out) {
  const bool blind = kind == PassKind::Feasibility;
  std::vector<Candidate> recs;
  for (int s = 0; s < threads_; ++s) {
    const Bucket& b = buckets_[s][d];
    for (uint32_t i = 0; i < b.g.size(); ++i) {
      const uint8_t* x = &b.bytes[size_t{i} * S_];
      uint64_t key = 0;
      for (int r = 0; r < k_; ++r) key = (key << 8) | x[r];
      uint32_t sum = 0;
      for (int q = k_; q < S_; ++q) sum += x[q];
      recs.push_back({key, sum, b.g[i], x, b.f[i], b.parent[i]});
    }
  }
  if (stop_ || over_budget()) {
    stop_ = true;
    return;
  }
  std::sort(recs.begin(), recs.end(), CandidateOrder{S_, blind});
  if (stop_ || over_budget()) {
    stop_ = true;
    return;
  }
  const int D = S_ - k_;
  std::vector<const uint8_t*> kept;
  std::vector<uint32_t> kept_sum;
  // The budget is looked at every few thousand comparisons, also inside one group of places
  // (a group can hold most of a layer, and its dominance test is quadratic).
  uint64_t work = 0;
  for (size_t i = 0; i < recs.size();) {
    size_t j = i;
    kept.clear();
    kept_sum.clear();
    for (; j < recs.size() && recs[j].key == recs[i].key; ++j) {
      work += 1 + kept.size();
      if (work > 65536) {
        work = 0;
        if (stop_ || over_budget()) {
          stop_ = true;
          return;
        }
      }
      const uint8_t* x = recs[j].state + k_;
      bool dominated = false;
      for (size_t q = 0; q < kept.size() && !dominated; ++q) {
        if (kept_sum[q] > recs[j].sum) continue;
        const uint8_t* y = kept[q];
        bool le = true;
        for (int b = 0; b < D && le; ++b) le = y[b] <= x[b];
        dominated = le;
      }
      if (dominated) continue;
      kept.push_back(x);
      kept_sum.push_back(recs[j].sum);
      kept_out.push_back(recs[j]);
    }
    i = j;
  }
}

}  // namespace

namespace {

ExactSchedule Search::reconstruct(const PlanProblem& problem, int64_t goal) const {
  const int T = pre_.T, t0 = pre_.t0;
  std::vector<const uint8_t*> chain(T + 1);
  size_t at = static_cast<size_t>(goal);
  for (int t = T; t >= t0; --t) {
    chain[t] = &layers_[t].bytes[at * S_];
    at = layers_[t].parent[at];
  }
  std::vector<int> label(k_);  // label[slot] = robot index
  std::vector<int> robot_omega(k_);
  for (int slot = 0; slot < k_; ++slot) {
    label[slot] = slot;  // a start state is never permuted (no interchangeable robots)
    if (!start_)
      for (int r = 0; r < k_; ++r)
        if (pre_.home[r] == chain[0][slot]) label[slot] = r;
    robot_omega[label[slot]] = home_w(chain[t0], label[slot]);
  }
  // place[i] is step t0 + i (t0 = 0 without a start state)
  std::vector<std::vector<int>> place(T - t0 + 1, std::vector<int>(k_));
  for (int slot = 0; slot < k_; ++slot) place[0][label[slot]] = chain[t0][slot];
  for (int t = t0; t < T; ++t) {
    bool found = false;
    std::vector<int> next_label(k_);
    successors(chain[t], t,
               [&](const uint8_t* child, int32_t, const int* places, const uint8_t* perm) {
                 if (found || std::memcmp(child, chain[t + 1], S_) != 0) return;
                 found = true;
                 for (int o = 0; o < k_; ++o) place[t + 1 - t0][label[o]] = places[o];
                 for (int n = 0; n < k_; ++n) next_label[n] = label[perm[n]];
               });
    if (!found) throw Error::internal("exact search: cannot reconstruct step " + std::to_string(t));
    label = next_label;
  }
  std::vector<int> room_omega(m_);
  for (int j = 0; j < m_; ++j)
    room_omega[j] = auto_room_[j] >= 0 ? chain[T][off_cont_ + j] : pre_.room_omega[j];
  ScheduleCheck check = check_schedule(problem, place, robot_omega, room_omega,
                                       opt_.interchangeable, opt_.room_recurrence);
  if (!check.ok)
    throw Error::internal("exact search: schedule fails its own check: " + check.failure);
  if (check.trajectory.energy != layers_[T].g[goal])
    throw Error::internal("exact search: energy mismatch in reconstruction");
  return check.trajectory;
}

}  // namespace

ExactResult solve_exact(const PlanProblem& problem, const ExactOptions& options) {
  check_exact_limits(problem);
  Timer timer;
  if (problem.initial && options.interchangeable)
    throw Error::unsupported("interchangeable robots in a problem with a start state");
  const Prepared pre = prepare(problem, options.max_contamination, options.room_recurrence);
  ExactResult result;
  Search search(pre, options, timer, problem.initial);
  result.stats.threads = search.threads();
  int64_t upper = kInf;
  auto take = [&] {
    if (search.best_goal() < 0 || search.best_goal_energy() >= upper) return;
    result.schedule = search.reconstruct(problem, search.best_goal());
    upper = result.schedule->energy;
    if (result.stats.incumbent_time_s < 0) result.stats.incumbent_time_s = timer.seconds();
  };
  auto finish = [&](ExactStatus status, int64_t lower, std::string reason) {
    result.status = status;
    result.lower_bound = lower;
    result.reason = std::move(reason);
    const ExactStats& s = search.stats();
    result.stats.states_expanded += s.states_expanded;
    result.stats.states_generated += s.states_generated;
    result.stats.states_kept += s.states_kept;
    result.stats.largest_layer = std::max(result.stats.largest_layer, s.largest_layer);
    result.stats.time_s = timer.seconds();
    result.stats.peak_memory_bytes = peak_memory_bytes();
    return result;
  };
  // a room whose fixed ω already breaks its (possibly lowered) threshold
  for (int j = 0; j < pre.m; ++j)
    if (pre.room_omega[j] >= pre.thr[j])
      return finish(ExactStatus::Infeasible, 0,
                    "room " + problem.places[pre.room_place[j]].name +
                        ": omega is not below the contamination limit");
  if (options.incumbent) {
    const ExactSchedule& given = *options.incumbent;
    const ScheduleCheck check =
        check_schedule(problem, given.place, given.robot_omega, given.room_omega,
                       options.interchangeable, options.room_recurrence);
    if (!check.ok)
      throw Error::internal("exact search: the given incumbent fails its check: " + check.failure);
    result.schedule = check.trajectory;
    upper = result.schedule->energy;
  }
  // Auto robot ω multiplies the start states by up to capacity^robots; a schedule that
  // repeats from full batteries is also a candidate for auto ω, so solve that first.
  bool any_auto = false;
  for (const PlanRobot& robot : problem.robots) any_auto = any_auto || !robot.omega;
  if (any_auto && !result.schedule) {
    PlanProblem full = problem;
    for (PlanRobot& robot : full.robots)
      if (!robot.omega) robot.omega = robot.capacity;
    ExactOptions sub = options;
    if (sub.time_limit_s > 0) sub.time_limit_s = std::max(0.01, options.time_limit_s / 3);
    ExactResult first = solve_exact(full, sub);
    result.stats.states_expanded = first.stats.states_expanded;
    result.stats.states_generated = first.stats.states_generated;
    result.stats.states_kept = first.stats.states_kept;
    result.stats.largest_layer = first.stats.largest_layer;
    if (first.schedule) {
      result.schedule = std::move(first.schedule);
      upper = result.schedule->energy;
      result.stats.incumbent_time_s = timer.seconds();
    }
  }
  if (options.beam_width > 0 && !result.schedule) {
    search.run(PassKind::Beam, kInf);
    take();
  }
  if (result.schedule && options.feasibility_only)
    return finish(ExactStatus::Feasible, 0, "feasibility only");
  if (!result.schedule) {
    const bool done = search.run(PassKind::Feasibility, kInf);
    if (!done) return finish(ExactStatus::Unknown, 0, "budget reached while deciding feasibility");
    if (search.best_goal() < 0)
      return finish(ExactStatus::Infeasible, 0,
                    "the complete search found no schedule keeping BC, CT, UT that ends in omega");
    take();
    if (options.feasibility_only) return finish(ExactStatus::Feasible, 0, "feasibility only");
  }
  const bool done = search.run(PassKind::Exact, upper);
  const int64_t stopped = search.stopped_bound();
  take();
  if (done) return finish(ExactStatus::Optimal, upper, "search complete");
  return finish(ExactStatus::Feasible, std::max<int64_t>(0, std::min(stopped, upper)),
                "budget reached; lower bound from the unexpanded layer");
}

}  // namespace recur::scenario
