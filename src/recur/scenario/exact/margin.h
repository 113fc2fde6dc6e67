#pragma once
// `recur synth --margin K` (docs/robustness.md, "Robust synthesis"): every room stays K
// steps below its threshold (contamination + K * rate < threshold at every step) and every
// battery K steps above empty (charge - K * discharge > 0), as hard constraints of the
// planning problem. Both are exact rewrites of the problem, so the exact and the
// large-scale methods need no change: a room's threshold drops by K * rate, and a robot's
// charges are shifted down by K * discharge (capacity and omega too), which leaves every
// step's charge change, the floor at empty and the energy sum(capacity - charge) as they were.
#include "recur/scenario/exact/plan_problem.h"

namespace recur::scenario {

/// The problem with margin `k` (>= 0). Throws Error{Input} when the margin leaves a room or
/// a battery no room to work in (a threshold or capacity below 1, or a fixed omega that
/// already breaks the margin), naming it.
PlanProblem with_margin(const PlanProblem& problem, int k);

}  // namespace recur::scenario
