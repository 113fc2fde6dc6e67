#pragma once
// Long-run (steady-state) averages for DTMCs.
#include <cstdint>
#include <vector>

#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve {

/// Stationary distribution of one BSCC of a DTMC (`states` increasing, closed under
/// transitions); result[i] belongs to states[i]. Gauss-Seidel on pi = pi P with
/// normalisation, to a relative precision of min(epsilon, 1e-10).
std::vector<double> stationary_distribution(const model::Model& dtmc,
                                            const std::vector<uint32_t>& states,
                                            const SolveOptions& opts, SolveStats* stats = nullptr);

/// Per start state s: the long-run average of `state_values`, i.e.
/// sum over BSCCs B of P(reach B from s) * sum_{t in B} pi_B(t) * state_values[t]
/// (PRISM's S=? [ ... ] with the start state's point distribution). Requires a DTMC;
/// Error{Unsupported} for MDPs. opts.sound is ignored.
Solution steady_state(const model::Model& dtmc, const std::vector<double>& state_values,
                      const SolveOptions& opts);

}  // namespace recur::solve
