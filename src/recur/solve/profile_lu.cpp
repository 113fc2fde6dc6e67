// Profile LU of I - P (see profile_lu.h). Row i of L and column i of U are stored densely
// from first_[i] to i-1; first_[i] is the smallest index j <= i with A[i][j] != 0 or
// A[j][i] != 0 in the reordered matrix, so the factors fit (no fill outside the profile).
#include "recur/solve/profile_lu.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace recur::solve {

namespace {

// Reverse Cuthill-McKee order of the symmetrised graph of p: breadth first from a state of
// least degree in each connected part, neighbours by increasing degree, then reversed.
std::vector<uint32_t> rcm_order(const LocalMatrix& p) {
  uint32_t n = p.size();
  std::vector<uint32_t> deg(n, 0);
  for (uint32_t i = 0; i < n; ++i)
    for (uint64_t e = p.start[i]; e < p.start[i + 1]; ++e)
      if (p.col[e] != i) {
        ++deg[i];
        ++deg[p.col[e]];
      }
  std::vector<uint64_t> adj_start(n + 1, 0);
  for (uint32_t i = 0; i < n; ++i) adj_start[i + 1] = adj_start[i] + deg[i];
  std::vector<uint32_t> adj(adj_start[n]);
  std::vector<uint64_t> fill(adj_start.begin(), adj_start.end() - 1);
  for (uint32_t i = 0; i < n; ++i)
    for (uint64_t e = p.start[i]; e < p.start[i + 1]; ++e)
      if (uint32_t j = p.col[e]; j != i) {
        adj[fill[i]++] = j;
        adj[fill[j]++] = i;
      }
  std::vector<uint32_t> by_degree(n);
  for (uint32_t i = 0; i < n; ++i) by_degree[i] = i;
  std::stable_sort(by_degree.begin(), by_degree.end(),
                   [&](uint32_t a, uint32_t b) { return deg[a] < deg[b]; });
  std::vector<char> seen(n, 0);
  std::vector<uint32_t> order;
  order.reserve(n);
  for (uint32_t root : by_degree) {
    if (seen[root]) continue;
    seen[root] = 1;
    size_t head = order.size();
    order.push_back(root);
    for (; head < order.size(); ++head) {
      uint32_t v = order[head];
      size_t from = order.size();
      for (uint64_t e = adj_start[v]; e < adj_start[v + 1]; ++e)
        if (!seen[adj[e]]) {
          seen[adj[e]] = 1;
          order.push_back(adj[e]);
        }
      std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(from), order.end(),
                       [&](uint32_t a, uint32_t b) { return deg[a] < deg[b]; });
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

bool ProfileLU::factor(const LocalMatrix& p, size_t max_entries, double max_flops) {
  uint32_t n = p.size();
  perm_ = rcm_order(p);
  std::vector<uint32_t> inv(n);
  for (uint32_t i = 0; i < n; ++i) inv[perm_[i]] = i;
  first_.assign(n, 0);
  for (uint32_t i = 0; i < n; ++i) first_[i] = i;
  for (uint32_t li = 0; li < n; ++li)
    for (uint64_t e = p.start[li]; e < p.start[li + 1]; ++e) {
      uint32_t i = inv[li], j = inv[p.col[e]];
      if (j < i) first_[i] = std::min(first_[i], j);
      if (i < j) first_[j] = std::min(first_[j], i);
    }
  offset_.assign(n + 1, 0);
  double flops = 0;
  for (uint32_t i = 0; i < n; ++i) {
    uint64_t w = i - first_[i];
    offset_[i + 1] = offset_[i] + w;
    flops += static_cast<double>(w) * static_cast<double>(w);
  }
  if (offset_[n] > max_entries || flops > max_flops) return false;
  lower_.assign(offset_[n], 0.0);
  upper_.assign(offset_[n], 0.0);
  diag_.assign(n, 1.0);
  // A = I - P, scattered into the profile: L row i holds A[i][j], U column i holds A[j][i].
  for (uint32_t li = 0; li < n; ++li)
    for (uint64_t e = p.start[li]; e < p.start[li + 1]; ++e) {
      uint32_t i = inv[li], j = inv[p.col[e]];
      double a = -p.val[e];
      if (i == j)
        diag_[i] += a;
      else if (j < i)
        lower_[offset_[i] + (j - first_[i])] += a;
      else
        upper_[offset_[j] + (i - first_[j])] += a;
    }
  // Row i of L and column i of U hold entries fi..i-1 from offset_[i] on; pointers point at
  // the start of the stored part (never before it: that would be undefined behaviour).
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t fi = first_[i];
    double* li = lower_.data() + offset_[i];  // li[k - fi] = L[i][k]
    double* ui = upper_.data() + offset_[i];  // ui[k - fi] = U[k][i]
    for (uint32_t j = fi; j < i; ++j) {
      uint32_t fj = first_[j], k0 = std::max(fi, fj);
      const double* lj = lower_.data() + offset_[j];
      const double* uj = upper_.data() + offset_[j];
      double su = 0, sl = 0;
      for (uint32_t k = k0; k < j; ++k) {
        su += lj[k - fj] * ui[k - fi];
        sl += li[k - fi] * uj[k - fj];
      }
      ui[j - fi] -= su;
      li[j - fi] = (li[j - fi] - sl) / diag_[j];
    }
    double s = 0;
    for (uint32_t k = fi; k < i; ++k) s += li[k - fi] * ui[k - fi];
    diag_[i] -= s;
    if (!(diag_[i] > 0) || !std::isfinite(diag_[i])) return false;
  }
  work_.assign(n, 0.0);
  return true;
}

void ProfileLU::solve(std::vector<double>& b) const {
  uint32_t n = static_cast<uint32_t>(perm_.size());
  std::vector<double>& y = work_;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t fi = first_[i];
    const double* li = lower_.data() + offset_[i];
    double v = b[perm_[i]];
    for (uint32_t k = fi; k < i; ++k) v -= li[k - fi] * y[k];
    y[i] = v;
  }
  for (uint32_t i = n; i-- > 0;) {
    uint32_t fi = first_[i];
    const double* ui = upper_.data() + offset_[i];
    double xi = y[i] / diag_[i];
    y[i] = xi;
    for (uint32_t k = fi; k < i; ++k) y[k] -= ui[k - fi] * xi;
  }
  for (uint32_t i = 0; i < n; ++i) b[perm_[i]] = y[i];
}

}  // namespace recur::solve
