#pragma once
// Direct solution of (I - P) x = b for a substochastic sparse P whose chain leaves the
// states with probability 1 (the transient part of a Markov chain, or of an MDP under a
// proper policy): I - P is then a nonsingular M-matrix, whose LU factorisation needs no
// pivoting and is numerically stable. The factors are stored in a profile (skyline) layout
// after a reverse Cuthill-McKee ordering, so banded chains (counters, queues, random walks)
// cost O(n * bandwidth^2) rather than O(n^3).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace recur::solve {

/// P in local indices: row i has the entries [start[i], start[i+1]) of col/val.
struct LocalMatrix {
  std::vector<uint64_t> start{0};
  std::vector<uint32_t> col;
  std::vector<double> val;
  uint32_t size() const { return static_cast<uint32_t>(start.size() - 1); }
};

class ProfileLU {
 public:
  /// Factors I - p. Returns false (and keeps nothing) when the factors would need more than
  /// `max_entries` numbers or more than `max_flops` multiply-adds, or a pivot is not
  /// positive (then I - p is not a nonsingular M-matrix: the chain does not leave).
  bool factor(const LocalMatrix& p, size_t max_entries, double max_flops);
  /// Solves (I - p) x = b in place (b and x in local indices).
  void solve(std::vector<double>& b) const;

 private:
  std::vector<uint32_t> perm_;    // new index -> local index
  std::vector<uint32_t> first_;   // per new row: first column of the profile
  std::vector<uint64_t> offset_;  // per new row: start of its L row / U column storage
  std::vector<double> lower_, upper_, diag_;
  mutable std::vector<double> work_;
};

}  // namespace recur::solve
