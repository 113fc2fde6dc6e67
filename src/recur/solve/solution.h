#pragma once
// The result types shared by every solver in recur::solve: directions, options, statistics
// and the per-state solution vector (with optional choices).
#include <cstdint>
#include <limits>
#include <vector>

namespace recur::solve {

/// Which optimum an MDP query asks for; ignored for DTMCs (one choice per state).
enum class Direction { Min, Max };

/// Upper step bound meaning "no upper bound" in bounded_until (">= lo").
inline constexpr uint32_t kUnbounded = std::numeric_limits<uint32_t>::max();

/// Marks "no state" / "no row" in index vectors.
inline constexpr uint32_t kNoState = std::numeric_limits<uint32_t>::max();

/// +Infinity, the value of states whose expected reward diverges.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Options for the iterative solvers. The defaults are PRISM's.
struct SolveOptions {
  double epsilon = 1e-6;          ///< convergence threshold
  bool relative = true;           ///< relative (|x'-x|/|x'|) or absolute difference
  uint32_t max_iterations = 100000;
  /// Certified results: every unbounded solve returns bounds lower <= exact <= upper per
  /// state (Solution::lower/upper) and stops once they are within epsilon; false is PRISM's
  /// plain value iteration (--plain-vi), whose values carry no guarantee.
  bool sound = true;
  bool gauss_seidel = false;      ///< in-place updates instead of Jacobi sweeps
  bool produce_choices = false;   ///< fill Solution::choices
};

/// What an iterative solve did. `converged` is false when max_iterations was hit; then
/// `residual` holds the last difference (or half-width, in sound mode).
struct SolveStats {
  uint32_t iterations = 0;
  double residual = 0;
  bool converged = true;
  double seconds = 0;
  /// Plain value iteration ran (SolveOptions::sound off, or a solver without certified
  /// bounds): the values carry no guaranteed error bound.
  bool unverified = false;
};

/// Values per state and, when asked for, a choice per state: the local choice index
/// (0 .. num_choices(s)-1), or -1 where the state has no choice. States where any choice
/// is optimal get choice 0.
struct Solution {
  std::vector<double> values;
  std::vector<int32_t> choices;
  SolveStats stats;
  /// Sound mode: certified bounds per state, lower <= exact value <= upper (equal to the
  /// value where it is known exactly: graph precomputation). Empty when the solver gives no
  /// guarantee (plain value iteration) or the solve is not an unbounded one.
  std::vector<double> lower, upper;
};

/// Certified bounds of one solve (full-size vectors).
struct Enclosure {
  std::vector<double> lower, upper;
};

}  // namespace recur::solve
