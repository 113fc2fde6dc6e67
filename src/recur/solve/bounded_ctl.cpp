// Backward iteration on state sets: S_hi-lo = phi2, S_i = phi2 | (phi1 & pre(S_i+1)) gives
// phi1 U<=k phi2 after k steps (stopping early at a fixpoint); then lo steps of
// S = phi1 & pre(S) push it behind the lower bound, as PRISM's bounded until does with
// probabilities.
#include "recur/solve/bounded_ctl.h"

#include "recur/solve/graph.h"

namespace recur::solve {

namespace {

template <class Pre, class Unbounded>
Bitset bounded_until(const Bitset& phi1, const Bitset& phi2, uint32_t lo, uint32_t hi, Pre pre,
                     Unbounded unbounded) {
  Bitset s;
  if (hi == kUnbounded) {
    s = unbounded();
  } else {
    s = phi2;
    for (uint32_t k = 0; k < hi - lo; ++k) {
      Bitset next = phi2 | (phi1 & pre(s));
      if (next == s) break;  // a fixpoint: more steps change nothing
      s = std::move(next);
    }
  }
  for (uint32_t k = 0; k < lo; ++k) {
    Bitset next = phi1 & pre(s);
    if (next == s) break;
    s = std::move(next);
  }
  return s;
}

}  // namespace

Bitset exists_bounded_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
                            uint32_t lo, uint32_t hi) {
  return bounded_until(
      phi1, phi2, lo, hi, [&](const Bitset& s) { return exists_next(m, s); },
      [&] { return exists_until(m, phi1, phi2); });
}

Bitset forall_bounded_until(const model::Model& m, const Bitset& phi1, const Bitset& phi2,
                            uint32_t lo, uint32_t hi) {
  return bounded_until(
      phi1, phi2, lo, hi, [&](const Bitset& s) { return forall_next(m, s); },
      [&] { return forall_until(m, phi1, phi2); });
}

}  // namespace recur::solve
