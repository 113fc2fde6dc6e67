// Steady-state analysis of DTMCs after PRISM's DTMCModelChecker.computeSteadyStateProbs:
// BSCCs by (iterative) Tarjan, the stationary distribution of each BSCC, and the
// probabilities of reaching the BSCCs. Rather than one reachability problem per BSCC, we
// solve a single system: a BSCC state's value is its BSCC's long-run average, and a
// transient state's value is the expectation of its successors' values (transient states
// reach the BSCCs with probability 1, so the system has a unique solution, and it is solved
// exactly when the transient part is acyclic).
//
// Stationary distributions use Gauss-Seidel on pi_j = sum_{i != j} pi_i P(i,j) / (1 - P(j,j)),
// normalised after each sweep; the lazy chain (P + I)/2 gives the same iteration, so
// periodic BSCCs are no problem.
#include "recur/solve/steady.h"

#include <chrono>
#include <cmath>

#include "recur/base/error.h"
#include "recur/solve/equations.h"
#include "recur/solve/scc.h"

namespace recur::solve {

using model::Model;

std::vector<double> stationary_distribution(const Model& dtmc, const std::vector<uint32_t>& states,
                                            const SolveOptions& opts, SolveStats* stats) {
  const model::SparseMatrix& mx = dtmc.matrix;
  uint32_t k = static_cast<uint32_t>(states.size());
  std::vector<double> pi(k, 1.0 / k);
  if (stats) *stats = SolveStats{};
  if (k <= 1) return pi;
  // Local ids and incoming transitions (from other states) per state, CSR.
  std::vector<uint32_t> local(mx.num_states(), kNoState);
  for (uint32_t i = 0; i < k; ++i) local[states[i]] = i;
  std::vector<uint64_t> start(size_t{k} + 1, 0);
  std::vector<double> self(k, 0.0);
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t r = mx.first_row(states[i]);
    for (uint32_t t : mx.row_cols(r)) {
      RECUR_REQUIRE(local[t] != kNoState, "stationary_distribution: states are not closed");
      if (local[t] != i) ++start[local[t] + 1];
    }
  }
  for (uint32_t i = 0; i < k; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> from(start.back());
  std::vector<double> prob(start.back());
  std::vector<uint64_t> fill(start.begin(), start.end() - 1);
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t r = mx.first_row(states[i]);
    auto cols = mx.row_cols(r);
    auto vals = mx.row_vals(r);
    for (size_t e = 0; e < cols.size(); ++e) {
      uint32_t j = local[cols[e]];
      if (j == i) {
        self[i] += vals[e];
      } else {
        from[fill[j]] = i;
        prob[fill[j]++] = vals[e];
      }
    }
  }
  double tol = std::min(opts.epsilon, 1e-10);
  SolveStats st;
  st.converged = false;
  for (uint32_t it = 0; it < opts.max_iterations; ++it) {
    double diff = 0, sum = 0;
    for (uint32_t j = 0; j < k; ++j) {
      double v = 0;
      for (uint64_t e = start[j]; e < start[j + 1]; ++e) v += pi[from[e]] * prob[e];
      v /= (1.0 - self[j]);
      double d = std::fabs(v - pi[j]);
      if (v != 0) d /= v;
      if (d > diff) diff = d;
      pi[j] = v;
      sum += v;
    }
    for (double& v : pi) v /= sum;
    ++st.iterations;
    st.residual = diff;
    if (diff < tol) {
      st.converged = true;
      break;
    }
  }
  if (stats) *stats = st;
  return pi;
}

Solution steady_state(const Model& dtmc, const std::vector<double>& state_values,
                      const SolveOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  if (dtmc.is_nondeterministic())
    throw Error::unsupported(std::string("steady-state probabilities for ") +
                             model::model_type_name(dtmc.type) + "s");
  uint32_t n = dtmc.num_states();
  RECUR_REQUIRE(state_values.size() == n, "steady_state: one value per state required");
  for (uint32_t s = 0; s < n; ++s)
    RECUR_REQUIRE(dtmc.matrix.num_choices(s) == 1, "steady_state: state without exactly one choice");
  Solution sol;
  sol.values.assign(n, 0.0);
  Bitset in_bscc(n);
  // The stationary distributions come from Gauss-Seidel without a certified bound, so the
  // result never claims one (SolveStats::unverified).
  sol.stats.unverified = true;
  for (const auto& bscc : bottom_sccs(dtmc.matrix)) {
    SolveStats st;
    std::vector<double> pi = stationary_distribution(dtmc, bscc, opts, &st);
    sol.stats.iterations += st.iterations;
    if (!st.converged) {
      sol.stats.converged = false;
      sol.stats.residual = std::max(sol.stats.residual, st.residual);
    }
    double avg = 0;
    for (size_t i = 0; i < bscc.size(); ++i) avg += pi[i] * state_values[bscc[i]];
    for (uint32_t s : bscc) {
      sol.values[s] = avg;
      in_bscc.set(s);
    }
  }
  Equations eq;
  eq.matrix = &dtmc.matrix;
  eq.unknown = (~in_bscc).indices();
  if (!eq.unknown.empty()) {
    SolveOptions inner = opts;
    inner.sound = false;
    SolveStats st = solve_equations(eq, sol.values, inner);
    sol.stats.iterations += st.iterations;
    sol.stats.unverified = true;
    if (!st.converged) {
      sol.stats.converged = false;
      sol.stats.residual = std::max(sol.stats.residual, st.residual);
    }
  }
  sol.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

}  // namespace recur::solve
