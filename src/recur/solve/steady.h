#pragma once
// Long-run (steady-state) averages for DTMCs.
#include <cstdint>
#include <vector>

#include "recur/model/model.h"
#include "recur/solve/policy_iteration.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// Stationary distribution of one BSCC of a DTMC (`states` increasing, closed under
/// transitions); result[i] belongs to states[i]. Gauss-Seidel on pi = pi P with
/// normalisation, to a relative precision of min(epsilon, 1e-10).
std::vector<double> stationary_distribution(const model::Model& dtmc,
                                            const std::vector<uint32_t>& states,
                                            const SolveOptions& opts, SolveStats* stats = nullptr);

/// The long-run average of `state_values` in one BSCC (`states` as above) with certified
/// bounds lower <= exact <= upper (of the model's floating-point probabilities): a direct
/// solve of the regeneration equations (steady.cpp) where the profile LU fits, else
/// Gauss-Seidel with an optimistic verification. `fallback` is set when neither verified;
/// then [lower, upper] is [min, max] of the values on the BSCC, which always holds.
/// `limits` bound the direct solve (max_entries and max_flops; tests force the iterative
/// path with 0).
struct BsccAverage {
  double value = 0, lower = 0, upper = 0;
  bool fallback = false;
  SolveStats stats;
};
BsccAverage bscc_average(const model::Model& dtmc, const std::vector<uint32_t>& states,
                         const std::vector<double>& state_values, const SolveOptions& opts,
                         const DirectLimits& limits = {});

/// Per start state s: the long-run average of `state_values`, i.e.
/// sum over BSCCs B of P(reach B from s) * sum_{t in B} pi_B(t) * state_values[t]
/// (PRISM's S=? [ ... ] with the start state's point distribution). Requires a DTMC;
/// Error{Unsupported} for MDPs. In sound mode (the default) with non-negative values,
/// Solution::lower/upper are certified bounds (bscc_average, then solve_equations with the
/// BSCC averages at both ends); otherwise (--plain-vi) Gauss-Seidel without a bound
/// (SolveStats::unverified).
Solution steady_state(const model::Model& dtmc, const std::vector<double>& state_values,
                      const SolveOptions& opts);

}  // namespace recur::solve
