// Policy iteration (Howard 1960) for the Bellman equations of equations.h. The start policy
// moves one breadth-first layer closer to the known states in every state, so it leaves the
// unknown states with probability 1 (it is proper); improvement keeps it proper for the
// problems solved here (every improper policy earns infinity for Min, none exists for Max).
// A row replaces the current one only if it is better by a relative 1e-12, so rounding cannot
// make the iteration cycle.
#include "recur/solve/policy_iteration.h"

#include <cmath>

#include "recur/base/huge_vector.h"
#include "recur/solve/graph.h"

namespace recur::solve {

namespace {

constexpr double kImprove = 1e-12;

// The start policy: an attractor of the known states over the allowed rows.
bool attractor_policy(const Equations& eq, const std::vector<uint32_t>& local,
                      std::vector<uint32_t>& rows) {
  const model::SparseMatrix& m = *eq.matrix;
  Predecessors pre = predecessors(m);
  std::vector<char> done(m.num_states(), 1);
  for (uint32_t s : eq.unknown) done[s] = 0;
  std::vector<uint32_t> queue;
  for (uint32_t s = 0; s < m.num_states(); ++s)
    if (done[s]) queue.push_back(s);
  size_t found = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    uint32_t t = queue[head];
    for (uint64_t e = pre.start[t]; e < pre.start[t + 1]; ++e) {
      uint32_t r = pre.row[e];
      uint32_t s = pre.owner(r);
      if (done[s] || (eq.allowed && !eq.allowed->test(r))) continue;
      done[s] = 1;
      rows[s] = r;
      queue.push_back(s);
      ++found;
    }
  }
  (void)local;
  return found == eq.unknown.size();
}

double row_value(const Equations& eq, uint32_t s, uint32_t r, const std::vector<double>& x) {
  const model::SparseMatrix& m = *eq.matrix;
  double v = 0;
  if (eq.state_reward && !eq.state_reward->empty()) v += (*eq.state_reward)[s];
  if (eq.choice_reward && !eq.choice_reward->empty()) v += (*eq.choice_reward)[r];
  for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e) v += m.vals[e] * x[m.cols[e]];
  return v;
}

}  // namespace

LocalMatrix policy_matrix(const Equations& eq, const std::vector<uint32_t>& rows,
                          const std::vector<uint32_t>& local) {
  const model::SparseMatrix& m = *eq.matrix;
  LocalMatrix p;
  p.start.reserve(eq.unknown.size() + 1);
  for (uint32_t i = 0; i < eq.unknown.size(); ++i) {
    uint32_t r = rows[i];
    for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
      if (uint32_t t = local[m.cols[e]]; t != kNoState) {
        p.col.push_back(t);
        p.val.push_back(m.vals[e]);
      }
    p.start.push_back(p.col.size());
  }
  return p;
}

namespace {

// Policy iteration from a proper start policy in `rows` (rows[i]: the row of eq.unknown[i]):
// evaluate the policy exactly (LU
// of its matrix over the unknowns, `local` mapping states to their index or kNoState),
// then improve it; both entry points share this loop and differ only in the start.
bool iterate_policies(const Equations& eq, std::vector<double>& x, std::vector<uint32_t>& rows,
                      const std::vector<uint32_t>& local, ProfileLU& lu, const DirectLimits& limits,
                      SolveStats& stats) {
  const model::SparseMatrix& m = *eq.matrix;
  std::vector<double> b(eq.unknown.size());
  for (uint32_t round = 0; round < limits.max_policies; ++round) {
    ++stats.iterations;
    if (!lu.factor(policy_matrix(eq, rows, local), limits.max_entries, limits.max_flops))
      return false;
    // b = rewards of the chosen rows + their probability mass into the known states.
    for (uint32_t i = 0; i < eq.unknown.size(); ++i) {
      uint32_t s = eq.unknown[i], r = rows[i];
      double v = 0;
      if (eq.state_reward && !eq.state_reward->empty()) v += (*eq.state_reward)[s];
      if (eq.choice_reward && !eq.choice_reward->empty()) v += (*eq.choice_reward)[r];
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
        if (local[m.cols[e]] == kNoState) v += m.vals[e] * x[m.cols[e]];
      if (!std::isfinite(v)) return false;
      b[i] = v;
    }
    lu.solve(b);
    for (uint32_t i = 0; i < eq.unknown.size(); ++i) {
      if (!std::isfinite(b[i])) return false;
      x[eq.unknown[i]] = b[i];
    }
    bool changed = false;
    for (uint32_t i = 0; i < eq.unknown.size(); ++i) {
      const uint32_t s = eq.unknown[i];
      double cur = row_value(eq, s, rows[i], x);
      double tol = kImprove * std::max(std::fabs(cur), 1e-300);
      for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r) {
        if (r == rows[i] || (eq.allowed && !eq.allowed->test(r))) continue;
        double q = row_value(eq, s, r, x);
        bool better = eq.dir == Direction::Max ? q > cur + tol : q < cur - tol;
        if (better) {
          rows[i] = r;
          cur = q;
          changed = true;
        }
      }
    }
    if (!changed) return true;
  }
  return false;
}

}  // namespace

bool policy_iteration(const Equations& eq, std::vector<double>& x, std::vector<uint32_t>& rows,
                      ProfileLU& lu, const DirectLimits& limits, SolveStats& stats) {
  const model::SparseMatrix& m = *eq.matrix;
  std::vector<uint32_t> local(m.num_states(), kNoState);
  for (uint32_t i = 0; i < eq.unknown.size(); ++i) local[eq.unknown[i]] = i;
  if (!attractor_policy(eq, local, rows)) return false;
  std::vector<uint32_t> own(eq.unknown.size());
  for (uint32_t i = 0; i < eq.unknown.size(); ++i) own[i] = rows[eq.unknown[i]];
  const bool ok = iterate_policies(eq, x, own, local, lu, limits, stats);
  for (uint32_t i = 0; i < eq.unknown.size(); ++i) rows[eq.unknown[i]] = own[i];
  return ok;
}

BlockWorkspace::BlockWorkspace(const model::SparseMatrix& m)
    : local(huge_vector(m.num_states(), kNoState)) {}

namespace {

// The attractor start policy inside one block: rows with a successor outside the block
// first, then backwards over the block's own predecessor lists (built here from its allowed
// rows, in increasing row order per state, as a backward graph of the matrix would list them).
bool block_attractor(const Equations& eq, const BlockWorkspace& ws, std::vector<uint32_t>& rows) {
  const model::SparseMatrix& m = *eq.matrix;
  auto k = static_cast<uint32_t>(eq.unknown.size());
  auto allowed = [&](uint32_t r) { return !eq.allowed || eq.allowed->test(r); };
  std::vector<uint32_t> pred_start(k + 1, 0);
  for (uint32_t s : eq.unknown)
    for (uint32_t r = m.first_row(s); r < m.end_row(s); ++r)
      if (allowed(r))
        for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
          if (uint32_t j = ws.local[m.cols[e]]; j != kNoState) ++pred_start[j + 1];
  for (uint32_t j = 0; j < k; ++j) pred_start[j + 1] += pred_start[j];
  std::vector<uint32_t> pred_row(pred_start[k]), pred_owner(pred_start[k]);
  {
    std::vector<uint32_t> fill(pred_start.begin(), pred_start.end() - 1);
    for (uint32_t i = 0; i < k; ++i)
      for (uint32_t r = m.first_row(eq.unknown[i]); r < m.end_row(eq.unknown[i]); ++r)
        if (allowed(r))
          for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
            if (uint32_t j = ws.local[m.cols[e]]; j != kNoState) {
              pred_row[fill[j]] = r;
              pred_owner[fill[j]++] = i;
            }
  }
  std::vector<char> done(k, 0);
  std::vector<uint32_t> queue;
  for (uint32_t i = 0; i < k; ++i) {
    uint32_t s = eq.unknown[i];
    for (uint32_t r = m.first_row(s); r < m.end_row(s) && !done[i]; ++r) {
      if (!allowed(r)) continue;
      for (uint64_t e = m.row_start[r]; e < m.row_start[r + 1]; ++e)
        if (ws.local[m.cols[e]] == kNoState) {
          done[i] = 1;
          rows[i] = r;
          queue.push_back(i);
          break;
        }
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    uint32_t t = queue[head];
    for (uint32_t e = pred_start[t]; e < pred_start[t + 1]; ++e) {
      uint32_t i = pred_owner[e];
      if (done[i]) continue;
      done[i] = 1;
      rows[i] = pred_row[e];
      queue.push_back(i);
    }
  }
  return queue.size() == k;
}

}  // namespace

bool block_policy_iteration(const Equations& eq, std::vector<double>& x,
                            std::vector<uint32_t>& rows, ProfileLU& lu, const DirectLimits& limits,
                            BlockWorkspace& ws, SolveStats& stats) {
  for (uint32_t i = 0; i < eq.unknown.size(); ++i) ws.local[eq.unknown[i]] = i;
  struct Reset {  // leaves ws.local all kNoState again, however we return
    BlockWorkspace& ws;
    const std::vector<uint32_t>& states;
    ~Reset() {
      for (uint32_t s : states) ws.local[s] = kNoState;
    }
  } reset{ws, eq.unknown};
  rows.assign(eq.unknown.size(), kNoState);
  if (!block_attractor(eq, ws, rows)) return false;
  return iterate_policies(eq, x, rows, ws.local, lu, limits, stats);
}

}  // namespace recur::solve
