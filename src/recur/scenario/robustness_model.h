#pragma once
// The disturbed day as a Markov chain (docs/robustness.md, "Meaning"): the schedule fixes
// every choice, the disturbances of the scenario draw the rest. One step function serves
// the exact analysis (which enumerates its random choices) and the Monte Carlo one (which
// samples them), so the two compute the same chain.
#include <climits>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// A state of the disturbed collective at a global step g (0..n*T). Plain integers, so
/// that it can be hashed as a whole.
struct DisturbedState {
  // Per robot: its index into the (repeating) plan, the steps it stays down (kDownDay:
  // for the rest of the period), its charge.
  std::vector<int64_t> index, down, charge;
  // Per room: its contamination and the steps of overrun it still has (including now).
  std::vector<int64_t> contamination, overrun;
  bool stopped = false;  ///< a battery was empty: nothing changes any more (M^sigma's error)
  /// The worst contamination so far of one tracked room (-1: none tracked).
  int64_t tracked_worst = -1;
  bool operator==(const DisturbedState& o) const = default;
};

inline constexpr int64_t kDownDay = INT64_MAX / 4;

/// One requirement of one subject, as `recur verify` names them.
struct RiskSubject {
  std::string id;       ///< MOVE, FR, omegaR, omegaC, BC, CT, UT
  std::string subject;  ///< robot or room name
  uint32_t index = 0;   ///< robot or room index
  bool is_room = false;
  /// MOVE, BC, CT, UT: a violation makes the run incorrect (simulate.h's classify).
  bool safety() const { return id != "FR" && id != "omegaR" && id != "omegaC"; }
};

/// Returns an index in [0, n) for a choice with these probabilities (they add up to 1 up to
/// rounding). Exact analysis enumerates, Monte Carlo samples.
using Chooser = std::function<size_t(const std::vector<double>& probabilities)>;

class DisturbedModel {
 public:
  /// `omega`: the worst state the first period starts from (resolve_omega's values).
  /// Requires a legal schedule; for more than one period every robot must end its plan
  /// where it starts (the plan then repeats).
  DisturbedModel(const Scenario& s, const Schedule& plan, const Omega& omega);

  const Scenario& scenario() const { return s_; }
  uint32_t period() const { return T_; }
  DisturbedState initial() const;
  /// The state at g+1 from `x` at g; `choose` is called once per random choice.
  DisturbedState step(const DisturbedState& x, uint64_t g, const Chooser& choose) const;
  /// Every requirement of every subject, in verify's order (requirement_ids(), then subjects).
  const std::vector<RiskSubject>& subjects() const { return subjects_; }
  /// Whether `who` is violated at step g in state y, reached from x at g-1 (x = y at g = 0).
  bool violated(const RiskSubject& who, const DisturbedState& x, const DisturbedState& y,
                uint64_t g) const;
  /// Some requirement is violated (safety_only: one of MOVE, BC, CT, UT, whose violation
  /// makes a run incorrect rather than only not recurrent).
  bool any_violated(const DisturbedState& x, const DisturbedState& y, uint64_t g,
                    bool safety_only = false) const;
  /// Robot r's place in state x.
  PlaceId place(const DisturbedState& x, uint32_t r) const { return place_at(r, x.index[r]); }
  /// The room is in use at global step g in state x (timetable or overrun).
  bool in_use(const DisturbedState& x, uint32_t room, uint64_t g) const;

 private:
  PlaceId place_at(uint32_t robot, int64_t index) const;
  const Scenario& s_;
  const Schedule& plan_;
  Omega omega_;
  uint32_t T_;
  std::vector<RoomDisturbance> rooms_;
  std::vector<RobotFailure> robots_;
  double delay_ = 0;
  std::vector<std::vector<bool>> nominal_use_;  // [room][step of the period]
  std::vector<RiskSubject> subjects_;
};

}  // namespace recur::scenario
