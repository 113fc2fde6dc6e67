#pragma once
// `recur robustness`: how likely a fixed schedule is to break each requirement under the
// scenario's disturbances, within one period and within n (docs/robustness.md). Exact on
// the induced Markov chain when its layers fit (forward propagation of the distribution
// over the n*T steps, once rounding down and once up, so the printed bounds hold despite
// floating point), Monte Carlo with Wilson intervals when they do not.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

struct RobustnessOptions {
  uint32_t periods = 1;
  std::string method = "auto";  ///< exact | monte-carlo | auto
  uint64_t samples = 100000;    ///< Monte Carlo runs
  uint64_t seed = 1;
  int threads = 2;
  /// Exact: the most states one step of the chain may hold (auto then uses Monte Carlo,
  /// exact stops with a limit error).
  uint64_t max_states = 200000;
  double time_limit_s = 0;  ///< exact under auto: give up after this long (0 = none)
};

/// A probability or an expectation. Exact: value with rigorous bounds [lower, upper] (only
/// rounding separates them). Monte Carlo: the estimate and its 99 % interval.
struct Estimate {
  double value = 0, lower = 0, upper = 0;
};

struct RequirementRisk {
  std::string id, subject;
  Estimate first_period;  ///< violated at some step of period 1
  Estimate all_periods;   ///< violated at some step of periods 1..n
};

/// Per room: the nominal worst contamination and its slack (how many more steps the room
/// could go uncleaned at its tightest point without reaching its threshold: -1 when it does
/// reach it), the expected worst contamination under the disturbances (counted up to the
/// threshold, as M^sigma does), the slack of the disturbed day (the same formula applied to
/// each run's worst contamination: its expectation, and the least value with positive
/// probability -- exact -- or the least seen in a run -- Monte Carlo), and the fan of its
/// contamination over period 1.
struct RoomRisk {
  std::string name;
  int64_t threshold = 0, nominal_worst = 0, slack_steps = 0;
  Estimate expected_worst_first, expected_worst_all;
  Estimate expected_slack_first, expected_slack_all;
  int64_t least_slack_first = 0, least_slack_all = 0;
  /// [step 0..T]: the 5, 25, 50, 75 and 95 % quantiles and the mean of the contamination.
  std::vector<std::array<double, 6>> fan;
};

/// Per robot: the nominal least charge and its slack (steps away from an empty battery at
/// its tightest point: floor((charge - 1) / discharge); -1 when it runs empty).
struct RobotRisk {
  std::string name;
  int64_t capacity = 0, nominal_least_charge = 0, slack_steps = 0;
};

struct RobustnessResult {
  std::string method;  ///< "exact" or "monte-carlo"
  std::string why;     ///< how auto chose, or ""
  uint32_t periods = 1;
  uint64_t samples = 0, seed = 0;  ///< Monte Carlo only
  uint64_t largest_layer = 0;      ///< exact: most states at one step
  bool disturbed = false;          ///< the scenario has a disturbance that is random
  /// verify's order, then "safety" (some MOVE, BC, CT or UT: the run is incorrect) and
  /// "any" (some requirement: the run is not correct and recurrent), both of subject "all"
  std::vector<RequirementRisk> requirements;
  std::vector<RoomRisk> rooms;
  std::vector<RobotRisk> robots;
};

/// The slack of the schedule on the nominal day (no disturbances), rooms and robots.
void nominal_slack(const Scenario& s, const Schedule& schedule, RobustnessResult& out);

/// The analysis. Throws Error{Input} for an illegal schedule or, with periods > 1, one whose
/// robots do not end where they start; Error{Limit} when method = exact and the chain is too
/// large.
RobustnessResult analyse_robustness(const Scenario& s, const Schedule& schedule,
                                    const RobustnessOptions& o);

/// The exact analysis alone (robustness_exact.cpp); throws Error{Limit} past o.max_states.
RobustnessResult analyse_exact(const Scenario& s, const Schedule& schedule,
                               const RobustnessOptions& o);
/// The Monte Carlo analysis alone; deterministic for a given seed whatever o.threads.
RobustnessResult analyse_monte_carlo(const Scenario& s, const Schedule& schedule,
                                     const RobustnessOptions& o);

/// The slack of a room whose worst contamination is `worst` (at most its threshold):
/// floor((threshold - 1 - worst) / rate), so -1 exactly when the threshold is reached; a
/// rate-0 room (a corridor, a transit place) never gets dirtier: a whole `period`.
int64_t room_slack(int64_t threshold, int64_t rate, int64_t worst, int64_t period);

/// The Wilson score interval of `hits` successes in `n` trials at z (2.5758: 99 %).
Estimate wilson(uint64_t hits, uint64_t n, double z = 2.5758293035489004);

std::string robustness_text(const Scenario& s, const RobustnessResult& r);
std::string robustness_json(const Scenario& s, const RobustnessResult& r);
/// requirement,subject,method,periods,p_first_period,lower,upper,p_all_periods,lower,upper
std::string robustness_csv(const RobustnessResult& r);
/// room,step,q05,q25,q50,q75,q95,mean
std::string fan_csv(const Scenario& s, const RobustnessResult& r);

}  // namespace recur::scenario
