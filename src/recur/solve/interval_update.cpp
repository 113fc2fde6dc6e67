// The one-state update with bounds (see interval_update.h). Why the margins are enough: every
// number involved is non-negative (checked), so the computed row value v differs from the
// exact value of the same formula by a relative error of at most gamma_{k+8} (k products and
// additions of the sum, the reward's sum and its addition, 1 - self, the reciprocal and its
// product, the widening product and the subtraction of the slack; Higham, Accuracy and
// Stability of Numerical Algorithms, 3.1), below (k + 10) x 1.2e-16 less the rounding of
// that factor itself; underflow adds at most half the least subnormal per product, hence
// (k + 2) of them times 1 / (1 - self). As
// rounding is monotone and the exact formula is monotone in the successors' values, the
// widened values enclose the exact one. The single-state equation x = opt_r (a_r + p_r x) with
// every p_r < 1 has the unique solution opt_r a_r / (1 - p_r), so the bounds hold for the
// model's own fixed point.
//
// The slack: as certify.cpp (x -/+ 4y with y = w + P y, w >= 1e-13 |x|), the bounds also
// cover a perturbation of every equation by 1e-13 of its value, amplified by the conditioning
// 1 / (1 - self) and carried along the successors' bounds. The probabilities themselves are
// rounded (1 - p with p = 1e-13 is not 1 - p in a double), and an ill-conditioned state then
// shows a wide interval (a threshold near it is checked again exactly) rather than the exact
// value of the rounded model.
#include "recur/solve/interval_update.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace recur::solve {

namespace {

constexpr double kUnit = 1.2e-16;    // above 2^-53, the unit roundoff of double
constexpr double kSlack = 4e-13;     // 4 x 1e-13 relative, as certify.cpp (see above)
constexpr double kPureLoop = 1e-15;  // as the plain pass: 1 - self below it is a pure loop

inline bool better(Direction dir, double a, double b) {
  return dir == Direction::Max ? a > b : a < b;
}

}  // namespace

bool interval_update(const Equations& eq, uint32_t s, std::vector<double>& x,
                     std::vector<double>& lo, std::vector<double>& hi) {
  const model::SparseMatrix& m = *eq.matrix;
  const double* vals = m.vals.data();
  const uint32_t* cols = m.cols.data();
  const double sr = eq.state_reward && !eq.state_reward->empty() ? (*eq.state_reward)[s] : 0;
  const double* cr =
      eq.choice_reward && !eq.choice_reward->empty() ? eq.choice_reward->data() : nullptr;
  bool found = false;
  double bx = 0, bl = 0, bh = 0;
  for (uint32_t r = m.group_start[s], end = m.group_start[s + 1]; r < end; ++r) {
    if (eq.allowed && !eq.allowed->test(r)) continue;
    double self = 0, rx = 0, rl = 0, rh = 0;
    bool negative = false;
    uint32_t loops = 0;
    const uint64_t e0 = m.row_start[r], e1 = m.row_start[r + 1];
    for (uint64_t e = e0; e < e1; ++e) {
      const uint32_t t = cols[e];
      const double p = vals[e];
      if (t == s) {
        self += p;
        ++loops;
        continue;
      }
      negative |= !(p >= 0) || !(lo[t] >= 0);
      rx += p * x[t];
      rl += p * lo[t];
      rh += p * hi[t];
    }
    double rew = 0;
    rew += sr;
    if (cr) rew += cr[r];
    // Two loop entries would make 1 - self inexact (their sum rounds); built models merge them.
    if (negative || loops > 1 || !(rew >= 0) || !(self >= 0) || self >= 1.0 - kPureLoop)
      return false;
    // Without a loop (most rows) d = 1 and inv = 1 exactly: no division at all; x divides as
    // the plain pass does, the bounds multiply by the rounded reciprocal (two roundings).
    const double d = 1.0 - self;
    const double inv = loops ? 1.0 / d : 1.0;
    const auto k = static_cast<double>(e1 - e0);
    const double rel = (k + 10) * kUnit;
    const double abs = (k + 2) * std::numeric_limits<double>::denorm_min() * inv;
    const double qx = loops ? (rew + rx) / d : rew + rx;
    const double slack = kSlack * qx * inv;
    const double ql = std::max(0.0, (rew + rl) * inv * (1 - rel) - abs - slack);
    const double qh = (rew + rh) * inv * (1 + rel) + abs + slack;
    if (!found || better(eq.dir, qx, bx)) bx = qx;
    if (!found || better(eq.dir, ql, bl)) bl = ql;
    if (!found || better(eq.dir, qh, bh)) bh = qh;
    found = true;
  }
  if (!found) bx = bl = bh = sr;  // no allowed row: the state reward alone, as the plain pass
  if (!std::isfinite(bx) || !std::isfinite(bl) || !std::isfinite(bh)) return false;
  x[s] = bx;
  lo[s] = std::min(bl, bx);  // both stay sound; rounding cannot cross them, but be sure
  hi[s] = std::max(bh, bx);
  return true;
}

}  // namespace recur::solve
