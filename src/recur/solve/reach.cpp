// Probabilistic reachability after PRISM's explicit engine (MDPModelChecker and
// DTMCModelChecker: computeReachProbs, computeBoundedReachProbs, computeRestrictedNext;
// ProbModelChecker.checkProbBoundedUntil for lower step bounds).
//
// Unbounded until: the no-states (prob0A for DTMC/Pmax, prob0E for Pmin) get 0 and the
// yes-states (prob1A for DTMC/Pmin, prob1E for Pmax) get 1; the maybe-states are solved by
// solve_equations. For sound Pmax the maximal end components among maybe-states are
// collapsed first (Haddad & Monmege 2014, Baier et al. 2017), since inside an end component
// the upper iteration from 1 would never come down; Pmin and DTMCs need no quotient, because
// after prob0E (resp. prob0) the maybe-states contain no end component.
//
// Strategies: for Pmax, yes-states use the prob1E attractor choices and maybe-states a
// near-optimal choice that moves towards the yes-states; for Pmin, no-states use the prob0E
// choices and maybe-states the argmin.
#include "recur/solve/reach.h"

#include <chrono>

#include "recur/base/error.h"
#include "recur/base/huge_vector.h"
#include "recur/solve/equations.h"
#include "recur/solve/graph.h"
#include "recur/solve/quotient.h"
#include "recur/solve/scc.h"

namespace recur::solve {

using model::Model;

std::vector<int32_t> default_choices(const Model& m) {
  std::vector<int32_t> c(m.num_states(), -1);
  for (uint32_t s = 0; s < m.num_states(); ++s)
    if (m.matrix.num_choices(s) > 0) c[s] = 0;
  return c;
}

namespace {

void require_sizes(const Model& m, const Bitset& a, const char* what) {
  RECUR_REQUIRE(a.size() == m.num_states(), std::string(what) + " has " + std::to_string(a.size()) +
                                                " bits for " + std::to_string(m.num_states()) +
                                                " states");
}

std::vector<uint32_t> list(const Bitset& b) { return b.indices(); }

double elapsed(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Solves the maybe-states of a Pmax problem on the MEC quotient (sound mode).
SolveStats solve_pmax_quotient(const Model& m, const Bitset& maybe, std::vector<double>& x,
                               const SolveOptions& opts, Enclosure& bounds) {
  Bitset internal;
  Components ecs = maximal_end_components(m.matrix, maybe, nullptr, &internal);
  Equations eq;
  eq.dir = Direction::Max;
  eq.known_positive = true;  // prob0A took out every state of Pmax = 0
  if (ecs.count == 0) {
    eq.matrix = &m.matrix;
    eq.unknown = list(maybe);
    return solve_equations(eq, x, opts, 1.0, &bounds);
  }
  Quotient q = collapse(m.matrix, ecs, internal, maybe, nullptr, nullptr);
  uint32_t qn = q.matrix.num_states();
  std::vector<double> xq(qn, 0.0);
  Bitset maybe_q(qn);
  for (uint32_t s = 0; s < m.num_states(); ++s) {
    if (maybe.test(s))
      maybe_q.set(q.state_of[s]);
    else
      xq[q.state_of[s]] = x[s];
  }
  eq.matrix = &q.matrix;
  eq.unknown = list(maybe_q);
  Enclosure bq;
  SolveStats stats = solve_equations(eq, xq, opts, 1.0, &bq);
  bounds = {x, x};
  for (uint32_t s = maybe.first(); s < m.num_states(); s = maybe.next(s + 1)) {
    x[s] = xq[q.state_of[s]];
    bounds.lower[s] = bq.lower[q.state_of[s]];
    bounds.upper[s] = bq.upper[q.state_of[s]];
  }
  return stats;
}

}  // namespace

Solution next(const Model& m, const Bitset& phi, Direction dir) {
  require_sizes(m, phi, "next: phi");
  uint32_t n = m.num_states();
  std::vector<double> ind(n, 0.0);
  for (uint32_t s = phi.first(); s < n; s = phi.next(s + 1)) ind[s] = 1.0;
  Equations eq;
  eq.matrix = &m.matrix;
  eq.dir = dir;
  Solution sol;
  sol.values.resize(n);
  sol.choices = default_choices(m);
  for (uint32_t s = 0; s < n; ++s) {
    uint32_t r = kNoState;
    sol.values[s] = bellman(eq, s, ind.data(), &r);
    if (r != kNoState) sol.choices[s] = static_cast<int32_t>(r - m.matrix.first_row(s));
  }
  sol.stats.iterations = 1;
  return sol;
}

Solution until(const Model& m, const Bitset& phi1, const Bitset& phi2, Direction dir,
               const SolveOptions& opts) {
  auto t0 = std::chrono::steady_clock::now();
  require_sizes(m, phi1, "until: phi1");
  require_sizes(m, phi2, "until: phi2");
  uint32_t n = m.num_states();
  bool nondet = m.is_nondeterministic();
  Solution sol;
  // Choices only when asked for: a vector per state is 10 MB on a 2.5M-state DTMC.
  std::vector<int32_t> choices;
  if (opts.produce_choices) choices = default_choices(m);
  std::vector<int32_t>* record = opts.produce_choices && nondet ? &choices : nullptr;
  Bitset no, yes;
  {
    // One backward graph for both precomputations (on rabin N=5 it is 1.1 GB).
    const Predecessors pre = predecessors(m.matrix);
    if (!nondet) {
      // prob1a(phi1, phi2) is the complement of the states reaching prob0 through phi1 \ phi2;
      // for a DTMC prob0E is prob0A, which is computed already.
      no = prob0a(m, phi1, phi2, &pre);
      yes = ~backward_reachable(m, phi1 - phi2, no, &pre);
    } else if (dir == Direction::Max) {
      no = prob0a(m, phi1, phi2, &pre);
      const Bitset can_reach = ~no;
      yes = prob1e(m, phi1, phi2, record, &pre, &can_reach);
    } else {
      no = prob0e(m, phi1, phi2, record, &pre);
      yes = prob1a(m, phi1, phi2, &pre);
    }
  }
  assign_huge(sol.values, n, 0.0);
  for (uint32_t s = yes.first(); s < n; s = yes.next(s + 1)) sol.values[s] = 1.0;
  Bitset maybe = ~(no | yes);

  Equations eq;
  eq.matrix = &m.matrix;
  eq.unknown = list(maybe);
  eq.dir = nondet ? dir : Direction::Max;
  eq.known_positive = true;  // the no-states hold every state of value 0
  // The solvers fill `bounds` (2 vectors per state) themselves; a copy made here first would
  // sit beside theirs at the peak.
  Enclosure bounds;
  if (eq.unknown.empty()) {
    // Copies on huge pages: on rabin N=5 (27M states, all decided) two plain copies cost a
    // page fault per 4 KiB, 0.9 s of the check.
    if (opts.sound) bounds = {huge_copy(sol.values), huge_copy(sol.values)};
  } else {
    if (opts.sound && nondet && dir == Direction::Max) {
      sol.stats = solve_pmax_quotient(m, maybe, sol.values, opts, bounds);
    } else {
      std::optional<double> upper;
      if (opts.sound) upper = 1.0;
      sol.stats = solve_equations(eq, sol.values, opts, upper, &bounds);
    }
    if (opts.produce_choices && nondet)
      choose(eq, sol.values, 2 * opts.epsilon, opts.relative,
             dir == Direction::Max ? &yes : nullptr, choices);
  }
  if (opts.sound) {
    sol.lower = std::move(bounds.lower);
    sol.upper = std::move(bounds.upper);
  }
  if (opts.produce_choices) sol.choices = std::move(choices);
  sol.stats.seconds = elapsed(t0);
  return sol;
}

Solution bounded_until(const Model& m, const Bitset& phi1, const Bitset& phi2, uint32_t lo,
                       uint32_t hi, Direction dir, const SolveOptions& opts) {
  if (hi != kUnbounded && hi < lo)
    throw Error::usage("bounded until: empty step interval [" + std::to_string(lo) + "," +
                       std::to_string(hi) + "]");
  auto t0 = std::chrono::steady_clock::now();
  uint32_t n = m.num_states();
  Solution sol;
  std::vector<int32_t> choices = default_choices(m);
  Equations eq;
  eq.matrix = &m.matrix;
  eq.dir = m.is_nondeterministic() ? dir : Direction::Max;
  uint32_t steps = 0;
  bool converged = true;
  double residual = 0;

  // One synchronous step over eq.unknown, recording the choices.
  auto step = [&](std::vector<double>& x, std::vector<double>& y) {
    for (uint32_t s : eq.unknown) {
      uint32_t r = kNoState;
      y[s] = bellman(eq, s, x.data(), &r);
      if (r != kNoState) choices[s] = static_cast<int32_t>(r - m.matrix.first_row(s));
    }
    x.swap(y);
    ++steps;
  };

  if (hi == kUnbounded) {
    SolveOptions inner = opts;
    inner.produce_choices = opts.produce_choices && lo == 0;
    sol = until(m, phi1, phi2, dir, inner);
    if (lo == 0) return sol;
    steps = sol.stats.iterations;
    converged = sol.stats.converged;
    residual = sol.stats.residual;
  } else {
    sol.values.assign(n, 0.0);
    for (uint32_t s = phi2.first(); s < n; s = phi2.next(s + 1)) sol.values[s] = 1.0;
    eq.unknown = list(phi1 - phi2);
    std::vector<double> y = sol.values;
    for (uint32_t i = 0; i < hi - lo; ++i) step(sol.values, y);
  }
  if (lo > 0) {
    // Restricted next steps: outside phi1 the probability is 0.
    eq.unknown = list(phi1);
    std::vector<double> y(n, 0.0);
    for (uint32_t i = 0; i < lo; ++i) {
      step(sol.values, y);
      std::fill(y.begin(), y.end(), 0.0);
    }
    // The certified bounds of the unbounded part go through the same (monotone) steps.
    for (std::vector<double>* b : {&sol.lower, &sol.upper}) {
      if (b->empty()) continue;
      for (uint32_t i = 0; i < lo; ++i) {
        std::vector<double> z(n, 0.0);
        for (uint32_t s : eq.unknown) z[s] = bellman(eq, s, b->data(), nullptr);
        b->swap(z);
      }
    }
  }
  sol.stats.iterations = steps;
  sol.stats.converged = converged;
  sol.stats.residual = residual;
  if (opts.produce_choices) sol.choices = std::move(choices);
  sol.stats.seconds = elapsed(t0);
  return sol;
}

}  // namespace recur::solve
