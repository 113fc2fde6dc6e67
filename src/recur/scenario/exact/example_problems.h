#pragma once
// The case study's buildings as PlanProblems (../shared/case-study/README.md), for tests,
// benchmarks and the documentation's tables.
#include "recur/scenario/exact/plan_problem.h"

namespace recur::scenario {

/// The paper's RQ2 building: C1 and R1..R4 around R1, one robot (capacity 6, discharge 1,
/// ω 6, the given charge rate), T = 24, rate 1, threshold 12, room ω auto, room use
/// R1 8-10, R2 12-14, R3 10-12, R4 15-16.
PlanProblem reduced_building(int charge_rate);

/// The paper's full building (C1, C2, R1..R5; R5 threshold 24) with two robots of
/// capacity 4, charge 3, discharge 1, ω 4, starting at C1 and C2; T = 24.
PlanProblem two_robot_building();

/// scaled_3r11.prism's building: 11 rooms, chargers C1..C3, three robots (capacity 6,
/// charge 2, discharge 1, ω 6), T = 12, rate 1, threshold 12, room ω auto, and the
/// model's room-use windows.
PlanProblem scaled_3r11();

}  // namespace recur::scenario
