#pragma once
// Internal to the exact search: the problem in index form and the per-robot tables that
// give the search its admissible bounds (exact_tables.cpp explains them).
#include <cstdint>
#include <vector>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::scenario::exact_detail {

inline constexpr int32_t kInf = INT32_MAX / 4;
inline constexpr uint8_t kNever = 255;  ///< "no visit possible" in the earliest-visit table

/// PlanProblem in index form, with the effective thresholds of one solve.
struct Prepared {
  int T = 0;  ///< period
  int P = 0;  ///< places
  int k = 0;  ///< robots
  int m = 0;  ///< rooms
  int t0 = 0;  ///< first step (PlanStart::step; 0 without a start state)
  std::vector<uint8_t> is_charger;          ///< [place]
  std::vector<std::vector<int>> moves;      ///< [place]: the place itself, then its doors
  std::vector<int> room_of_place;           ///< [place]: room index or -1
  std::vector<uint8_t> blocked;             ///< [place * (T+1) + t]; step T repeats step 0
  std::vector<int> room_place, rate, thr;   ///< [room]
  std::vector<int> room_omega;              ///< [room]: fixed ω or -1 (auto)
  bool room_end_free = false;               ///< ωC not required (correct schedules)
  std::vector<int> home, cap, chg, dis;     ///< [robot]
  std::vector<int> robot_omega;             ///< [robot]: fixed ω or -1 (auto)

  bool is_blocked(int place, int t) const { return blocked[place * (T + 1) + t] != 0; }
  int next_charge(int r, int place, int c) const {
    return is_charger[place] ? (c + chg[r] < cap[r] ? c + chg[r] : cap[r])
                             : (c > dis[r] ? c - dis[r] : 0);
  }
};

/// Builds the index form; `max_contamination` >= 0 lowers every threshold to at most
/// max_contamination + 1 (a Pareto sweep). Auto ω of a room with rate 0, or of any room
/// without room_recurrence, becomes 0. A start state's closed places are blocked at steps
/// after its step, so that no completion (and no bound) uses them.
Prepared prepare(const PlanProblem& problem, int max_contamination, bool room_recurrence);

/// Single-robot relaxations for one robot, for every end-charge requirement w it may have
/// (w = its fixed ω, or every value 1..capacity when its ω is auto).
class RobotTables {
 public:
  /// `homes`: the places where the robot may end at step T (its start, or with
  /// interchangeable robots the starts of its class).
  RobotTables(const Prepared& pre, int robot, const std::vector<int>& homes, bool with_visits);

  /// Least energy (deficits at steps t..T-1) for this robot alone to keep BC and UT and be
  /// at one of its homes with charge >= w at step T; kInf when impossible.
  int32_t h(int w, int t, int p, int c) const { return H_[index(w, t, p, c)]; }
  /// Earliest step u in (t, T] at which the robot can be in room j on such a completion.
  uint8_t earliest(int w, int t, int p, int c, int j) const { return E_[index(w, t, p, c) * m_ + j]; }
  /// Latest such step, 0 when none.
  uint8_t latest(int w, int t, int p, int c, int j) const { return L_[index(w, t, p, c) * m_ + j]; }
  /// Least energy of a completion that is in room j at some step in (t, T]; kInf if none.
  int32_t with_visit(int w, int t, int p, int c, int j) const { return V_[index(w, t, p, c) * m_ + j]; }
  bool has_visits() const { return !V_.empty(); }
  size_t memory_bytes() const;

 private:
  size_t index(int w, int t, int p, int c) const {
    return ((static_cast<size_t>(w - w_lo_) * (T_ + 1) + t) * P_ + p) * (cap_ + 1) + c;
  }
  int T_, P_, m_, cap_, w_lo_, w_hi_;
  std::vector<int32_t> H_;
  std::vector<uint8_t> E_, L_;
  std::vector<int32_t> V_;
};

}  // namespace recur::scenario::exact_detail
