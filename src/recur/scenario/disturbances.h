#pragma once
// Disturbances of the nominal day (the scenario's optional `disturbances:` section,
// docs/robustness.md): extra contamination, use windows that overrun, moves that take an
// extra step, robots that fail. Plain data, read by yaml_reader.cpp (disturbances_reader.cpp)
// and used by the robustness analysis (robustness.h); the planners and M ignore it.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "recur/base/source.h"

namespace recur::scenario {

/// A finite distribution over non-negative integers: (value, probability) pairs with
/// distinct values, probabilities in (0, 1] adding up to 1 (within 1e-9), ascending values.
/// Empty means "always 0".
struct IntDistribution {
  std::vector<std::pair<int64_t, double>> outcomes;
  bool trivial() const {
    return outcomes.empty() || (outcomes.size() == 1 && outcomes[0].first == 0);
  }
  int64_t max_value() const { return outcomes.empty() ? 0 : outcomes.back().first; }
};

struct RoomDisturbance {
  /// Contamination added on top of the rate at a step that ends without a robot in the room.
  IntDistribution extra;
  /// true: the extra contamination is added only at steps where the room is in use
  /// (`when: in-use`), false: at every step (`when: always`, the default).
  bool extra_in_use_only = false;
  /// Steps by which each of the room's use windows ends late (drawn once per window).
  IntDistribution overrun;
};

struct RobotFailure {
  double probability = 0;  ///< per step, that the robot breaks down (0 = never)
  /// Steps it then stays down (at least 1); nullopt = for the rest of the period ("day").
  std::optional<uint32_t> down_steps;
};

struct Disturbances {
  bool present = false;                ///< the file had a `disturbances:` section
  std::vector<RoomDisturbance> rooms;  ///< by room index (all rooms; default: none)
  double move_delay = 0;               ///< probability that a move takes one extra step
  std::vector<RobotFailure> robots;    ///< by robot index (all robots; default: none)
  SourceRange where;                   ///< the section's key

  /// True when nothing is random (every distribution trivial, every probability 0).
  bool none() const {
    if (move_delay > 0) return false;
    for (const auto& r : rooms)
      if (!r.extra.trivial() || !r.overrun.trivial()) return false;
    for (const auto& r : robots)
      if (r.probability > 0) return false;
    return true;
  }
};

}  // namespace recur::scenario
