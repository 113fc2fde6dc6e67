#pragma once
// Exact optimal recurrent schedules (issue 6): the least-energy schedule that keeps
// BC, CT and UT from the worst state of ω and ends in ω (FR, ωR, ωC), or that none exists
// (both established by a complete search; no certificate is produced), or under a budget
// the best schedule found with a lower bound. The method and its guarantees:
// docs/exact-method.md and exact_search.cpp.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::scenario {

/// What a solve established.
enum class ExactStatus {
  Optimal,     ///< schedule is optimal: the search was complete
  Infeasible,  ///< the complete search found no recurrent schedule at these ω values (and limits)
  Feasible,    ///< a budget was hit: schedule is the best found, lower_bound bounds the optimum
  Unknown,     ///< a budget was hit before any schedule was found
};

/// Name of a status: "optimal", "infeasible", "feasible", "unknown".
const char* to_string(ExactStatus status);

/// A schedule with its trajectory, started from the worst state of its ω, or with a start
/// state (PlanProblem::initial) from that state: row i is then step initial->step + i.
struct ExactSchedule {
  std::vector<std::vector<int>> place;          ///< [t][robot], t = 0..T (place indices)
  std::vector<std::vector<int>> charge;         ///< [t][robot]
  std::vector<std::vector<int>> contamination;  ///< [t][room] (PlanProblem::rooms order)
  std::vector<int> robot_omega;                 ///< ω per robot (given, or the auto value)
  std::vector<int> room_omega;                  ///< ω per room (given, or the auto value)
  int64_t energy = 0;                           ///< sum over t < T, robots of capacity - charge
  int worst_contamination = 0;                  ///< max over steps 0..T and rooms
};

/// Options of one exact solve. Plain data; the defaults are what `recur synth` uses.
struct ExactOptions {
  double time_limit_s = 0;        ///< wall-clock budget; 0 = none
  uint64_t max_states = 0;        ///< budget on states kept over all layers; 0 = none
  int threads = 0;                ///< worker threads; 0 = hardware concurrency
  size_t beam_width = 2000;       ///< width of the first (incumbent-finding) pass; 0 = none
  bool feasibility_only = false;  ///< stop at the first recurrent schedule found
  /// When >= 0, every room's contamination must stay <= this value at every step (on top
  /// of its threshold); used for the energy / worst-contamination Pareto front.
  int max_contamination = -1;
  /// ωC on: rooms start at their ω and must end within it (recurrence). Off: rooms start
  /// at their fixed ω (auto: 0) and may end anywhere, i.e. the least-energy *correct*
  /// schedule (BC, CT, UT, FR, ωR), the paper's "blue" strategies.
  bool room_recurrence = true;
  /// Use the room-visit part of the bound (needs tables of T*places*capacity*rooms).
  bool visit_bound = true;
  /// Interchangeable robots: robots with equal capacity, charge, discharge and ω form a
  /// class; at step T each class must occupy its start places in some order (the
  /// collective's state repeats, robots exchange roles between periods) and search
  /// states are identified up to permutations within a class. An ω (auto or given) belongs
  /// to a home: the robot that ends on a home needs at least the charge that home's robot
  /// started with. Off: FR per robot.
  bool interchangeable = false;
  /// A schedule of this problem found elsewhere (another method; it must pass check_schedule
  /// with these options, which solve_exact re-checks): the search starts with it as its
  /// incumbent, skips the passes that look for a first schedule, and keeps only states whose
  /// bound is below its energy; a completed pass then proves the best schedule optimal.
  std::optional<ExactSchedule> incumbent;
};

/// Search statistics.
struct ExactStats {
  uint64_t states_expanded = 0;   ///< states whose successors were generated
  uint64_t states_generated = 0;  ///< successors generated (before dominance)
  uint64_t states_kept = 0;       ///< states kept over all layers (after dominance)
  uint64_t largest_layer = 0;
  double time_s = 0;
  double incumbent_time_s = -1;  ///< when the first schedule was found, -1 if none
  size_t peak_memory_bytes = 0;  ///< peak resident set of the process
  int threads = 1;
};

/// The answer of solve_exact.
struct ExactResult {
  ExactStatus status = ExactStatus::Unknown;
  std::optional<ExactSchedule> schedule;  ///< present for Optimal and Feasible
  int64_t lower_bound = 0;                ///< on the optimal energy (== energy when Optimal)
  std::string reason;                     ///< for Infeasible/Unknown: what was established or hit
  ExactStats stats;
};

/// Least-energy recurrent schedule of `problem` (validated first; throws recur::Error).
ExactResult solve_exact(const PlanProblem& problem, const ExactOptions& options = {});

/// Outcome of re-simulating a schedule: the independent check of every requirement.
struct ScheduleCheck {
  bool ok = false;
  std::string failure;  ///< first failed requirement, e.g. "CT R3 at step 13"
  ExactSchedule trajectory;
};

/// Simulates `place[t][robot]` (t = 0..T) from the worst state of the given ω (one value
/// per robot and per room) and checks moves, BC, CT, UT, FR, ωR and ωC; with a start state
/// (PlanProblem::initial), rows are steps initial->step..T from that state, and no robot may be
/// in a closed place after it. With
/// `interchangeable`, FR accepts robots of one class ending at each other's starts, each
/// with at least the ω of the start it ends on;
/// without `room_recurrence`, ωC is not checked.
ScheduleCheck check_schedule(const PlanProblem& problem, const std::vector<std::vector<int>>& place,
                             const std::vector<int>& robot_omega,
                             const std::vector<int>& room_omega, bool interchangeable = false,
                             bool room_recurrence = true);

}  // namespace recur::scenario
