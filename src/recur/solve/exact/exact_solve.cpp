#include "recur/solve/exact/exact_solve.h"

#include "recur/base/error.h"
#include "recur/solve/graph.h"

namespace recur::solve::exact {

namespace {

// Sum over row r of p(t) * x(t).
Rational row_dot(const ExactView& m, uint32_t r, const QVec& x) {
  const auto& mx = m.model.matrix;
  Rational v;
  for (uint64_t k = mx.row_start[r]; k < mx.row_start[r + 1]; ++k)
    v += m.exact.probs[k] * x[mx.cols[k]];
  return v;
}

bool better(const Rational& a, const Rational& b, Direction dir) {
  return dir == Direction::Max ? a > b : a < b;
}

// One Bellman step at every state: x'(s) = opt over rows (c_r + row_dot(r, x)); `keep`
// states keep their value of `x`.
QVec bellman(const ExactView& m, const QVec& x, const QVec* row_reward, const Bitset* keep,
             Direction dir) {
  const auto& mx = m.model.matrix;
  QVec out(x.size());
  for (uint32_t s = 0; s < mx.num_states(); ++s) {
    if (keep && keep->test(s)) {
      out[s] = x[s];
      continue;
    }
    bool first = true;
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
      Rational v = row_dot(m, r, x);
      if (row_reward) v += (*row_reward)[r];
      if (first || better(v, out[s], dir)) out[s] = std::move(v);
      first = false;
    }
  }
  return out;
}

// The values of the `unknown` states under policy `choice` (local indices), the others fixed
// at `fixed`: x = c + P x over the unknown states, solved exactly.
QVec evaluate(const ExactView& m, const Bitset& unknown, const std::vector<uint32_t>& ids,
              const std::vector<uint32_t>& index, const QVec& fixed, const QVec* row_reward,
              const std::vector<int32_t>& choice) {
  const auto& mx = m.model.matrix;
  std::vector<QRow> rows(ids.size());
  QVec b(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    uint32_t s = ids[i];
    uint32_t r = mx.first_row(s) + static_cast<uint32_t>(choice[s]);
    if (row_reward) b[i] = (*row_reward)[r];
    for (uint64_t k = mx.row_start[r]; k < mx.row_start[r + 1]; ++k) {
      uint32_t t = mx.cols[k];
      if (unknown.test(t))
        rows[i][index[t]] += m.exact.probs[k];
      else
        b[i] += m.exact.probs[k] * fixed[t];
    }
  }
  QVec y = solve_fixed_point(std::move(rows), std::move(b));
  QVec x = fixed;
  for (size_t i = 0; i < ids.size(); ++i) x[ids[i]] = std::move(y[i]);
  return x;
}

// Policy iteration over the unknown states from the proper policy `choice`; rows not in
// `allowed` (if given) are never chosen. Returns the values of all states.
QVec optimise(const ExactView& m, const Bitset& unknown, const QVec& fixed, const QVec* row_reward,
              Direction dir, std::vector<int32_t> choice, const Bitset* allowed) {
  const auto& mx = m.model.matrix;
  std::vector<uint32_t> ids, index(mx.num_states(), 0);
  for (uint32_t s = unknown.first(); s < unknown.size(); s = unknown.next(s + 1)) {
    index[s] = static_cast<uint32_t>(ids.size());
    ids.push_back(s);
  }
  // Each round strictly improves some state's value, so no policy repeats; the cap only
  // guards against a bug.
  for (int round = 0; round < 100000; ++round) {
    QVec x = evaluate(m, unknown, ids, index, fixed, row_reward, choice);
    bool changed = false;
    for (uint32_t s : ids) {
      if (mx.num_choices(s) < 2) continue;
      Rational best = x[s];
      for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
        if (allowed && !allowed->test(r)) continue;
        Rational v = row_dot(m, r, x);
        if (row_reward) v += (*row_reward)[r];
        if (better(v, best, dir)) {
          best = std::move(v);
          choice[s] = static_cast<int32_t>(r - mx.first_row(s));
          changed = true;
        }
      }
    }
    if (!changed) return x;
  }
  throw Error::internal("exact policy iteration did not terminate");
}

Bitset all_states(const model::Model& m) { return Bitset(m.num_states(), true); }

}  // namespace

QVec until(const ExactView& m, const Bitset& phi1, const Bitset& phi2, Direction dir) {
  const model::Model& md = m.model;
  const uint32_t n = md.num_states();
  Bitset no = prob0(md, phi1, phi2, dir);
  Bitset yes = prob1(md, phi1, phi2, dir);
  Bitset unknown = ~(no | yes);
  QVec fixed(n);
  for (uint32_t s = yes.first(); s < n; s = yes.next(s + 1)) fixed[s] = Rational(1);
  if (unknown.none()) return fixed;
  std::vector<int32_t> choice(n, 0);
  if (dir == Direction::Max && md.is_nondeterministic()) {
    // Start from a policy that reaches `yes` with positive probability from every unknown
    // state (Pmax > 0 there): its system is nonsingular, and strict improvements keep it so.
    attractor_choices(md, yes, unknown | yes, nullptr, choice);
  }
  // For Min every policy is proper on the unknown states: Pmin > 0 there, so no policy can
  // stay among them forever.
  return optimise(m, unknown, fixed, nullptr, dir, std::move(choice), nullptr);
}

QVec bounded_until(const ExactView& m, const Bitset& phi1, const Bitset& phi2, uint32_t k,
                   Direction dir, const QVec* from) {
  const uint32_t n = m.model.num_states();
  QVec x(n);
  if (from) {
    // Steps before the lower bound: through phi1 only (phi2 does not count yet).
    x = *from;
    for (uint32_t i = 0; i < k; ++i) {
      x = bellman(m, x, nullptr, nullptr, dir);
      for (uint32_t s = 0; s < n; ++s)
        if (!phi1.test(s)) x[s] = Rational();
    }
    return x;
  }
  for (uint32_t s = phi2.first(); s < n; s = phi2.next(s + 1)) x[s] = Rational(1);
  Bitset keep = phi2 | ~phi1;  // 1 in phi2, 0 outside phi1 (and not phi2)
  for (uint32_t i = 0; i < k; ++i) x = bellman(m, x, nullptr, &keep, dir);
  return x;
}

QVec next(const ExactView& m, const Bitset& phi, Direction dir) {
  const uint32_t n = m.model.num_states();
  QVec x(n);
  for (uint32_t s = phi.first(); s < n; s = phi.next(s + 1)) x[s] = Rational(1);
  return bellman(m, x, nullptr, nullptr, dir);
}

namespace {
// Per row: the state reward of its state plus the row's own reward.
QVec row_rewards(const model::Model& md, const QVec& state_rew, const QVec& choice_rew) {
  const auto& mx = md.matrix;
  QVec c(mx.num_rows());
  for (uint32_t s = 0; s < md.num_states(); ++s)
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
      if (!state_rew.empty()) c[r] = state_rew[s];
      if (!choice_rew.empty()) c[r] += choice_rew[r];
    }
  return c;
}
}  // namespace

Values reach_reward(const ExactView& m, const QVec& state_rew, const QVec& choice_rew,
                    const Bitset& target, Direction dir) {
  const model::Model& md = m.model;
  const auto& mx = md.matrix;
  const uint32_t n = md.num_states();
  for (const auto& v : state_rew)
    if (v.sign() < 0) throw Error::unsupported("negative rewards in exact mode");
  for (const auto& v : choice_rew)
    if (v.sign() < 0) throw Error::unsupported("negative rewards in exact mode");
  Bitset all = all_states(md);
  // Rmax: Infinity where some strategy misses the target (Pmin < 1); Rmin: where every
  // strategy may (Pmax < 1).
  std::vector<int32_t> choice(n, 0);
  Bitset finite = dir == Direction::Min && md.is_nondeterministic()
                      ? prob1e(md, all, target, &choice)
                      : prob1(md, all, target, Direction::Min);
  Values out;
  out.infinite = ~finite;
  out.value.assign(n, Rational());
  Bitset unknown = finite - target;
  if (unknown.none()) return out;
  // Rows that may leave the finite set are never chosen (they would give Infinity).
  Bitset allowed(mx.num_rows(), true);
  for (uint32_t s = unknown.first(); s < n; s = unknown.next(s + 1))
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r)
      for (uint32_t t : mx.row_cols(r))
        if (!finite.test(t)) allowed.reset(r);
  QVec c = row_rewards(md, state_rew, choice_rew);
  out.value = optimise(m, unknown, out.value, &c, dir, std::move(choice), &allowed);
  return out;
}

QVec cumulative_reward(const ExactView& m, const QVec& state_rew, const QVec& choice_rew,
                       uint32_t k, Direction dir) {
  QVec c = row_rewards(m.model, state_rew, choice_rew);
  QVec x(m.model.num_states());
  for (uint32_t i = 0; i < k; ++i) x = bellman(m, x, &c, nullptr, dir);
  return x;
}

QVec instantaneous_reward(const ExactView& m, const QVec& state_rew, uint32_t k, Direction dir) {
  QVec x = state_rew.empty() ? QVec(m.model.num_states()) : state_rew;
  for (uint32_t i = 0; i < k; ++i) x = bellman(m, x, nullptr, nullptr, dir);
  return x;
}

}  // namespace recur::solve::exact
