#pragma once
// What checking one property gives: a value (bool, number or POMDP bounds), warnings, and
// the strategy behind an optimising query.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "recur/solve/pomdp/fixed_grid.h"
#include "recur/solve/solution.h"

namespace recur::logic {

struct Bounds {
  double lower = 0, upper = 0;
};

struct PropertyResult {
  std::string name;  // "" if unnamed
  std::string text;  // the property as written
  std::variant<bool, double, Bounds> value;
  bool is_int = false;  // value is an integer-typed expression result
  std::vector<std::string> warnings;
  /// MDP: the optimal memoryless strategy of a top-level Pmin/Pmax/Rmin/Rmax query (local
  /// choice per state, -1 where undefined).
  std::vector<int32_t> strategy;
  /// POMDP: the strategy of the fixed-grid method, unfolded from the initial belief.
  std::shared_ptr<const solve::pomdp::BeliefStrategy> belief_strategy;
  std::optional<solve::pomdp::GridStats> grid_stats;
  uint32_t grid_resolution = 0;
  double seconds = 0;
};

/// "0.5", "true", "Infinity", "[0.1, 0.2]": PRISM's spelling of a result.
std::string to_string(const PropertyResult& r);

}  // namespace recur::logic
