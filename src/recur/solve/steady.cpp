// Steady-state analysis of DTMCs after PRISM's DTMCModelChecker.computeSteadyStateProbs:
// BSCCs by (iterative) Tarjan, the long-run average of each BSCC, and the probabilities of
// reaching the BSCCs. Rather than one reachability problem per BSCC, we solve one system:
// a BSCC state's value is its BSCC's long-run average, and a transient state's value is the
// expectation of its successors' values (transient states reach the BSCCs with probability
// 1, so the system has a unique solution); solve_equations certifies it.
//
// Sound mode (the default) certifies each BSCC's average through the regeneration form of
// the stationary distribution: for a reference state j of the BSCC B, let v_i be the
// expected number of visits to i between two visits to j (v_j = 1). On B \ {j},
//   v = b + Q^T v,   b_i = P(j, i),   Q = P restricted to B \ {j},
// and pi = v / sum(v). Q is substochastic and leaves towards j with probability 1 (B is
// irreducible), so I - Q^T is a nonsingular M-matrix: the profile LU (profile_lu.h) solves it
// without pivoting, and F(u) = b + Q^T u is monotone with a unique fixed point, so
// F(u) <= u proves u >= v and F(l) >= l proves l <= v, exactly as certify.h argues for
// reachability (the same x -/+ 4y construction and rounding margins). The average
// sum_i v_i f_i / sum_i v_i over the box [l, u] is then bounded by the linear-fractional
// optimum over the box (Dinkelbach's iteration, each bound verified with rounding margins);
// [min_B f, max_B f] is the fallback, which always holds. BSCCs too large for the LU get
// Gauss-Seidel (below) and an optimistic verification of v (guess u = (1 + delta) v, raise
// where F(u) > u, as guess_upper in equations.cpp does); should that fail, the fallback
// interval is reported (it is honest, if wide). The transient part is solved twice, with
// the BSCC averages at their lower and at their upper bounds (the values are monotone in
// them), unless every BSCC is exact.
//
// Plain mode (--plain-vi) uses Gauss-Seidel on pi_j = sum_{i != j} pi_i P(i,j) / (1 - P(j,j)),
// under-relaxed (each update moves 0.9 of the way) because the plain sweep can cycle on
// periodic BSCCs, and normalised after each sweep. Its values carry no bound.
#include "recur/solve/steady.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "recur/base/error.h"
#include "recur/solve/equations.h"
#include "recur/solve/policy_iteration.h"
#include "recur/solve/profile_lu.h"
#include "recur/solve/scc.h"

namespace recur::solve {

using model::Model;

namespace {

constexpr double kUnit = 1.2e-16;  // above 2^-53, the unit roundoff of double

// Incoming transitions of a BSCC in local indices (CSR by target), self-loops apart.
struct Incoming {
  std::vector<uint64_t> start;
  std::vector<uint32_t> from;
  std::vector<double> prob;
  std::vector<double> self;
};

Incoming incoming(const Model& dtmc, const std::vector<uint32_t>& states) {
  const model::SparseMatrix& mx = dtmc.matrix;
  uint32_t k = static_cast<uint32_t>(states.size());
  std::vector<uint32_t> local(mx.num_states(), kNoState);
  for (uint32_t i = 0; i < k; ++i) local[states[i]] = i;
  Incoming in;
  in.start.assign(size_t{k} + 1, 0);
  in.self.assign(k, 0.0);
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t r = mx.first_row(states[i]);
    for (uint32_t t : mx.row_cols(r)) {
      RECUR_REQUIRE(local[t] != kNoState, "stationary_distribution: states are not closed");
      if (local[t] != i) ++in.start[local[t] + 1];
    }
  }
  for (uint32_t i = 0; i < k; ++i) in.start[i + 1] += in.start[i];
  in.from.resize(in.start.back());
  in.prob.resize(in.start.back());
  std::vector<uint64_t> fill(in.start.begin(), in.start.end() - 1);
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t r = mx.first_row(states[i]);
    auto cols = mx.row_cols(r);
    auto vals = mx.row_vals(r);
    for (size_t e = 0; e < cols.size(); ++e) {
      uint32_t j = local[cols[e]];
      if (j == i) {
        in.self[i] += vals[e];
      } else {
        in.from[fill[j]] = i;
        in.prob[fill[j]++] = vals[e];
      }
    }
  }
  return in;
}

// Under-relaxed Gauss-Seidel for pi (see the file comment). Plain Gauss-Seidel (kRelax = 1)
// can cycle for ever on a periodic BSCC: on 0 -> 8 -> 9 -> 4 -> 0 with self-loops at 0, 9
// and 4 (the exact cross-check found it) every sweep maps one vector to the other of a pair.
constexpr double kRelax = 0.9;
std::vector<double> gauss_seidel(const Incoming& in, double tol, uint32_t max_iterations,
                                 SolveStats& st) {
  uint32_t k = static_cast<uint32_t>(in.self.size());
  std::vector<double> pi(k, 1.0 / k);
  st.converged = false;
  for (uint32_t it = 0; it < max_iterations; ++it) {
    double diff = 0, sum = 0;
    for (uint32_t j = 0; j < k; ++j) {
      double v = 0;
      for (uint64_t e = in.start[j]; e < in.start[j + 1]; ++e) v += pi[in.from[e]] * in.prob[e];
      v /= (1.0 - in.self[j]);
      v = pi[j] + kRelax * (v - pi[j]);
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
  return pi;
}

// The regeneration system v = b + Q^T v of a BSCC (file comment) in the local indices of
// the BSCC, the reference state j included as a row of its own that is fixed at 1.
struct Regeneration {
  uint32_t ref = 0;
  LocalMatrix qt;         // row a: the entries P(h, a) for h != ref (self-loop included)
  std::vector<double> b;  // b[a] = P(ref, a); b[ref] unused
};

Regeneration regeneration(const Incoming& in) {
  uint32_t k = static_cast<uint32_t>(in.self.size());
  Regeneration g;
  // The state with the most incoming transitions: a hub, visited often, keeps v moderate.
  uint64_t best = 0;
  for (uint32_t a = 0; a < k; ++a)
    if (in.start[a + 1] - in.start[a] > best) {
      best = in.start[a + 1] - in.start[a];
      g.ref = a;
    }
  g.b.assign(k, 0.0);
  g.qt.start.assign(1, 0);
  for (uint32_t a = 0; a < k; ++a) {
    if (a != g.ref) {
      if (in.self[a] > 0) {
        g.qt.col.push_back(a);
        g.qt.val.push_back(in.self[a]);
      }
      for (uint64_t e = in.start[a]; e < in.start[a + 1]; ++e) {
        if (in.from[e] == g.ref)
          g.b[a] += in.prob[e];
        else {
          g.qt.col.push_back(in.from[e]);
          g.qt.val.push_back(in.prob[e]);
        }
      }
    }
    g.qt.start.push_back(g.qt.col.size());
  }
  return g;
}

// F(u)[a] with its rounding margin (all terms are non-negative).
inline double apply(const Regeneration& g, uint32_t a, const std::vector<double>& u, double& margin) {
  double v = g.b[a];
  for (uint64_t e = g.qt.start[a]; e < g.qt.start[a + 1]; ++e) v += g.qt.val[e] * u[g.qt.col[e]];
  margin = static_cast<double>(g.qt.start[a + 1] - g.qt.start[a] + 3) * kUnit * std::fabs(v);
  return v;
}

// Raises `hi` (above) or lowers `lo` until F(hi) <= hi, resp. F(lo) >= lo, with margins.
bool verify(const Regeneration& g, std::vector<double>& u, bool above, uint32_t rounds,
            SolveStats& st) {
  uint32_t k = static_cast<uint32_t>(u.size());
  for (uint32_t round = 0; round < rounds; ++round) {
    bool moved = false;
    for (uint32_t a = 0; a < k; ++a) {
      if (a == g.ref) continue;
      double margin;
      double v = apply(g, a, u, margin);
      if (!std::isfinite(v)) return false;
      if (above && v + margin > u[a]) {
        u[a] = v + margin;
        moved = true;
      } else if (!above && v - margin < u[a]) {
        u[a] = std::max(0.0, v - margin);
        moved = true;
      }
    }
    ++st.iterations;
    if (!moved) return true;
  }
  return false;
}

// Certified bounds lo <= v <= hi of the regeneration vector (v[ref] = lo[ref] = hi[ref] = 1).
// Direct: a profile LU of I - Q^T, then x -/+ 4y as in certify.h. Otherwise Gauss-Seidel
// and an optimistic guess. False when neither verifies.
bool regeneration_bounds(const Incoming& in, const Regeneration& g, const SolveOptions& opts,
                         const DirectLimits& limits, std::vector<double>& v,
                         std::vector<double>& lo, std::vector<double>& hi, SolveStats& st) {
  uint32_t k = static_cast<uint32_t>(in.self.size());
  // The system without the reference row: drop it from the local matrix (its row is empty
  // and nothing points to it, so I - Q^T is the identity there: solving gives b[ref] back).
  ProfileLU lu;
  bool direct = lu.factor(g.qt, limits.max_entries, limits.max_flops);
  if (direct) {
    v = g.b;
    v[g.ref] = 0;
    lu.solve(v);
    v[g.ref] = 1;
    std::vector<double> y(k, 0.0);
    for (uint32_t a = 0; a < k; ++a) {
      if (a == g.ref) continue;
      double margin;
      double fa = apply(g, a, v, margin);
      if (!std::isfinite(fa) || !std::isfinite(v[a])) {
        direct = false;
        break;
      }
      y[a] = std::fabs(fa - v[a]) + 1e-13 * std::fabs(v[a]);
    }
    if (direct) {
      lu.solve(y);
      y[g.ref] = 0;
      lo = v;
      hi = v;
      for (uint32_t a = 0; a < k; ++a) {
        if (!(y[a] >= 0) || !std::isfinite(y[a])) direct = false;
        hi[a] = v[a] + 4 * y[a];
        lo[a] = std::max(0.0, v[a] - 4 * y[a]);
      }
      ++st.iterations;
      if (direct && verify(g, hi, true, 50, st) && verify(g, lo, false, 50, st)) return true;
    }
  }
  // Iterative: Gauss-Seidel, then v = pi / pi_ref and an optimistic verification.
  SolveStats gs;
  std::vector<double> pi = gauss_seidel(in, std::min(opts.epsilon, 1e-10) * 1e-2,
                                        opts.max_iterations, gs);
  st.iterations += gs.iterations;
  if (!(pi[g.ref] > 0)) return false;
  v.assign(k, 0.0);
  for (uint32_t a = 0; a < k; ++a) v[a] = pi[a] / pi[g.ref];
  v[g.ref] = 1;
  uint32_t budget = std::max<uint32_t>(100, gs.iterations);
  for (double delta = 1e-12; delta <= 1e-6; delta *= 100) {
    hi = v;
    for (uint32_t a = 0; a < k; ++a)
      if (a != g.ref) hi[a] = v[a] * (1 + delta) + 1e-300;
    if (!verify(g, hi, true, budget, st)) continue;
    lo = v;
    for (uint32_t a = 0; a < k; ++a)
      if (a != g.ref) lo[a] = v[a] * (1 - delta);
    // 0 is always a lower bound; the refinement (refine) closes the gap from it.
    if (!verify(g, lo, false, budget, st)) {
      lo.assign(k, 0.0);
      lo[g.ref] = 1;
    }
    return true;
  }
  return false;
}

// One in-place sweep of interval iteration on the regeneration system: lo <= v <= hi is kept
// (F is monotone and v = F(v), so F(lo) - margin <= v <= F(hi) + margin). Returns whether
// some bound moved.
bool refine_sweep(const Regeneration& g, std::vector<double>& lo, std::vector<double>& hi) {
  bool moved = false;
  for (uint32_t a = 0; a < lo.size(); ++a) {
    if (a == g.ref) continue;
    double m;
    double l = apply(g, a, lo, m) - m;
    if (l > lo[a]) {
      lo[a] = l;
      moved = true;
    }
    double h = apply(g, a, hi, m) + m;
    if (h < hi[a]) {
      hi[a] = h;
      moved = true;
    }
  }
  return moved;
}

// sum_i (choose(i) ? hi : lo)_i (f_i - lambda) is <= 0 (upper, pick hi where f > lambda) or
// >= 0 (!upper, pick lo where f > lambda), checked with a rounding margin.
bool ratio_check(const std::vector<double>& f, const std::vector<double>& lo,
                 const std::vector<double>& hi, double lambda, bool upper) {
  double sum = 0, abs = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    double d = f[i] - lambda;
    bool take_hi = upper ? d > 0 : d < 0;
    double t = (take_hi ? hi[i] : lo[i]) * d;
    sum += t;
    abs += std::fabs(t);
  }
  double margin = static_cast<double>(f.size() + 4) * 2 * kUnit * abs;
  return upper ? sum + margin <= 0 : sum - margin >= 0;
}

// The extreme ratio sum_i w_i f_i / sum_i w_i over lo <= w <= hi (Dinkelbach).
double dinkelbach(const std::vector<double>& f, const std::vector<double>& lo,
                  const std::vector<double>& hi, double start, bool upper) {
  double lambda = start;
  for (int it = 0; it < 20; ++it) {
    double num = 0, den = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      bool take_hi = upper ? f[i] > lambda : f[i] < lambda;
      double w = take_hi ? hi[i] : lo[i];
      num += w * f[i];
      den += w;
    }
    if (!(den > 0)) return start;
    double next = num / den;
    if (next == lambda) break;
    lambda = next;
  }
  return lambda;
}

// Certified enclosure [lower, upper] of the BSCC average of f, given lo <= v <= hi.
void average_bounds(const std::vector<double>& f, const std::vector<double>& v,
                    const std::vector<double>& lo, const std::vector<double>& hi, double& value,
                    double& lower, double& upper) {
  double fmin = *std::min_element(f.begin(), f.end());
  double fmax = *std::max_element(f.begin(), f.end());
  double num = 0, den = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    num += v[i] * f[i];
    den += v[i];
  }
  value = std::clamp(num / den, fmin, fmax);
  lower = fmin;
  upper = fmax;
  if (fmin == fmax) return;
  double scale = std::max(std::fabs(fmin), std::fabs(fmax));
  double u = dinkelbach(f, lo, hi, value, true);
  for (double slack = 4 * kUnit; slack < 1e-3; slack *= 16) {
    double cand = u + slack * scale;
    if (cand >= fmax) break;
    if (ratio_check(f, lo, hi, cand, true)) {
      upper = cand;
      break;
    }
  }
  double l = dinkelbach(f, lo, hi, value, false);
  for (double slack = 4 * kUnit; slack < 1e-3; slack *= 16) {
    double cand = l - slack * scale;
    if (cand <= fmin) break;
    if (ratio_check(f, lo, hi, cand, false)) {
      lower = cand;
      break;
    }
  }
  value = std::clamp(value, lower, upper);
}

}  // namespace

std::vector<double> stationary_distribution(const Model& dtmc, const std::vector<uint32_t>& states,
                                            const SolveOptions& opts, SolveStats* stats) {
  uint32_t k = static_cast<uint32_t>(states.size());
  if (stats) *stats = SolveStats{};
  if (k <= 1) return std::vector<double>(k, 1.0);
  Incoming in = incoming(dtmc, states);
  SolveStats st;
  std::vector<double> pi = gauss_seidel(in, std::min(opts.epsilon, 1e-10), opts.max_iterations, st);
  if (stats) *stats = st;
  return pi;
}

BsccAverage bscc_average(const Model& dtmc, const std::vector<uint32_t>& states,
                         const std::vector<double>& state_values, const SolveOptions& opts,
                         const DirectLimits& limits) {
  BsccAverage out;
  uint32_t k = static_cast<uint32_t>(states.size());
  RECUR_REQUIRE(k > 0, "bscc_average: empty BSCC");
  std::vector<double> f(k);
  for (uint32_t i = 0; i < k; ++i) f[i] = state_values[states[i]];
  double fmin = *std::min_element(f.begin(), f.end());
  double fmax = *std::max_element(f.begin(), f.end());
  if (k == 1 || fmin == fmax) {
    out.value = out.lower = out.upper = fmin;
    return out;
  }
  Incoming in = incoming(dtmc, states);
  std::vector<double> v, lo, hi;
  Regeneration g = regeneration(in);
  if (regeneration_bounds(in, g, opts, limits, v, lo, hi, out.stats)) {
    // Interval iteration on v until the average is within the requested precision.
    uint32_t sweeps = 0;
    while (true) {
      average_bounds(f, v, lo, hi, out.value, out.lower, out.upper);
      double half = std::max(out.upper - out.value, out.value - out.lower);
      if (half <= opts.epsilon * (opts.relative ? std::fabs(out.value) : 1.0)) break;
      bool moved = false;
      for (int i = 0; i < 16; ++i) moved = refine_sweep(g, lo, hi) || moved;
      sweeps += 16;
      out.stats.iterations += 16;
      if (!moved || sweeps >= opts.max_iterations) {
        out.stats.converged = false;
        out.stats.residual = half;
        break;
      }
      for (uint32_t a = 0; a < k; ++a) v[a] = lo[a] + (hi[a] - lo[a]) / 2;
    }
    return out;
  }
  // No verified regeneration vector: the Gauss-Seidel value and the interval that always
  // holds (a long-run average is a convex combination of the BSCC's values).
  SolveStats gs;
  std::vector<double> pi = gauss_seidel(in, std::min(opts.epsilon, 1e-10), opts.max_iterations, gs);
  out.stats.iterations += gs.iterations;
  out.stats.converged = gs.converged;
  out.stats.residual = gs.residual;
  double avg = 0;
  for (uint32_t i = 0; i < k; ++i) avg += pi[i] * f[i];
  out.value = std::clamp(avg, fmin, fmax);
  out.lower = fmin;
  out.upper = fmax;
  out.fallback = true;
  return out;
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
  // The certified path assumes non-negative values (as the sound reachability solvers do).
  bool sound = opts.sound;
  for (double v : state_values)
    if (!(v >= 0) || !std::isfinite(v)) sound = false;
  Solution sol;
  sol.values.assign(n, 0.0);
  std::vector<double> lo(n, 0.0), hi(n, 0.0);
  Bitset in_bscc(n);
  bool exact = true;
  for (const auto& bscc : bottom_sccs(dtmc.matrix)) {
    double avg, a_lo, a_hi;
    if (sound) {
      BsccAverage a = bscc_average(dtmc, bscc, state_values, opts);
      sol.stats.iterations += a.stats.iterations;
      if (!a.stats.converged) {
        sol.stats.converged = false;
        sol.stats.residual = std::max(sol.stats.residual, a.stats.residual);
      }
      if (a.fallback) {
        // Reported as a failure to converge, so that a warning goes with the wide interval.
        sol.stats.converged = false;
        sol.stats.residual = std::max(sol.stats.residual, (a.upper - a.lower) / 2);
      }
      avg = a.value;
      a_lo = a.lower;
      a_hi = a.upper;
    } else {
      SolveStats st;
      std::vector<double> pi = stationary_distribution(dtmc, bscc, opts, &st);
      sol.stats.iterations += st.iterations;
      if (!st.converged) {
        sol.stats.converged = false;
        sol.stats.residual = std::max(sol.stats.residual, st.residual);
      }
      avg = 0;
      for (size_t i = 0; i < bscc.size(); ++i) avg += pi[i] * state_values[bscc[i]];
      a_lo = a_hi = avg;
    }
    if (a_lo != a_hi) exact = false;
    for (uint32_t s : bscc) {
      sol.values[s] = avg;
      lo[s] = a_lo;
      hi[s] = a_hi;
      in_bscc.set(s);
    }
  }
  Equations eq;
  eq.matrix = &dtmc.matrix;
  eq.unknown = (~in_bscc).indices();
  SolveOptions inner = opts;
  inner.sound = sound;
  if (!sound) {
    sol.stats.unverified = true;
    if (!eq.unknown.empty()) {
      SolveStats st = solve_equations(eq, sol.values, inner);
      sol.stats.iterations += st.iterations;
      if (!st.converged) {
        sol.stats.converged = false;
        sol.stats.residual = std::max(sol.stats.residual, st.residual);
      }
    }
  } else if (exact || eq.unknown.empty()) {
    Enclosure enc;
    SolveStats st = solve_equations(eq, sol.values, inner, std::nullopt, &enc);
    sol.stats.iterations += st.iterations;
    if (!st.converged) {
      sol.stats.converged = false;
      sol.stats.residual = std::max(sol.stats.residual, st.residual);
    }
    for (uint32_t s : in_bscc.indices()) {
      enc.lower[s] = lo[s];
      enc.upper[s] = hi[s];
    }
    sol.lower = std::move(enc.lower);
    sol.upper = std::move(enc.upper);
  } else {
    // The values are monotone in the BSCC averages: solve at both ends.
    Enclosure enc_lo, enc_hi;
    std::vector<double> x_lo = lo, x_hi = hi;
    for (uint32_t s : eq.unknown) x_lo[s] = x_hi[s] = 0;
    for (auto [x, enc] : {std::pair{&x_lo, &enc_lo}, std::pair{&x_hi, &enc_hi}}) {
      SolveStats st = solve_equations(eq, *x, inner, std::nullopt, enc);
      sol.stats.iterations += st.iterations;
      if (!st.converged) {
        sol.stats.converged = false;
        sol.stats.residual = std::max(sol.stats.residual, st.residual);
      }
    }
    for (uint32_t s : eq.unknown) sol.values[s] = x_lo[s] + (x_hi[s] - x_lo[s]) / 2;
    sol.lower = std::move(enc_lo.lower);
    sol.upper = std::move(enc_hi.upper);
    for (uint32_t s : in_bscc.indices()) {
      sol.lower[s] = lo[s];
      sol.upper[s] = hi[s];
    }
    for (uint32_t s : eq.unknown) sol.values[s] = std::clamp(sol.values[s], sol.lower[s], sol.upper[s]);
  }
  sol.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

}  // namespace recur::solve
