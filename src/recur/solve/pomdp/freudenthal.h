#pragma once
// Freudenthal triangulation of the probability simplex at resolution M (Lovejoy 1991), in the
// exact arithmetic of PRISM's POMDPModelChecker.getSubSimplexAndLambdas.
#include <cstdint>
#include <span>
#include <vector>

namespace recur::solve::pomdp {

/// The vertices of the sub-simplex containing a belief, with their barycentric weights.
/// Vertex v has weight lambda[v] and grid coordinates counts[v * n .. v * n + n) (integers
/// summing to M; the grid point is counts / M), where n is the belief's length.
struct SubSimplex {
  uint32_t n = 0;
  std::vector<double> lambda;
  std::vector<uint32_t> counts;
  uint32_t num_vertices() const { return static_cast<uint32_t>(lambda.size()); }
  std::span<const uint32_t> vertex(uint32_t v) const { return {counts.data() + size_t{v} * n, n}; }
};

/// Scratch space for sub_simplex(), reused between calls.
struct FreudenthalScratch {
  std::vector<double> x, d;
  std::vector<int64_t> v, q;
  std::vector<uint32_t> perm;
};

/// Triangulates belief `b` (probabilities in coordinate order; zero coordinates may be left
/// out, which does not change the result) at resolution `m` and keeps, as PRISM does, the
/// vertices whose weight is at least 1e-6, in PRISM's vertex order. PRISM rounds the
/// partial sums M * (b[i] + ... + b[n-1]) to 6 decimals first; so do we.
void sub_simplex(std::span<const double> b, uint32_t m, SubSimplex& out, FreudenthalScratch& s);

/// Number of grid points of a (k-1)-simplex at resolution m: C(m + k - 1, k - 1), saturating
/// at UINT64_MAX.
uint64_t num_grid_points(uint32_t k, uint32_t m);

}  // namespace recur::solve::pomdp
