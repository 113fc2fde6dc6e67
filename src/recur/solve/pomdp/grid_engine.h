#pragma once
// The engine behind fixed_grid_reach / fixed_grid_reward (internal to solve/pomdp).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "recur/model/model.h"
#include "recur/solve/pomdp/belief.h"
#include "recur/solve/pomdp/fixed_grid.h"
#include "recur/solve/pomdp/freudenthal.h"
#include "recur/solve/pomdp/intern_table.h"
#include "recur/solve/pomdp/qualitative.h"

namespace recur::solve::pomdp {

/// What an observation's beliefs are worth: computed on the grid, or fixed (target: 1 for
/// probabilities and 0 for rewards; known: 0 for probabilities and Infinity for rewards).
enum class ObsKind : uint8_t { Unknown, Target, Known };

/// Expansions of a batch of beliefs: per belief its local choices, per choice the expected
/// reward, a constant (successors of fixed value) and weights over grid points.
struct BackupRows {
  std::vector<uint64_t> item_start{0};  // per belief: first choice
  std::vector<double> reward, constant;  // per choice
  std::vector<uint64_t> entry_start{0};  // per choice: first entry
  std::vector<uint32_t> col;             // grid point
  std::vector<double> weight;            // successor probability x barycentric weight
  void clear();
  size_t bytes() const;
};

class GridEngine {
 public:
  GridEngine(const model::Model& m, const GridOptions& options, Objective objective,
             const model::RewardStructure* rewards, std::vector<ObsKind> kinds);
  GridResult run(uint32_t initial_state);

 private:
  double fixed_value(ObsKind kind) const;
  /// Appends the expansion of belief `b` (normalised) of observation `obs` to `rows`; grid
  /// points met for the first time are appended to `fresh`.
  void expand(uint32_t obs, std::span<const BeliefEntry> b, BackupRows& rows,
              std::vector<uint32_t>& fresh);
  /// PRISM's backup: the best value over the choices of `item`, and the chosen choice
  /// (the last one within 1e-6 of the best value found so far).
  std::pair<double, int32_t> backup(const BackupRows& rows, uint64_t item) const;
  /// Computes the values of the given grid points and of every grid point they depend on.
  void solve_points(std::vector<uint32_t> seeds);
  /// Jacobi sweeps from the current values over `items` (batch indices) until no value
  /// moves by epsilon (PRISM's absolute test); returns the number of sweeps.
  uint32_t iterate_points(const BackupRows& rows, const std::vector<uint32_t>& batch,
                          const std::vector<uint32_t>& items);
  void grid_point_belief(uint32_t point, uint32_t& obs, std::vector<BeliefEntry>& b) const;
  void check_memory(size_t extra) const;
  void build_strategy(uint32_t initial_state, BeliefStrategy& st);
  void solve_strategy(BeliefStrategy& st);
  void report(const std::string& msg) const;

  const model::Model& m_;
  const GridOptions& opt_;
  Objective objective_;
  const model::RewardStructure* rewards_;
  ObservationLayout layout_;
  std::vector<ObsKind> kind_;
  ObservationLevels levels_;  // components of the observation graph, for backward passes

  InternTable points_;         // key: obs, then (local, count) for the non-zero counts
  std::vector<double> value_;  // per grid point
  std::vector<uint8_t> status_;  // per grid point: 0 new, 1 queued, 2 solved

  BeliefUpdater updater_;
  SubSimplex simplex_;
  FreudenthalScratch scratch_;
  std::vector<Successor> succ_;
  std::vector<BeliefEntry> succ_entries_;
  std::vector<double> probs_;
  std::vector<uint32_t> key_;
  uint32_t iterations_ = 0;
  bool converged_ = true;
  size_t strategy_bytes_ = 0;
};

}  // namespace recur::solve::pomdp
