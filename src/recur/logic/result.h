#pragma once
// What checking one property gives: a value (bool, number or POMDP bounds), warnings, and
// the strategy behind an optimising query.
#include <array>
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
  /// Certified enclosure of a numeric value, lower <= exact <= upper: present when the value
  /// is that of one unbounded P, R or S operator (R[S] included; directly, through a named property or a
  /// filter state/first/min/max/sum/avg) solved in sound mode.
  std::optional<Bounds> enclosure;
  /// Exact mode (check --exact): the exact value as PRISM prints it ("1/3", "Infinity");
  /// `value` is then the double nearest to it.
  std::optional<std::string> exact;
  /// Double mode: a threshold doubles could not decide made check_one check the property
  /// again in exact arithmetic (session.h); the value is exact mode's.
  bool exact_retry = false;
  /// Some solve behind the value gave no guaranteed bound (--plain-vi, or S / R[S]
  /// with negative values).
  bool unverified = false;
  /// multi(...) with two =? objectives: the vertices of the Pareto curve (value is NaN).
  std::vector<std::array<double, 2>> pareto;
  /// The two =? objectives of a Pareto curve as written ("Pmax=? [ F \"A\" ]"): its axes.
  std::array<std::string, 2> pareto_axes;
};

/// The half-width of the enclosure around the value: max(upper - value, value - lower), 0
/// when lower == upper, +Infinity when a bound is infinite; nullopt without an enclosure.
std::optional<double> error_bound(const PropertyResult& r);

/// "0.5", "true", "Infinity", "[0.1, 0.2]": PRISM's spelling of a result.
std::string to_string(const PropertyResult& r);

}  // namespace recur::logic
