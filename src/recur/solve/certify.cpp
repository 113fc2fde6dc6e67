// Certified bounds (see certify.h). Why x -/+ 4y works for the policy's own row: with r the
// residual of x (x = b + P x - r) and y = w + P y, w >= |r| + 1e-13 |x|,
//   b + P (x + 4y) = x + r + 4 (y - w) <= (x + 4y) - 3 w,
// a slack of 3w per state, far above the rounding of the check; likewise for x - 4y. For Max
// the upper bound must hold for every row, for Min the lower bound: rows that tie with the
// policy's row can break it, which the raising/lowering rounds repair (monotone, as in
// optimistic value iteration). A check passes at s if the computed value plus a rounding
// margin (row length + 3 units in the last place, relative) stays on the right side.
#include "recur/solve/certify.h"

#include <cmath>

namespace recur::solve {

namespace {

constexpr double kUnit = 1.2e-16;  // above 2^-53, the unit roundoff of double

// The Bellman value of s under `x` and the rounding margin of its computation.
double checked_value(const Equations& eq, uint32_t s, const std::vector<double>& x, bool above) {
  const model::SparseMatrix& m = *eq.matrix;
  uint64_t longest = 0;
  for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
    if (!eq.allowed || eq.allowed->test(r))
      longest = std::max<uint64_t>(longest, m.row_start[r + 1] - m.row_start[r]);
  double v = bellman(eq, s, x.data(), nullptr);
  double margin = static_cast<double>(longest + 3) * kUnit * std::fabs(v);
  return above ? v + margin : v - margin;
}

}  // namespace

bool verify_bound(const Equations& eq, std::vector<double>& bound, bool above, uint32_t rounds,
                  SolveStats& stats) {
  for (uint32_t k = 0; k < rounds; ++k) {
    bool moved = false;
    for (uint32_t s : eq.unknown) {
      double v = checked_value(eq, s, bound, above);
      if (!std::isfinite(v) && !std::isinf(bound[s])) return false;
      if (above ? v > bound[s] : v < bound[s]) {
        bound[s] = v;
        moved = true;
      }
    }
    ++stats.iterations;
    if (!moved) return true;
  }
  return false;
}

bool certify(const Equations& eq, const std::vector<double>& x, const std::vector<uint32_t>& rows,
             const PolicySolve& solve_policy, std::vector<double>& lower,
             std::vector<double>& upper, SolveStats& stats) {
  const model::SparseMatrix& m = *eq.matrix;
  std::vector<double> y(eq.unknown.size());
  for (size_t i = 0; i < eq.unknown.size(); ++i) {
    uint32_t s = eq.unknown[i], r = rows[s];
    double v = 0;
    if (eq.state_reward && !eq.state_reward->empty()) v += (*eq.state_reward)[s];
    if (eq.choice_reward && !eq.choice_reward->empty()) v += (*eq.choice_reward)[r];
    for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) v += m.vals[e] * x[m.cols[e]];
    if (!std::isfinite(v) || !std::isfinite(x[s])) return false;
    y[i] = std::fabs(v - x[s]) + 1e-13 * std::fabs(x[s]);
  }
  solve_policy(y);
  lower = x;
  upper = x;
  for (size_t i = 0; i < eq.unknown.size(); ++i) {
    if (!(y[i] >= 0) || !std::isfinite(y[i])) return false;
    uint32_t s = eq.unknown[i];
    lower[s] = x[s] - 4 * y[i];
    upper[s] = x[s] + 4 * y[i];
  }
  return verify_bound(eq, upper, true, 50, stats) && verify_bound(eq, lower, false, 50, stats);
}

}  // namespace recur::solve
