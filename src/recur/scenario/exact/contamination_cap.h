#pragma once
// `recur synth --max-contamination CAP`: the least energy among the recurrent schedules whose
// rooms stay at most CAP at every step, CAP being a number of contamination units for every
// room ("4") or a share of each room's own threshold ("80%": a room of threshold 10 at most
// 8). Like the margin (margin.h) an exact rewrite of the planning problem: a room capped at c
// gets the threshold min(threshold, c + 1), so the exact and the large-scale methods need no
// change, and the verification stays against the scenario's own thresholds.
#include <cstdint>
#include <string>

#include "recur/scenario/exact/plan_problem.h"

namespace recur::scenario {

struct ContaminationCap {
  bool share = false;        ///< a share of each room's threshold, else absolute
  int64_t absolute = 0;      ///< the cap of every room, when !share
  int64_t basis_points = 0;  ///< the share in 1/10000 (8000 = 80%), when share
  std::string text;          ///< as given, "80%" or "4", for messages
};

/// Parses "4" (a whole number >= 0) or "80%" / "62.5%" (more than 0 and at most 100, up to
/// two decimals). Throws Error{Usage} naming the flag when the text is neither.
ContaminationCap parse_contamination_cap(const std::string& text);

/// The most contamination a room of this threshold may reach under the cap.
int64_t cap_of_room(const ContaminationCap& cap, int64_t threshold);

/// The problem with every room capped. Throws Error{Input} when a room's fixed omega is
/// above its cap (no schedule could start there), naming it.
PlanProblem with_contamination_cap(const PlanProblem& problem, const ContaminationCap& cap);

}  // namespace recur::scenario
