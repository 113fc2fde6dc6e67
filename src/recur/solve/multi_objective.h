#pragma once
// Multi-objective model checking of MDPs by linear programming (Etessami, Kwiatkowska, Vardi
// and Yannakakis, LMCS 2008; Forejt et al., TACAS 2011), the method PRISM offers as "-lp".
//
// The MDP is multiplied with a small monitor per objective (pending / done / failed for the
// until-like objectives, a step counter for step bounds), so that every probability objective
// is decided by the end component a run ends in. The LP has one flow variable per choice of
// the product and one "stay" variable per state of an end component (the probability of
// staying there forever); flows are conserved. A probability objective is the total stay
// mass of the components that satisfy it, a reward objective the reward-weighted flow.
// Components are those of the product without the choices that earn a minimised reward
// (staying in them forever would make that reward infinite), as PRISM does.
#include <array>
#include <cstdint>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/model.h"
#include "recur/solve/solution.h"

namespace recur::solve::multi {

/// What one objective asks for: a bound (>= or <=) or an optimum (max=? or min=?).
enum class Sense { AtLeast, AtMost, Max, Min };

enum class Kind {
  Until,   ///< P[stay U goal] (F: stay = all); weak: also satisfied by staying in `stay` forever
  Buchi,   ///< P[G F goal]
  Reward,  ///< R[C] or R[C<=k]: expected total (step-bounded) reward
};

struct Objective {
  Kind kind = Kind::Until;
  Sense sense = Sense::AtLeast;
  double bound = 0;  ///< for AtLeast / AtMost
  Bitset stay, goal;
  bool weak = false;
  uint32_t step_bound = kUnbounded;  ///< F<=k, U<=k, C<=k
  /// Reward per choice of the model (state reward of its state plus transition reward).
  std::vector<double> reward;
};

struct Query {
  std::vector<Objective> objectives;
  uint32_t initial = 0;
  uint64_t max_product_states = 4'000'000;
  /// LP values within this of a bound (relative to max(1, |bound|)) are not decided.
  double tolerance = 1e-6;
};

struct Outcome {
  enum class Type { Achievable, Value, Pareto } type = Type::Value;
  bool achievable = false;
  double value = 0;  ///< NaN if the bounds cannot be met (as PRISM)
  /// Pareto: the vertices of the frontier of the two =? objectives, in the order of the
  /// first objective (each point is (objective 1, objective 2)).
  std::vector<std::array<double, 2>> pareto;
  uint64_t product_states = 0;
  uint64_t lp_rows = 0, lp_columns = 0;
  int lp_solves = 0;
  /// Achievable / NaN: the bounds were decided by the exact (rational) check of the LP's
  /// final basis; Value: the value is that basis's exact optimum, rounded to a double.
  /// Otherwise the answer rests on the floating-point LP (CLP's tolerances, about 1e-7).
  bool exact = false;
};

/// Answers the query from `q.initial`. Achievability when no objective is =?, a value when
/// one is, the Pareto frontier when two are (and no other objective). Throws
/// Error{Unsupported} for what this method cannot decide (a value too close to a bound,
/// Pareto with more than two =? objectives, an infinite objective on a Pareto curve).
Outcome check(const model::Model& m, const Query& q);

}  // namespace recur::solve::multi
