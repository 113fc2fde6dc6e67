// Exact rational solves for tiny models (see exact_rational.h).
#include "unit/solve/exact_rational.h"

#include <stdexcept>

namespace recur::test::exact {

namespace {

// Solves A x = b exactly (A is n x n, row-major). Any nonzero pivot will do: in rationals
// there is no rounding to guard against. Throws if A is singular, which for the systems
// below would mean the qualitative precomputation left a state that cannot leave the
// unknown set, i.e. a bug in this reference.
std::vector<Q> solve(std::vector<Q> a, std::vector<Q> b) {
  size_t n = b.size();
  for (size_t c = 0; c < n; ++c) {
    size_t piv = c;
    while (piv < n && a[piv * n + c] == 0) ++piv;
    if (piv == n) throw std::logic_error("exact::solve: singular system");
    if (piv != c) {
      for (size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
      std::swap(b[c], b[piv]);
    }
    for (size_t r = 0; r < n; ++r) {
      if (r == c || a[r * n + c] == 0) continue;
      Q f = a[r * n + c] / a[c * n + c];
      for (size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (size_t i = 0; i < n; ++i) b[i] /= a[i * n + i];
  return b;
}

// Solves x(s) = const(s) + sum_t P(s,t) x(t) for s in `unknown` (the DTMC's first choices),
// with x(t) = fixed[t] for every other t. `const_of(s)` gives the constant term.
template <class ConstOf>
std::vector<Q> solve_on(const Mdp& dtmc, const std::vector<uint32_t>& unknown, std::vector<Q> fixed,
                        ConstOf const_of) {
  uint32_t n = dtmc.num_states();
  std::vector<int64_t> index(n, -1);
  for (size_t i = 0; i < unknown.size(); ++i) index[unknown[i]] = static_cast<int64_t>(i);
  size_t u = unknown.size();
  std::vector<Q> a(u * u), b(u);
  for (size_t i = 0; i < u; ++i) {
    uint32_t s = unknown[i];
    a[i * u + i] = 1;
    b[i] = const_of(s);
    for (const auto& [t, p] : dtmc.choices[s][0].dist) {
      if (index[t] >= 0)
        a[i * u + static_cast<size_t>(index[t])] -= p;
      else
        b[i] += p * fixed[t];
    }
  }
  std::vector<Q> x = solve(std::move(a), std::move(b));
  for (size_t i = 0; i < u; ++i) fixed[unknown[i]] = x[i];
  return fixed;
}

// R[F target] of a DTMC given its exact P(F target) per state.
std::vector<Reward> rewards_given(const Mdp& dtmc, const Bitset& target,
                                  const std::vector<Q>& prob) {
  uint32_t n = dtmc.num_states();
  std::vector<Reward> out(n);
  std::vector<uint32_t> finite;
  for (uint32_t s = 0; s < n; ++s) {
    if (target.test(s)) continue;
    if (prob[s] == 1)
      finite.push_back(s);
    else
      out[s].infinite = true;
  }
  // A state with P = 1 moves only to states with P = 1, so the system closes over
  // `finite` and the target (fixed at 0); it is nonsingular since the target is reached.
  std::vector<Q> x = solve_on(dtmc, finite, std::vector<Q>(n), [&](uint32_t s) {
    return Q(dtmc.state_reward[s] + dtmc.choices[s][0].reward);
  });
  for (uint32_t s : finite) out[s].value = x[s];
  return out;
}

}  // namespace

Mdp induced(const Mdp& m, const std::vector<uint32_t>& policy) {
  Mdp d;
  d.state_reward = m.state_reward;
  d.choices.resize(m.num_states());
  for (uint32_t s = 0; s < m.num_states(); ++s) d.choices[s] = {m.choices[s].at(policy[s])};
  return d;
}

std::vector<Q> until(const Mdp& dtmc, const Bitset& phi1, const Bitset& target) {
  uint32_t n = dtmc.num_states();
  // States with a path to the target through phi1 (a least fixed point over the support).
  std::vector<bool> can(n);
  for (uint32_t s = 0; s < n; ++s) can[s] = target.test(s);
  for (bool grew = true; grew;) {
    grew = false;
    for (uint32_t s = 0; s < n; ++s) {
      if (can[s] || !phi1.test(s)) continue;
      for (const auto& [t, p] : dtmc.choices[s][0].dist)
        if (can[t]) {
          can[s] = grew = true;
          break;
        }
    }
  }
  // The others are exactly 0; from every unknown state the target is reachable, so
  // I - P restricted to the unknown states is nonsingular.
  std::vector<Q> fixed(n);
  std::vector<uint32_t> unknown;
  for (uint32_t s = 0; s < n; ++s) {
    if (target.test(s))
      fixed[s] = 1;
    else if (can[s])
      unknown.push_back(s);
  }
  return solve_on(dtmc, unknown, std::move(fixed), [](uint32_t) { return Q(0); });
}

std::vector<Reward> reach_reward(const Mdp& dtmc, const Bitset& target) {
  return rewards_given(dtmc, target, until(dtmc, Bitset(dtmc.num_states(), true), target));
}

std::vector<Q> bounded_until(const Mdp& m, const Bitset& phi1, const Bitset& target, uint32_t k,
                             bool max) {
  uint32_t n = m.num_states();
  std::vector<Q> x(n), y(n);
  for (uint32_t s = 0; s < n; ++s) x[s] = target.test(s) ? 1 : 0;
  for (uint32_t i = 0; i < k; ++i) {
    for (uint32_t s = 0; s < n; ++s) {
      if (target.test(s) || !phi1.test(s)) {
        y[s] = x[s];
        continue;
      }
      bool first = true;
      for (const Choice& c : m.choices[s]) {
        Q v = 0;
        for (const auto& [t, p] : c.dist) v += p * x[t];
        if (first || (max ? v > y[s] : v < y[s])) y[s] = v;
        first = false;
      }
    }
    x.swap(y);
  }
  return x;
}

uint64_t num_policies(const Mdp& m) {
  uint64_t k = 1;
  for (const auto& cs : m.choices) k *= cs.size();
  return k;
}

Optima optima(const Mdp& m, const Bitset& target) {
  uint32_t n = m.num_states();
  Bitset all(n, true);
  Optima o;
  o.pmin.assign(n, Q(1));
  o.pmax.assign(n, Q(0));
  o.rmin.assign(n, Reward{true, 0});  // +infinity until a policy reaches the target surely
  o.rmax.assign(n, Reward{false, 0});
  std::vector<uint32_t> policy(n, 0);
  for (;;) {
    Mdp d = induced(m, policy);
    std::vector<Q> p = until(d, all, target);
    std::vector<Reward> r = rewards_given(d, target, p);
    for (uint32_t s = 0; s < n; ++s) {
      if (p[s] < o.pmin[s]) o.pmin[s] = p[s];
      if (p[s] > o.pmax[s]) o.pmax[s] = p[s];
      // r[s] is infinite exactly when this policy misses the target with positive
      // probability: such a policy does not count for Rmin and makes Rmax infinite.
      if (!r[s].infinite && (o.rmin[s].infinite || r[s].value < o.rmin[s].value)) o.rmin[s] = r[s];
      if (!o.rmax[s].infinite && (r[s].infinite || r[s].value > o.rmax[s].value)) o.rmax[s] = r[s];
    }
    // Next policy, counting in mixed radix over the states' choice counts.
    uint32_t s = 0;
    while (s < n && ++policy[s] == m.choices[s].size()) policy[s++] = 0;
    if (s == n) break;
  }
  return o;
}

std::vector<Q> steady_state(const Mdp& dtmc, const std::vector<Q>& f) {
  uint32_t n = dtmc.num_states();
  // reach[s * n + t]: t is reachable from s (reflexive), by Warshall's closure.
  std::vector<char> reach(size_t{n} * n, 0);
  for (uint32_t s = 0; s < n; ++s) {
    reach[size_t{s} * n + s] = 1;
    for (const auto& [t, p] : dtmc.choices[s][0].dist)
      if (p != 0) reach[size_t{s} * n + t] = 1;
  }
  for (uint32_t k = 0; k < n; ++k)
    for (uint32_t s = 0; s < n; ++s)
      if (reach[size_t{s} * n + k])
        for (uint32_t t = 0; t < n; ++t)
          if (reach[size_t{k} * n + t]) reach[size_t{s} * n + t] = 1;
  // s is in a BSCC iff every state it reaches reaches it back.
  std::vector<int64_t> bscc(n, -1);
  std::vector<std::vector<uint32_t>> members;
  for (uint32_t s = 0; s < n; ++s) {
    bool bottom = true;
    for (uint32_t t = 0; t < n; ++t)
      if (reach[size_t{s} * n + t] && !reach[size_t{t} * n + s]) bottom = false;
    if (!bottom || bscc[s] >= 0) continue;
    members.emplace_back();
    for (uint32_t t = 0; t < n; ++t)
      if (reach[size_t{s} * n + t]) {
        bscc[t] = static_cast<int64_t>(members.size() - 1);
        members.back().push_back(t);
      }
  }
  std::vector<Q> value(n);
  for (const auto& b : members) {
    size_t k = b.size();
    std::vector<int64_t> index(n, -1);
    for (size_t i = 0; i < k; ++i) index[b[i]] = static_cast<int64_t>(i);
    // Row j of the system: sum_i pi_i P(i, j) - pi_j = 0; the last row is sum pi = 1.
    std::vector<Q> a(k * k), rhs(k);
    for (size_t i = 0; i < k; ++i) {
      a[i * k + i] -= 1;
      for (const auto& [t, p] : dtmc.choices[b[i]][0].dist)
        a[static_cast<size_t>(index[t]) * k + i] += p;
    }
    for (size_t i = 0; i < k; ++i) a[(k - 1) * k + i] = 1;
    rhs[k - 1] = 1;
    std::vector<Q> pi = solve(std::move(a), std::move(rhs));
    Q avg = 0;
    for (size_t i = 0; i < k; ++i) avg += pi[i] * f[b[i]];
    for (uint32_t t : b) value[t] = avg;
  }
  std::vector<uint32_t> transient;
  for (uint32_t s = 0; s < n; ++s)
    if (bscc[s] < 0) transient.push_back(s);
  if (transient.empty()) return value;
  return solve_on(dtmc, transient, std::move(value), [](uint32_t) { return Q(0); });
}

}  // namespace recur::test::exact
