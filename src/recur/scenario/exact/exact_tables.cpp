// Single-robot relaxations for the exact search.
//
// Dropping every other robot and every room requirement leaves each robot with a tiny
// deterministic problem over (step, place, charge): a backward pass over t = T..0 gives
// the least energy for the robot alone to keep its battery above zero (BC), stay out of
// rooms in use (UT) and be home with at least its ω charge at step T (FR, ωR). Because
// energy is a sum over robots and the relaxation only removes constraints, the sum of
// these values is an admissible bound for the collective (never above the true cost to
// go), and an infinite value proves that no completion exists. The same pass also gives,
// per room, the earliest and latest step at which the robot can be in the room on some
// such completion, and the least energy of a completion that visits the room: the search
// uses them to prove that a room can no longer be cleaned in time and to add the cost of
// the visits that must still happen. All tables are exact for the relaxed problem.
#include "recur/scenario/exact/exact_tables.h"

#include <algorithm>

#include "recur/base/error.h"

namespace recur::scenario::exact_detail {

Prepared prepare(const PlanProblem& problem, int max_contamination, bool room_recurrence) {
  validate(problem);
  Prepared pre;
  pre.T = problem.period;
  pre.P = static_cast<int>(problem.places.size());
  pre.k = static_cast<int>(problem.robots.size());
  pre.m = static_cast<int>(problem.rooms.size());
  pre.room_end_free = !room_recurrence;
  pre.is_charger.resize(pre.P);
  pre.moves.resize(pre.P);
  pre.room_of_place.assign(pre.P, -1);
  pre.blocked.assign(static_cast<size_t>(pre.P) * (pre.T + 1), 0);
  for (int p = 0; p < pre.P; ++p) {
    pre.is_charger[p] = problem.places[p].is_charger ? 1 : 0;
    pre.moves[p].push_back(p);
    for (int q : problem.doors[p]) pre.moves[p].push_back(q);
  }
  for (int j = 0; j < pre.m; ++j) {
    const PlanRoom& room = problem.rooms[j];
    pre.room_of_place[room.place] = j;
    pre.room_place.push_back(room.place);
    pre.rate.push_back(room.rate);
    int thr = room.threshold;
    if (max_contamination >= 0) thr = std::min(thr, max_contamination + 1);
    pre.thr.push_back(thr);
    int omega = room.omega ? *room.omega : -1;
    if (omega < 0 && (room.rate == 0 || !room_recurrence)) omega = 0;
    pre.room_omega.push_back(omega);
    for (int t : room.blocked_steps) {
      pre.blocked[room.place * (pre.T + 1) + t] = 1;
      if (t == 0) pre.blocked[room.place * (pre.T + 1) + pre.T] = 1;
    }
  }
  if (problem.initial) {
    pre.t0 = problem.initial->step;
    for (int p : problem.initial->closed)
      for (int t = pre.t0 + 1; t <= pre.T; ++t) pre.blocked[p * (pre.T + 1) + t] = 1;
  }
  for (const PlanRobot& robot : problem.robots) {
    pre.home.push_back(robot.start);
    pre.cap.push_back(robot.capacity);
    pre.chg.push_back(robot.charge);
    pre.dis.push_back(robot.discharge);
    pre.robot_omega.push_back(robot.omega ? *robot.omega : -1);
  }
  return pre;
}

RobotTables::RobotTables(const Prepared& pre, int robot, const std::vector<int>& homes,
                         bool with_visits)
    : T_(pre.T), P_(pre.P), m_(pre.m), cap_(pre.cap[robot]) {
  const int omega = pre.robot_omega[robot];
  w_lo_ = omega >= 0 ? omega : 1;
  w_hi_ = omega >= 0 ? omega : cap_;
  const size_t cells = static_cast<size_t>(w_hi_ - w_lo_ + 1) * (T_ + 1) * P_ * (cap_ + 1);
  H_.assign(cells, kInf);
  if (with_visits && m_ > 0) {
    E_.assign(cells * m_, kNever);
    L_.assign(cells * m_, 0);
    V_.assign(cells * m_, kInf);
  }
  for (int w = w_lo_; w <= w_hi_; ++w) {
    for (int p = 0; p < P_; ++p)
      for (int c = 1; c <= cap_; ++c)
        if (c >= w && !pre.is_blocked(p, T_) &&
            std::find(homes.begin(), homes.end(), p) != homes.end()) H_[index(w, T_, p, c)] = 0;
    for (int t = T_ - 1; t >= 0; --t)
      for (int p = 0; p < P_; ++p) {
        if (pre.is_blocked(p, t)) continue;
        for (int c = 1; c <= cap_; ++c) {
          const size_t here = index(w, t, p, c);
          int32_t best = kInf;
          for (int q : pre.moves[p]) {
            const int c2 = pre.next_charge(robot, q, c);
            if (c2 <= 0) continue;
            best = std::min(best, H_[index(w, t + 1, q, c2)]);
          }
          if (best >= kInf) continue;
          H_[here] = best + (cap_ - c);
          if (V_.empty()) continue;
          for (int j = 0; j < m_; ++j) {
            uint8_t earliest = kNever, latest = 0;
            int32_t visit = kInf;
            for (int q : pre.moves[p]) {
              const int c2 = pre.next_charge(robot, q, c);
              if (c2 <= 0) continue;
              const size_t next = index(w, t + 1, q, c2);
              if (H_[next] >= kInf) continue;
              const size_t nj = next * m_ + j;
              if (pre.room_of_place[q] == j) {
                earliest = static_cast<uint8_t>(t + 1);
                latest = std::max<uint8_t>(latest, std::max<uint8_t>(static_cast<uint8_t>(t + 1), L_[nj]));
                visit = std::min(visit, H_[next]);
              } else {
                earliest = std::min(earliest, E_[nj]);
                latest = std::max(latest, L_[nj]);
                visit = std::min(visit, V_[nj]);
              }
            }
            E_[here * m_ + j] = earliest;
            L_[here * m_ + j] = latest;
            V_[here * m_ + j] = visit >= kInf ? kInf : visit + (cap_ - c);
          }
        }
      }
  }
}

size_t RobotTables::memory_bytes() const {
  return H_.size() * sizeof(int32_t) + E_.size() + L_.size() + V_.size() * sizeof(int32_t);
}

}  // namespace recur::scenario::exact_detail
