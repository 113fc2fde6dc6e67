// Freudenthal triangulation (Lovejoy 1991, "Computationally feasible bounds for partially
// observed Markov decision processes", and Freudenthal 1942). A belief b over n coordinates
// is mapped to x_i = M * (b_i + ... + b_{n-1}); with v = floor(x) and d = x - v, the sorted
// order of d (descending) names the n vertices v, v + e_p0, v + e_p0 + e_p1, ... of the
// sub-simplex holding b, and the gaps between consecutive sorted d are the barycentric
// weights. Vertex q maps back to the grid point (q_i - q_{i+1}) / M. The rounding of x to
// six decimals, the order of ties and the 1e-6 weight cut-off follow PRISM's code, so the
// interpolated values agree with PRISM's to the last few bits.
#include "recur/solve/pomdp/freudenthal.h"

#include <algorithm>
#include <cmath>

namespace recur::solve::pomdp {

void sub_simplex(std::span<const double> b, uint32_t m, SubSimplex& out, FreudenthalScratch& s) {
  const uint32_t n = static_cast<uint32_t>(b.size());
  const double mm = static_cast<double>(m);
  s.x.assign(n, 0.0);
  s.d.assign(n, 0.0);
  s.v.assign(n, 0);
  s.perm.assign(n, 0);
  // Partial sums accumulated front to back from index i, as PRISM does.
  for (uint32_t i = 0; i < n; ++i) {
    double xi = 0;
    for (uint32_t j = i; j < n; ++j) xi += mm * b[j];
    xi = std::floor(xi * 1e6 + 0.5) / 1e6;  // Java's Math.round(x * 1e6) / 1e6
    s.x[i] = xi;
    s.v[i] = static_cast<int64_t>(std::floor(xi));
    s.d[i] = xi - static_cast<double>(s.v[i]);
  }
  // PRISM's permutation: non-zero d first, stably sorted descending; then the zeros in
  // increasing index order.
  uint32_t nonzero = 0;
  for (uint32_t i = 0; i < n; ++i)
    if (s.d[i] != 0.0) s.perm[nonzero++] = i;
  uint32_t z = nonzero;
  for (uint32_t i = 0; i < n; ++i)
    if (s.d[i] == 0.0) s.perm[z++] = i;
  for (uint32_t i = 1; i < nonzero; ++i) {  // stable insertion sort, descending
    uint32_t p = s.perm[i];
    uint32_t j = i;
    while (j > 0 && s.d[s.perm[j - 1]] < s.d[p]) {
      s.perm[j] = s.perm[j - 1];
      --j;
    }
    s.perm[j] = p;
  }
  // Weights: lambda_j = d[p_{j-1}] - d[p_j] for j >= 1, lambda_0 = 1 - sum.
  out.n = n;
  out.lambda.clear();
  out.counts.clear();
  double sum = 0;
  for (uint32_t j = 1; j < n; ++j) sum += s.d[s.perm[j - 1]] - s.d[s.perm[j]];
  s.q.assign(s.v.begin(), s.v.end());
  for (uint32_t j = 0; j < n; ++j) {
    if (j > 0) s.q[s.perm[j - 1]] += 1;
    double lambda = j == 0 ? 1 - sum : s.d[s.perm[j - 1]] - s.d[s.perm[j]];
    if (!(lambda >= 1e-6)) continue;
    out.lambda.push_back(lambda);
    for (uint32_t i = 0; i < n; ++i) {
      int64_t c = i + 1 < n ? s.q[i] - s.q[i + 1] : s.q[i];
      out.counts.push_back(static_cast<uint32_t>(c));
    }
  }
}

uint64_t num_grid_points(uint32_t k, uint32_t m) {
  if (k == 0) return 0;
  // C(m + k - 1, min(m, k - 1)) by the multiplicative formula, saturating.
  uint64_t r = std::min<uint64_t>(m, k - 1);
  uint64_t top = uint64_t{m} + k - 1;
  unsigned __int128 c = 1;
  for (uint64_t i = 1; i <= r; ++i) {
    c = c * (top - r + i) / i;
    if (c > UINT64_MAX) return UINT64_MAX;
  }
  return static_cast<uint64_t>(c);
}

}  // namespace recur::solve::pomdp
